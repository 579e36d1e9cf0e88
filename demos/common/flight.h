// windborne demos: one plate, one flight, as a library function shared by wb_flight, wb_sweep
// and the tests.
//
// Scene: a Bullet double-precision world with gravity (0, -g, 0) (g = --gravity, default
// 9.81 m/s^2), a static ground plane y = 0, a uniform wind U along +X, one plate (PlateDef)
// released with its centroid at (0, H, 0), velocity v0 and angular velocity omega0 (world frame)
// and orientation q0 = q(+Y, yaw) * q(+Z, -alpha0) (docs/models/conventions.md), and an AeroPlugin
// running the chosen force model. Each step is one Bullet substep of dt (stepSimulation(dt, 0)).
// The flight ends at the first contact of the plate with the ground (AeroPlugin impact record) or
// at `duration`, whichever comes first.
//
// The options that set a FlightConfig, their units, ranges and help lines are listed once, in
// flight_options.h.
#ifndef WINDBORNE_DEMOS_FLIGHT_H
#define WINDBORNE_DEMOS_FLIGHT_H

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include "body_row.h"
#include "json.h"
#include "windborne/aero_plugin.h"
#include "windborne/dimensionless.h"
#include "windborne/body_shape.h"
#include "windborne/plate.h"
#include "windborne/wind_field.h"

namespace wb {

// The coupled CFD model's options (--model cfd; docs/models/cfd.md, wb::cfd::CfdModelDef). Box
// sizes are in body lengths (the plate's chord, the box's x extent, the sphere's diameter).
struct CfdFlightConfig {
	long dim = 3;                      // 2: a strip per unit span in the XY plane; 3
	long cells_per_length = 16;        // cells across the body length
	double box[3] = {9, 6, 4};         // flow box / body length along x, y, z (z unused in 2D)
	double anchor[3] = {0, 0, 0};      // the body's start in the box / body length from its lower corner; 0,0,0: automatic
	std::string wall = "slip";         // what a plate's markers impose: slip or no-slip
	double viscosity = 1.5e-5;         // the air's kinematic viscosity [m^2/s]
	std::string coupling = "explicit"; // explicit, or implicit (Aitken-relaxed sub-iterations)
	double hold = 0.5;                 // the flow develops around the held body for this long before release [s]
	long threads = 0;                  // OpenMP threads of the flow solver (0: all)
	std::string fft = "measure";       // FFTW planning: measure (fastest) or estimate (reproducible)
	std::string out_dir = "cfd_out";   // VTK series, snapshots and checkpoints
	double vtk_every = 0;              // simulated time between ParaView outputs [s] (0: none)
	double snapshot_every = 0;         // simulated time between vorticity snapshots [s] (0: none)
	double checkpoint_every = 0;       // simulated time between checkpoints [s] (0: none)
	std::string restart;               // a checkpoint to continue from ("" none)
};

// The atmospheric wind of a flight (defaults: the uniform wind of --wind, no turbulence).
struct WindFlightConfig {
	std::string profile = "uniform";   // uniform, log or power: mean U(y) with U(reference_height) = --wind
	std::string terrain = "II";        // EN 1991-1-4 category 0, I, II, III, IV: z0 (log) or exponent (power)
	double reference_height = 10.0;    // height of --wind [m], > z0 for the log law
	double intensity = 0.0;            // turbulence intensity I_u = sigma_u / U [-], [0, 1); 0: no turbulence
	double length_scale = 50.0;        // longitudinal integral length scale L_u^x [m]
	double vertical_ratio = 1.0;       // sigma_v / sigma_u (Y), (0, 2)
	double lateral_ratio = 1.0;        // sigma_w / sigma_u (Z), (0, 2)
	long seed = 1;                     // seed of the turbulence
};

// Inputs of one flight. Defaults: the seed's reference case (docs/models/conventions.md), released
// at rest. Each field is set by the wb_flight option of the same name (flight_options.h).
struct FlightConfig {
	std::string model = "qs2";         // none, qs1, qs2, qs3d, cfd
	std::string coefficients;          // rotating-plate coefficient table; empty: ESTIMATE defaults
	double alpha0_deg = 30.0;          // initial angle of attack [deg], [-180, 180]
	double yaw_deg = 0.0;              // yaw about world +Y after the pitch [deg]; 0 for qs1/qs2
	double wind = 20.0;                // uniform wind speed along +X [m/s], > 0
	std::string shape = "plate";       // plate, box or sphere (the quasi-steady models fly plates only)
	PlateGeometry geometry;            // 1.0 x 1.0 x 0.0254 m: a box's x, z and y extents; a sphere's diameter is length
	bool hinge = false;                // pinned at the centroid, free to turn about its span axis only
	double mass = 3.0;                 // [kg]
	double air_density = 1.225;        // [kg/m^3]
	double gravity = kGravity;         // g [m/s^2], >= 0; the world's gravity is (0, -g, 0)
	double height = 10.0;              // initial centroid height H [m], > thickness
	btVector3 v0_WP{0, 0, 0};          // initial centroid velocity, world [m/s]; z = 0 for qs1/qs2
	btVector3 w0_WP{0, 0, 0};          // initial angular velocity, world [rad/s]; along Z for qs1/qs2
	double dt = 1e-3;                  // step = Bullet substep [s]
	double duration = 10.0;            // longest flight [s]
	long every = 1;                    // keep every N-th step as a trajectory row (the last state always)
	WindFlightConfig atmosphere;       // mean profile and turbulence of the wind
	CfdFlightConfig cfd;               // --model cfd only
};

// The flight's wind field: UniformWind, or the profile of c.atmosphere, with its turbulence
// (wb::cfd::TurbulentWind) when the intensity is > 0. Throws InputError naming the option.
std::unique_ptr<WindField> makeFlightWind(const FlightConfig& c);

// The body shape of a configuration (--shape and the size options).
BodyShape flightShape(const FlightConfig& c);

// The a-priori step bound. Bullet's orientation update breaks down once |omega| dt > pi/4
// (third_party_notes/bullet.md), so dt must stay below (pi/4) / omega_max, omega_max a bound on
// |omega| over the flight:
//   omega_max = max(4 V_max / L, omega_spin)   aerodynamic models (qs1, qs2, qs3d)
//   omega_max = omega_spin                      model none (no aerodynamic torque)
// - 4 V_max / L: a plate turned by the air spins at |omega*| = |omega| L / V <= 4, five times the
//   autorotation rate 0.75 (Iversen 1979; the seed's flights stay below 1.1), V its speed
//   relative to the air.
// - omega_spin = sqrt(w0 . I w0 / I_min) (body frame): a plate released spinning keeps its
//   rotational energy without torque, and |omega|^2 <= 2 E_rot / I_min.
// - V_max bounds the speed |W| of the plate relative to the air, W = U e_x - v. The wind is
//   uniform, so dW/dt = -dv/dt and along W: d|W|/dt = -D/m + g W_y/|W| <= g - rho A C_D |W|^2 / (2 m),
//   with D the drag (the lift is normal to W). Over a rotation or flutter cycle the drag
//   coefficient averages to the rotating plate's cycle mean Cbar_D(omega*) (docs/models/
//   static-coefficients.md), at least C_D,ref = min of Cbar_D over 0 <= omega* <= 4 (0.63 with the ESTIMATE
//   defaults). So |W| relaxes towards the still-air terminal speed
//   V_t = sqrt(2 m g / (rho A C_D,ref)) (8.7 m/s for the reference plate) and stays below
//   max(|W0|, V_t); the fluctuation of |W| within a cycle is covered by the factor 4 on omega*.
//   In the air's frame the drag only takes kinetic energy and the lift does no work, so also
//   |W|^2 <= |W0|^2 + 2 g H. Hence V_max = min(sqrt(|W0|^2 + 2 g H), max(|W0|, V_t)).
// V_max does not grow with the release height beyond the terminal speed: a 2000 m release keeps
// the reference case's bound dt < 9.82e-3 s. The AeroPlugin's run-time rotation guard
// (wb::SimulationError) remains the safety net (e.g. for a very light plate's first steps).
struct StepBound {
	double cd_ref = 0;      // C_D,ref [-] (0 for model none)
	double v_terminal = 0;  // V_t [m/s] (infinite if C_D,ref <= 0 or model none)
	double v_max = 0;       // V_max [m/s]
	double omega_spin = 0;  // [rad/s]
	double omega_max = 0;   // [rad/s]
	double dt_max = 0;      // (pi/4) / omega_max [s]; infinite when omega_max = 0
};
// Throws InputError naming --coefficients if the table cannot be read.
StepBound stepBound(const FlightConfig& c);
double maxStableDt(const FlightConfig& c);

// Throws wb::InputError naming the option (e.g. "--mass = -1 kg is out of range: must be > 0 kg"):
// every option's own range (flight_options.h), the height above the plate's lowest point, the
// step bound, duration / dt <= 1e7 steps.
void validateFlightConfig(const FlightConfig& c);

// Creates the force model once: a coefficient file that does not parse (its line named), and a
// start that is not planar for a planar model (qs1, qs2: --yaw = 0, --v0 with VZ = 0, --omega0
// along Z) throw wb::InputError naming the option. runFlight() does the same checks.
void validateFlightModel(const FlightConfig& c);

// The FNV-1a 64-bit hash of the coefficient file's bytes as 16 hex digits, "" without a file
// (the summary's coefficients.fnv1a64): a resumed sweep refuses a flight flown with another
// table under the same file name. Throws InputError naming --coefficients if it cannot be read.
std::string coefficientsFingerprint(const FlightConfig& c);

// True if g > 0: the groups and variables scaled by g (K, Fr_L, t*, Kt*, Kx*) are defined.
bool gravityScaled(const FlightConfig& c);

// q0 = q(+Y, yaw) * q(+Z, -alpha0).
btQuaternion initialOrientation(double alpha0_deg, double yaw_deg);

// A flight's rows are FlightRow (body_row.h). The final row has no step after it: its load comes
// from one extra call of the (quasi-steady) model on that state.

// Statistics of a coupled flight (the summary's cfd block).
struct CfdFlightStats {
	bool used = false;
	long dim = 0;
	double cells = 0;
	double substeps = 0;       // model calls (Bullet substeps, the hold's included)
	double fluid_steps = 0;
	double cell_steps = 0;
	double wall_seconds = 0;   // inside the model [s]
	long iterations = 0;       // implicit coupling
	int max_iterations = 0;
	int threads = 0;
};

struct FlightResult {
	std::vector<FlightRow> rows;   // steps 0, N, 2N, ... and the final state
	std::vector<FlightRow> all;    // every step (for classifiers and dimensionless curves)
	std::vector<FlightRow> hold_rows;  // every step of the hold before the release (t < 0, the body at rest)
	// dimensionless groups of the configuration (docs/models/conventions.md); K and Fr_L are 0 (and
	// null in the summary) when g = 0
	double K = 0, Fr_L = 0, D = 0;
	double mass = 0;
	btVector3 inertia_P{0, 0, 0};  // principal inertia [kg m^2]
	double flight_time = 0;        // impact time if landed, else the simulated time [s]
	bool landed = false;
	ImpactRecord impact;
	std::string flight_mode;       // the classifier's verdict (windborne/flight_mode.h)
	std::string flight_mode_reason;
	double span_rotation = 0;      // net rotation about the span axis [rad]
	int reversals = 0;             // rotation reversals the classifier counted
	double omega_star_mean = 0;    // mean |omega*| over the last third of the flight [-]
	std::string model;
	std::string coefficients_source;
	bool coefficients_estimate = true;
	std::string coefficients_fnv1a64;  // coefficientsFingerprint() of the table file ("" without one)
	long steps = 0;                // Bullet steps taken after the release
	double hold = 0;               // the hold before the release [s]
	CfdFlightStats cfd;
};

// What a flight reports after every step (its progress line) and how it can be stopped.
struct FlightProgress {
	double t = 0;            // since the release [s] (negative while the body is held)
	double t_end = 0;        // the latest end: --duration [s]
	double wall = 0;         // wall time since the start [s]
	long steps = 0;          // Bullet steps so far, the hold's included
	double height = 0;       // the centroid's height [m]
	double vy = 0;           // its vertical velocity [m/s]
};
struct FlightRunControl {
	std::function<void(const FlightProgress&)> progress;  // after every step (may be empty)
	// set from outside (a signal handler): the flight writes a checkpoint into --out-dir after the
	// step in progress and stops with FlightInterrupted
	const std::atomic<bool>* stop = nullptr;
};
// A flight stopped on request after writing its checkpoint.
class FlightInterrupted : public std::runtime_error {
public:
	FlightInterrupted(const std::string& checkpoint, double t)
		: std::runtime_error("interrupted at t = " + std::to_string(t) + " s; continue with --restart " + checkpoint),
		  m_checkpoint(checkpoint)
	{
	}
	const std::string& checkpoint() const { return m_checkpoint; }

private:
	std::string m_checkpoint;
};

// Flies one body. Throws InputError for bad input, SimulationError if the run breaks a guard,
// FlightInterrupted when control.stop was set (after writing a checkpoint). With
// --checkpoint-every S it writes DIR/checkpoint.bin (atomically) every S of simulated time;
// --restart FILE continues such a checkpoint (the same inputs, InputError otherwise) and ends with
// the result of the uninterrupted flight, bit for bit in free flight (Bullet's contact warm-start
// is not in a checkpoint).
FlightResult runFlight(const FlightConfig& c, const FlightRunControl& control = {});

// omega* = |w| L / V with V = |U e_x - v| floored at 1e-6 m/s (docs/models/static-coefficients.md).
double omegaStar(const FlightRow& r, const FlightConfig& c);

// Dimensionless trajectory variables (docs/models/conventions.md), with g = c.gravity:
// Kx* = K g x / U^2, Kt* = K g t / U; Ky* = K g (y - H) / U^2 (the drop, negative downwards).
// Defined only if gravityScaled(c) (callers check).
double ktStar(double t, const FlightResult& r, const FlightConfig& c);
double kxStar(double x, const FlightResult& r, const FlightConfig& c);
double ktStar(double t, double K, const FlightConfig& c);
double kxStar(double x, double K, const FlightConfig& c);

// Empirical references (docs/validation/sweep.md; validation only, never model inputs):
// Lin, Letchford & Holmes (2006): Kx* = 0.456 T^2 - 0.148 T^3 + 0.024 T^4 - 0.0014 T^5, T = Kt*,
// sigma 0.134 (unphysical past T ~ 7); u/U = 1 - exp(-sqrt(1.8 Kx*)), sigma_u 0.0814;
// the seed's Eq 24 rational fit to its CFD trajectories.
double linKxStar(double Kt);
double eq24KxStar(double Kt);
double linUOverU(double Kx);
constexpr double kLinSigmaKx = 0.134;   // = kLinFitSigma of windborne/dimensionless.h
constexpr double kLinSigmaU = 0.0814;   // = kLinSpeedSigma

// The summary JSON object (see docs/validation/sweep.md); K, Fr_L, t*, Kt*, Kx* are null when
// g = 0. `inputs` is flightInputs(c) (flight_options.h). The tools add "version" and
// "command_line" (provenance.h).
Json flightSummary(const FlightConfig& c, const FlightResult& r);

}  // namespace wb

#endif
