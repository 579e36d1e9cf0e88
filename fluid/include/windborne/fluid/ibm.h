// windborne fluid: direct-forcing immersed boundaries for rigid moving bodies.
//
// Method (docs/models/ibm.md): Uhlmann (2005) direct forcing with Breugem's (2012) multidirect
// iterations. Each body carries Lagrangian markers (bodies.h). In every Runge-Kutta stage, after
// the predictor velocity u* and before the projection, for s = 1..Ns:
//     U_l   = sum_x u*(x) delta_h(x - X_l) h^d          (interpolation, each velocity component
//                                                         on its own staggered face locations)
//     du_l  = U_body(X_l) - U_l                         (velocity defect = f_l * stage dt)
//     u*(x) += sum_l du_l delta_h(x - X_l) Delta V_l     (spreading)
// The regularised delta is a tensor product of a 1D kernel (Roma et al. 1999 3-point, or Peskin
// 2002 4-point), both with exact discrete partition of unity and vanishing first moment.
// Hydrodynamic load on a body over one full step of length dt (Uhlmann 2005 Eq. 32 and 33):
//     F_W = -rho/dt sum_stages sum_s sum_l du_l Delta V_l + rho V_b dv_WB/dt
//     M_W = -rho/dt sum ... (X_l - X_c) x du_l Delta V_l   + rho d/dt (I_f w_WB)
// The second terms assume the fluid inside a body moves rigidly with it (Uhlmann's
// approximation) and are evaluated from the velocities at successive updateBody() calls.
#ifndef WINDBORNE_FLUID_IBM_H
#define WINDBORNE_FLUID_IBM_H

#include "windborne/fluid/bodies.h"
#include "windborne/fluid/solver.h"

#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace wb::fluid {

enum class DeltaKernel
{
	Roma3,    // Roma, Peskin & Berger (1999) 3-point kernel, support |r| < 1.5 cells
	Peskin4,  // Peskin (2002) 4-point kernel (cosine-free form), support |r| < 2 cells
	Hat2      // 2-point linear ("hat") kernel 1 - |r|, support |r| < 1 cell: the narrowest
	          // regularisation, for thin sheets (not translation invariant: sum phi^2 varies
	          // between 1/2 and 1 with the offset, so loads ripple as markers cross grid lines)
};

// 1D kernel phi(r) with r in cells; sum_j phi(r - j) = 1 and sum_j (r - j) phi(r - j) = 0 for all r
double deltaKernel1d(DeltaKernel kernel, double r);
// support half-width [cells]: 1.5 (Roma3), 2 (Peskin4) or 1 (Hat2)
double kernelSupport(DeltaKernel kernel);

// A view of one staggered velocity component: node (i, j, k) sits at
// x0 + (i h_x, j h_y, k h_z) in grid coordinates and is stored at data[i s_x + j s_y + k s_z].
// Nodes with lo <= index < hi in every direction are unknowns the forcing may read and modify;
// the others are skipped (boundary values are set by the boundary conditions). In a periodic
// direction, indices wrap modulo (hi - lo).
struct ComponentView
{
	double* data = nullptr;
	std::array<long, 3> stride = {0, 0, 0};
	std::array<int, 3> lo = {0, 0, 0};
	std::array<int, 3> hi = {1, 1, 1};
	std::array<bool, 3> periodic = {false, false, false};
	Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
};

// Parameters of the immersed-boundary forcing.
struct IbmParams
{
	DeltaKernel kernel = DeltaKernel::Roma3;
	// multidirect forcing iterations per stage, Ns (Breugem 2012 recommends 2-3); 1..20
	int iterations = 3;
	// fluid density [kg/m^3] (> 0), only used to turn kinematic sums into forces
	double density = 1.225;
	// marker spacing as a multiple of the cell size (0.5..2); 1 is Uhlmann's choice
	double spacingFactor = 1.0;
};

// A body as given to addBody(): geometry plus its initial state (bodies.h frames).
struct BodyDef
{
	ShapeDef shape;
	RigidState state;
	std::string name = "body";
};

// Per-body loads of the last completed step (world frame, about the centroid).
struct BodyLoads
{
	Eigen::Vector3d F_W = Eigen::Vector3d::Zero();          // total hydrodynamic force [N; N/m in 2D]
	Eigen::Vector3d M_W = Eigen::Vector3d::Zero();          // total torque about the centroid [N m]
	Eigen::Vector3d F_forcing_W = Eigen::Vector3d::Zero();  // -rho sum du dV / dt part
	Eigen::Vector3d M_forcing_W = Eigen::Vector3d::Zero();
	Eigen::Vector3d F_internal_W = Eigen::Vector3d::Zero(); // rigid internal-fluid part
	Eigen::Vector3d M_internal_W = Eigen::Vector3d::Zero();
	// max |du| over markers, first iteration of the last stage [m/s] (a slip wall's: normal part)
	double slipBefore = 0.0;
	// max |U_body - I u*| after the last iteration of the last stage [m/s] (ditto)
	double slipAfter = 0.0;
};

// The set of immersed bodies on one uniform grid, and the forcing they apply.
class ImmersedBoundary
{
public:
	// dim 2 or 3; h = cell sizes (h_x, h_y, h_z) [m] (h_z ignored in 2D); lower and upper grid
	// corners [m] (markers must stay inside, with the kernel support, in non-periodic directions).
	ImmersedBoundary(int dim, const Eigen::Vector3d& h, const Eigen::Vector3d& lower,
	                 const Eigen::Vector3d& upper, const std::array<bool, 3>& periodic,
	                 const IbmParams& params = IbmParams());

	int dim() const { return m_dim; }
	const IbmParams& params() const { return m_params; }

	// adds a body and returns its id; throws InputError if the shape is invalid or a marker
	// (with the kernel support) leaves the domain in a non-periodic direction
	int addBody(const BodyDef& def);
	// the body's new state at the start of the next step (same checks as addBody)
	void updateBody(int id, const RigidState& state);
	void removeBody(int id);
	bool hasBody(int id) const;
	std::vector<int> bodyIds() const;
	const RigidState& state(int id) const;
	const ShapeDef& shape(int id) const;
	const std::string& name(int id) const;
	// the body's markers in grid coordinates at its current state
	std::vector<Eigen::Vector3d> markerPositions(int id) const;
	const std::vector<Marker>& markers(int id) const;

	// start of a step of length dt [s] at time t [s]
	void beginStep(double t, double dt);
	// the forcing of one stage: the body velocities at the stage target time tStage [s] are
	// imposed at the markers; comps[0..dim-1] view u*, v*, (w*) and are modified in place.
	// V_WG = frame velocity at tStage [m/s]; V_mean_WG = mean frame velocity over [t, tStage]
	// (moves the bodies in the grid: p_GB(tStage) = p_GB(t) + (v_WB - V_mean_WG)(tStage - t))
	void force(const std::array<ComponentView, 3>& comps, double tStage, const Eigen::Vector3d& V_WG,
	           const Eigen::Vector3d& V_mean_WG);
	// end of the step: turns the accumulated impulse into loads and advances the body states
	// with constant velocities to t + dt (V_mean_WG: mean frame velocity over the step)
	void endStep(const Eigen::Vector3d& V_mean_WG);

	// loads of the last completed step
	const BodyLoads& loads(int id) const;

	// max over markers of |U_body - I u| for the given velocity field, with the body at its
	// current state (e.g. after a step, to measure the slip left by the projection) [m/s]; for a
	// WallCondition::Slip body the normal component only, the one its markers impose
	double slip(int id, const std::array<ComponentView, 3>& comps, const Eigen::Vector3d& V_WG) const;

	// interpolated velocity of the given field at a point in grid coordinates [m/s]
	Eigen::Vector3d interpolate(const std::array<ComponentView, 3>& comps, const Eigen::Vector3d& x_G) const;

	// legacy-VTK POLYDATA of every body's markers (grid coordinates + offset_W, e.g. the frame
	// position, to get world coordinates), with point data "body" (id) and "velocity" [m/s]
	void writeVtk(const std::string& path, const Eigen::Vector3d& offset_W = Eigen::Vector3d::Zero()) const;

	// serialisation of the body states and load accumulators for checkpoints (doubles only)
	std::vector<double> saveState() const;
	void loadState(const std::vector<double>& data);

private:
	struct Body
	{
		BodyDef def;
		std::vector<Marker> markers;
		RigidState state;         // at the start of the current step
		double stateTime = 0.0;
		// velocity and unit angular-momentum jumps of the last update(s), not yet turned into
		// an internal-fluid load, and the time they were spread over
		Eigen::Vector3d pendingDv = Eigen::Vector3d::Zero();
		Eigen::Vector3d pendingDl = Eigen::Vector3d::Zero();
		double pendingSpan = 0.0;
		double lastUpdateTime = 0.0;
		double volume = 0.0;
		Eigen::Matrix3d unitInertia_B = Eigen::Matrix3d::Zero();
		Eigen::Vector3d impulse_W = Eigen::Vector3d::Zero();   // sum du dV over the step [m^4/s]
		Eigen::Vector3d angImpulse_W = Eigen::Vector3d::Zero();
		BodyLoads loads;
	};

	Body& body(int id);
	const Body& body(int id) const;
	void checkInside(const Body& b, const RigidState& s) const;
	double interpolateComponent(const ComponentView& v, int c, const Eigen::Vector3d& x) const;
	void spreadComponent(const ComponentView& v, int c, const Eigen::Vector3d& x, double value) const;

	int m_dim;
	Eigen::Vector3d m_h, m_lower, m_upper;
	std::array<bool, 3> m_periodic;
	IbmParams m_params;
	double m_spacing, m_shell;
	std::map<int, Body> m_bodies;
	int m_nextId = 0;
	double m_stepTime = 0.0, m_stepDt = 0.0;
	bool m_inStep = false;
};

// Views of the solver's u, v, w fields (u*, v*, w* inside the forcing hook) for the forcing:
// node locations from grid.h, unknown ranges from the boundary types (boundary-normal faces of
// non-periodic axes are boundary values and are never forced).
std::array<ComponentView, 3> componentViews(Solver& solver);

// An ImmersedBoundary on the solver's grid (cell sizes, box, periodic axes); params.density is
// replaced by the SolverDef's rho.
ImmersedBoundary makeImmersedBoundary(const Solver& solver, IbmParams params = IbmParams());

// Connects ibm to solver: installs the solver's forcing hook (beginStep at stage 0, force in
// every stage at t_end with the frame velocity there, endStep after stage 2) and the checkpoint
// hook "ibm". ibm must outlive the solver's use of it. Returns the forcing function so a caller
// that needs further forcing can wrap it and install its own hook instead.
ForcingFn attachToSolver(Solver& solver, ImmersedBoundary& ibm);

// The Galilean-invariant slip after a completed step: max over the body's markers of
// |U_body - I u| on the projected velocity field [m/s].
double projectedSlip(Solver& solver, const ImmersedBoundary& ibm, int id);

}  // namespace wb::fluid

#endif
