// windborne fluid: incompressible Navier-Stokes on a uniform staggered grid, in a box that may
// translate with a prescribed velocity (the body-following frame).
//
//   du/dt + div(u u) = -grad p + div(2 (nu + nu_t) S(u)) + f_body + f_ibm - dV/dt,   div u = 0
//
// u is the air velocity RELATIVE TO THE FRAME (m/s), expressed on the world axes (the frame
// translates, it never rotates); p is the KINEMATIC pressure p/rho (m^2/s^2). Second-order
// central finite volumes, explicit low-storage RK3 (Wray) with one exact FFT pressure projection
// per stage. Full description, stage by stage, with where each hook runs: docs/fluid-design.md.
#ifndef WINDBORNE_FLUID_SOLVER_H
#define WINDBORNE_FLUID_SOLVER_H

#include "windborne/fluid/errors.h"
#include "windborne/fluid/grid.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wb::fluid {

class Solver;

// The six faces of the box, in this order (index = 2 * axis + side).
enum class Face : int { XMin = 0, XMax = 1, YMin = 2, YMax = 3, ZMin = 4, ZMax = 5 };

enum class BcType : int
{
	Periodic,  // both faces of the axis must be periodic; pressure: DFT
	Wall,      // no-slip; normal velocity 0, tangential velocity = wall velocity - V(t); p Neumann
	FreeSlip,  // normal velocity 0, zero tangential stress; p Neumann
	Inflow,    // velocity inlet (uniform or profile/plane callback) minus V(t); p Neumann
	Outflow,   // convective outflow du/dt + U_c du/dn = 0 for the normal component (zero gradient
	           // for the tangential ones), global mass-flux correction; p Neumann
	FarField,  // the far field of a box that moves through the air: the normal velocity is the
	           // inflow data (uniform or plane callback) minus V(t), as Inflow; the tangential
	           // components have zero gradient, as FreeSlip (with V = 0 and an air velocity
	           // parallel to the face it is FreeSlip); p Neumann
};

// One RK stage's request for the air velocity on an inflow face (called once per stage per
// inflow face, before the stage's predictor is finished; see docs/fluid-design.md section 4).
// Fill un/ut1/ut2 with the WORLD air velocity (m/s) at the points (c1[a], c2[b]) of the face
// plane, flat index a + n1 * b. Tangential axes: x-faces (y, z), y-faces (x, z), z-faces (x, y).
// The points are the cell-centre positions of the boundary cells projected on the face (frame
// coordinates, m). The solver subtracts V(t) and interpolates the tangential components to their
// staggered positions.
struct InflowPlane
{
	Face face = Face::XMin;
	double t = 0.0;          // time at which the values are needed (s)
	int n1 = 0, n2 = 0;      // points along the first and second tangential axes (n2 = 1 in 2D)
	const double* c1 = nullptr;  // tangential coordinates (m), n1 values
	const double* c2 = nullptr;  // n2 values
	double* un = nullptr;    // normal component (along +axis), n1 * n2 values
	double* ut1 = nullptr;   // component along the first tangential axis
	double* ut2 = nullptr;   // component along the second tangential axis (ignored in 2D)
};
using InflowPlaneFn = std::function<void(InflowPlane& plane)>;

// Boundary condition of one face (documented defaults).
struct BoundaryDef
{
	BcType type = BcType::Wall;
	// Wall: velocity of the wall in WORLD (m/s); only the tangential components are used (a moving
	// lid). The relative wall velocity imposed is wall_velocity_W - V(t).
	Vec3 wall_velocity_W{0.0, 0.0, 0.0};
	// Inflow, FarField: uniform WORLD air velocity (m/s), used when inflow_plane is empty.
	Vec3 inflow_velocity_W{0.0, 0.0, 0.0};
	// Inflow, FarField: optional batched profile (synthetic turbulence plugs in here); overrides
	// the above. A FarField face uses only the normal component it returns.
	InflowPlaneFn inflow_plane;
	// Outflow: convection speed U_c (m/s) of du/dt + U_c du/dn = 0, > 0; 0 = automatic (the mean
	// outflow velocity through the face, at least the mean inflow speed).
	double convective_velocity = 0.0;
};

enum class Advection : int
{
	Central,  // 2nd-order energy-conserving divergence form (default)
	Quick,    // upwind-biased QUICK face values of the advected component (advecting velocity
	          // central), clipped to the range of the two neighbours: bounded and dissipative, an
	          // implicit-LES option for high Re on coarse grids
};

// Prescribed motion of the frame (the box) in world: velocity V(t) and acceleration dV/dt.
struct FrameMotion
{
	Vec3 velocity_W = Vec3::Zero();      // V (m/s)
	Vec3 acceleration_W = Vec3::Zero();  // dV/dt (m/s^2)
};
using FrameMotionFn = std::function<FrameMotion(double t)>;

// Where the solver is inside a step when it calls a hook.
struct StageInfo
{
	std::int64_t step = 0;  // index of the step being taken (0 for the first step)
	int stage = 0;          // RK3 stage 0, 1, 2
	double t0 = 0.0;        // time at the start of the step (s)
	double dt = 0.0;        // full step (s)
	double t_stage = 0.0;   // time of the state the stage starts from (s)
	double t_end = 0.0;     // time the stage advances to (s); BCs of u* are taken at t_end
	double alpha_dt = 0.0;  // effective stage step alpha_k dt = (gamma_k + rho_k) dt (s); the
	                        // projection is u = u* - alpha_dt grad(phi)
	int pass = 0;           // forcing-projection pass of the stage, 0 .. passes - 1
	int passes = 1;         // SolverDef::forcing_passes (1 for the eddy-viscosity hook)
};

// Hook for the subgrid model: called at the start of every RK stage (ghost cells of u, v, w valid
// at t_stage). Write nu_t (m^2/s, >= 0) at every interior cell centre; the solver fills the ghost
// cells afterwards. The effective viscosity of the stage is nu + nu_t.
using EddyViscosityFn = std::function<void(const Solver& solver, const StageInfo& stage, Field& nu_t)>;

// Hook for immersed boundaries: called in every RK stage after the predictor u* is complete and
// its boundary conditions (ghost cells) are applied at t_end, BEFORE the pressure projection. It
// may modify u, v, w (which hold u*) in place, e.g. by multidirect forcing iterations; afterwards
// the solver corrects the outflow mass flux, re-applies the boundary conditions and projects.
// With SolverDef::forcing_passes > 1 it is called again on the projected field (StageInfo::pass).
using ForcingFn = std::function<void(Solver& solver, const StageInfo& stage)>;

// Called after every completed step (state at the new time, ghost cells valid).
using PostStepFn = std::function<void(Solver& solver)>;

// Extra state stored in checkpoints (IBM bodies, RNG of the inflow generator ...). save() returns
// opaque bytes; load() receives exactly those bytes on restart. Names must be unique.
struct CheckpointHook
{
	std::string name;
	std::function<std::string()> save;
	std::function<void(const std::string& bytes)> load;
};

// Everything that defines a run (documented defaults; validated in one place: the constructor).
struct SolverDef
{
	GridDef grid;
	// faces in Face order: XMin, XMax, YMin, YMax, ZMin, ZMax (ZMin/ZMax ignored in 2D)
	std::array<BoundaryDef, 6> bc{};
	double nu = 1.5e-5;   // kinematic viscosity (m^2/s), >= 0
	double rho = 1.225;   // density (kg/m^3), > 0; only to convert kinematic pressure and forces
	Advection advection = Advection::Central;
	// Crank-Nicolson on nu lap(u) inside every RK stage (CaNS's implicit diffusion), solved
	// exactly with one FFT Helmholtz solve per component and stage; removes the viscous dt limit of
	// nu (nu_t, if any, stays explicit). For low-Re wall-bounded flows on fine grids.
	bool implicit_viscosity = false;
	double cfl = 0.5;     // adaptive dt: Courant number dt * max(|u|/dx + |v|/dy + |w|/dz), (0, cfl_max]
	double viscous_number = 0.3;  // adaptive dt: dt * max(nu + nu_t) * (1/dx^2 + 1/dy^2 + 1/dz^2),
	                              // in (0, 0.4125]; with implicit_viscosity only nu_t counts
	double cfl_max = 1.7320508075688772;  // stability limit of RK3 + central advection (sqrt 3);
	                                      // a fixed dt above it (or above the viscous limit
	                                      // 0.4125 = 1.65/4, as CaNS) is an InputError
	double dt_max = 1e30;  // upper bound of the adaptive dt (s)
	FrameMotion frame{};   // initial (constant-acceleration) frame motion; see setFrameMotion
	Vec3 frame_position_W{0.0, 0.0, 0.0};  // world position of the frame origin at t = 0 (m)
	bool body_force = false;  // allocate body-force fields fx, fy, fz (m/s^2, face-centred)
	// forcing-projection passes per RK stage, 1..5 (only with a forcing hook): a pass calls the
	// forcing hook (e.g. the immersed boundaries) and then projects; more than one re-imposes the
	// forcing on the projected field, a fixed-point iteration towards a field that is both
	// divergence-free and no-slip at the markers (which Taira & Colonius 2007 solve exactly). Each
	// extra pass costs one Poisson solve and one forcing per stage.
	int forcing_passes = 1;
	double blowup_velocity = 0.0;  // |u| above this (m/s) stops the run; 0 = automatic
	                               // (1000 * max(1 m/s, boundary speeds, initial max |u|))
	int threads = 0;       // OpenMP threads for the solver and FFTW; 0 = omp_get_max_threads()
	bool fft_measure = true;  // FFTW_MEASURE planning (else FFTW_ESTIMATE); plans once per solver
	// checkpoints written every checkpoint_every steps (0 = never) to checkpoint_path (atomically)
	std::int64_t checkpoint_every = 0;
	std::string checkpoint_path;
};

class Solver
{
public:
	explicit Solver(const SolverDef& def);  // throws InputError (grid, BCs, parameters)
	~Solver();
	Solver(const Solver&) = delete;
	Solver& operator=(const Solver&) = delete;

	// --- stepping ---------------------------------------------------------------------------
	// One RK3 step. dt > 0: that step (InputError when above the stability limit, naming dt,
	// the limit and the Courant number); dt == 0: adaptive from cfl and viscous_number. Returns
	// the dt taken. Throws SolverError on NaN/inf or blow-up (state left at the failed step).
	double step(double dt = 0.0);
	// For the current state: the largest stable dt (s), the dt step(0) would take (s), and the
	// Courant number max(|u|/dx + |v|/dy + |w|/dz) * dt of a given dt.
	double stableDt() const;
	double adaptiveDt() const;
	double courant(double dt) const;

	// --- state --------------------------------------------------------------------------------
	const SolverDef& def() const { return m_def; }
	const Grid& grid() const { return m_grid; }
	Field& u() { return m_u; }   // x-velocity relative to the frame (m/s), west faces
	Field& v() { return m_v; }   // south faces
	Field& w() { return m_w; }   // bottom faces (zero in 2D)
	Field& p() { return m_p; }   // kinematic pressure p/rho (m^2/s^2), cell centres
	Field& nuT() { return m_nuT; }  // eddy viscosity (m^2/s), cell centres
	const Field& u() const { return m_u; }
	const Field& v() const { return m_v; }
	const Field& w() const { return m_w; }
	const Field& p() const { return m_p; }
	const Field& nuT() const { return m_nuT; }
	// body-force fields (acceleration, m/s^2) on the u, v, w faces; InputError unless
	// SolverDef::body_force. Held constant over a step and added as alpha_dt * f in each stage.
	Field& fx();
	Field& fy();
	Field& fz();
	double time() const { return m_time; }            // s
	std::int64_t stepCount() const { return m_step; }
	double lastDt() const { return m_lastDt; }         // s
	double nu() const { return m_def.nu; }
	int threads() const { return m_threads; }

	// Fill the ghost cells of u, v, w (and nu_t, p) from the boundary conditions at time t. Call
	// after writing an initial condition.
	void applyBoundaryConditions(double t);
	void applyBoundaryConditions() { applyBoundaryConditions(m_time); }
	// Project the current velocity on divergence-free fields (initial conditions).
	void projectInitial();
	// Replaces the boundary condition of one face from the current time on (e.g. the ground
	// entering a box that follows a falling body: a FarField face becomes a Wall). Wall, FreeSlip,
	// Inflow and FarField faces can be exchanged for one another; Periodic and Outflow faces cannot
	// (InputError). The ghost cells are refilled at the current time.
	void setBoundary(Face face, const BoundaryDef& bc);
	// Moves the frame origin to a new world position (m) without changing the field in frame
	// coordinates: the whole box and its contents are displaced. For corrections of round-off size
	// (e.g. a box landing on the ground) or a deliberate re-placement; the caller keeps bodies and
	// boundary data consistent.
	void setFramePosition(const Vec3& x_W);

	// --- frame --------------------------------------------------------------------------------
	// Constant-acceleration frame motion from the current time on: V(t) = V + A (t - now).
	void setFrameMotion(const FrameMotion& motion);
	// Or a callback V(t), dV/dt(t) evaluated at every stage (overrides setFrameMotion).
	void setFrameMotion(FrameMotionFn fn);
	FrameMotion frameMotion(double t) const;
	Vec3 frameVelocity_W() const { return frameMotion(m_time).velocity_W; }
	Vec3 framePosition_W() const { return m_framePos_W; }  // world position of the frame origin (m)
	// world point (m) -> frame coordinates (m), and back
	Vec3 toFrame(const Vec3& x_W) const { return x_W - m_framePos_W; }
	Vec3 toWorld(const Vec3& x_F) const { return x_F + m_framePos_W; }

	// --- hooks (see docs/fluid-design.md section 4 for the exact call order) -------------------
	void setEddyViscosity(EddyViscosityFn fn);
	void setForcing(ForcingFn fn);
	void setPostStep(PostStepFn fn);
	void addCheckpointHook(CheckpointHook hook);

	// --- sampling -----------------------------------------------------------------------------
	// Air velocity in WORLD (relative velocity + V) at n WORLD points; xyz and uvw hold 3n doubles
	// (x0, y0, z0, x1, ...). Trilinear interpolation of each staggered component (bilinear in 2D,
	// where w = 0 and z is ignored). InputError for a point outside the box. Thread-safe (const).
	void sampleVelocity(const double* xyz_W, double* uvw_W, std::size_t n) const;
	// Same with strides (in doubles) between consecutive points and results, e.g. 4 for arrays of
	// double-precision btVector3 (x, y, z, pad): the plugin's WindField::velocity can pass its
	// arrays straight through. strides >= 3.
	void sampleVelocity(const double* xyz_W, std::size_t strideIn, double* uvw_W, std::size_t strideOut,
		std::size_t n) const;
	// Same, frame coordinates in, velocity relative to the frame out.
	void sampleVelocityRelative(const double* xyz_F, double* uvw_F, std::size_t n) const;
	// Kinematic pressure (m^2/s^2) at world points, trilinear from cell centres.
	void samplePressure(const double* xyz_W, double* p, std::size_t n) const;

	// --- diagnostics --------------------------------------------------------------------------
	double maxDivergence() const;   // max over cells of |div u| (1/s)
	double kineticEnergy() const;   // (1/V) integral of |u|^2 / 2 over the box (m^2/s^2), relative
	// nu <du_i/dx_j du_i/dx_j> (m^2/s^3): the viscous dissipation of the discrete kinetic energy
	// (exact for periodic axes, where it equals 2 nu <S:S>); nu only (not nu_t)
	double dissipation() const;
	double maxSpeed() const;        // max |u|, |v|, |w| over faces (m/s)
	// cell-centred velocity (averaged faces), relative to the frame, and vorticity (1/s)
	void cellVelocity(std::vector<double>& uc, std::vector<double>& vc, std::vector<double>& wc) const;
	void cellVorticity(std::vector<double>& ox, std::vector<double>& oy, std::vector<double>& oz) const;
	// the above are indexed i + nx * (j + ny * k) (interior cells only, no ghosts)

	// --- output and restart -------------------------------------------------------------------
	// Legacy VTK STRUCTURED_POINTS on the cell centres (world coordinates): velocity (relative),
	// pressure (kinematic), vorticity. binary = big-endian float64 (ParaView reads both).
	void writeVtk(const std::string& path, bool binary = true) const;
	// Binary dump of the whole state (fields, time, step, dt, frame, FFTW wisdom, hook blobs).
	// A run restarted from it matches the uninterrupted run bit for bit (same thread count).
	void saveCheckpoint(const std::string& path) const;
	// Load a checkpoint written by a solver with the same SolverDef grid; calls the load() of
	// every registered CheckpointHook whose name is in the file (InputError for a missing one).
	// Callbacks (hooks, inflow planes, a FrameMotionFn) are code, not state: set them on the new
	// solver as in the original run; the constant-acceleration frame motion is restored.
	void loadCheckpoint(const std::string& path);
	// The same state in memory, without the FFTW wisdom (the plans are this solver's own): a
	// snapshot for sub-iterations and for embedding in a larger checkpoint. restoreState() of bytes
	// saved by a solver of the same grid and hooks puts the state back exactly; the following steps
	// repeat bit for bit. `what` names the source in error messages.
	std::string saveState() const;
	void restoreState(const std::string& bytes, const std::string& what = "snapshot");

	struct Impl;  // private implementation (FFT plans, work arrays)

private:
	void scanState(const char* when);          // sigma, max nu_t, NaN / blow-up guard
	void measureState(double& sigma, double& maxNuT, bool& bad) const;
	void writeAutoCheckpoint();
	void runStage(int k, double t0, double dt);
	void evaluateInflow(double t);
	void advanceOutflow(double alphaDt, const Vec3& dV);
	void correctOutflowFlux();
	void fillVelocityGhosts(double t);
	void fillScalarGhosts(Field& f);
	void project(double alphaDt, bool updatePressure);
	void implicitViscous(double cn, double t);
	void updateBoundaryScale();   // Courant floor from the boundary speeds
	void makeHelmholtz();         // implicit-viscosity solvers for the current boundary types
	std::string serialize(bool withWisdom) const;
	void deserialize(const std::string& bytes, const std::string& what, bool haveWisdom);

	SolverDef m_def;
	Grid m_grid;
	Field m_u, m_v, m_w, m_p, m_nuT;
	Field m_fx, m_fy, m_fz;
	double m_time = 0.0;
	std::int64_t m_step = 0;
	double m_lastDt = 0.0;
	Vec3 m_framePos_W = Vec3::Zero();
	FrameMotion m_frameConst;   // setFrameMotion(const FrameMotion&) state
	double m_frameT0 = 0.0;     // time the constant-acceleration motion was set
	FrameMotionFn m_frameFn;
	EddyViscosityFn m_eddyFn;
	ForcingFn m_forcingFn;
	PostStepFn m_postStepFn;
	std::vector<CheckpointHook> m_ckptHooks;
	double m_blowup = 0.0;
	int m_threads = 1;
	std::unique_ptr<Impl> m_impl;
};

}  // namespace wb::fluid

#endif
