// windborne demos: one plate, one flight, as a library function shared by wb_flight, wb_sweep
// and the tests.
//
// Scene: a Bullet double-precision world with gravity (0, -9.81, 0) m/s^2, a static ground plane
// y = 0, a uniform wind U along +X, one plate (PlateDef) released at rest with its centroid at
// (0, H, 0) and orientation q0 = q(+Y, yaw) * q(+Z, -alpha0) (qs-models.md section 2), and an
// AeroPlugin running the chosen force model. Each step is one Bullet substep of dt
// (stepSimulation(dt, 0)). The flight ends at the first contact of the plate with the ground
// (AeroPlugin impact record) or at `duration`, whichever comes first.
#ifndef WINDBORNE_DEMOS_FLIGHT_H
#define WINDBORNE_DEMOS_FLIGHT_H

#include <string>
#include <vector>

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include "cli.h"
#include "json.h"
#include "windborne/aero_plugin.h"
#include "windborne/plate.h"

namespace wb {

// Inputs of one flight. Defaults: the seed's reference case (qs-models.md section 1).
// Field names match the command-line options of wb_flight (--alpha0, --air-density ...), and
// validateFlightConfig() names the option in its errors.
struct FlightConfig {
	std::string model = "qs2";         // none, qs1, qs2, qs3d
	std::string coefficients;          // rotating-plate coefficient table; empty: ESTIMATE defaults
	double alpha0_deg = 30.0;          // initial angle of attack [deg], [-180, 180]
	double yaw_deg = 0.0;              // yaw about world +Y after the pitch [deg]; 0 for qs1/qs2
	double wind = 20.0;                // uniform wind speed along +X [m/s], > 0
	PlateGeometry geometry;            // 1.0 x 1.0 x 0.0254 m
	double mass = 3.0;                 // [kg]
	double air_density = 1.225;        // [kg/m^3]
	double height = 10.0;              // initial centroid height H [m], > thickness
	double dt = 1e-3;                  // step = Bullet substep [s]
	double duration = 10.0;            // longest flight [s]
	long every = 1;                    // keep every N-th step as a trajectory row (the last state always)
};

// Accepted dt [s]: dt < (pi/4) / omega_bound, omega_bound = 4 V_ref / L [rad/s] (omega* <= 4
// bounds the rotation rate, V_ref = max(U, sqrt(2 g H)) the largest relative wind speed expected)
// keeps |omega| dt below Bullet's pi/4 rotation guard (bullet-notes section 2.2).
double maxStableDt(const FlightConfig& c);

// Throws wb::InputError naming the option (e.g. "--mass = -1 kg is out of range: must be > 0 kg").
void validateFlightConfig(const FlightConfig& c);

// The options wb_flight and wb_sweep share, with the same names, meanings and defaults: --model,
// --wind, --length, --width, --thickness, --mass, --air-density, --height, --dt, --duration,
// --coefficients. declare...() adds them to a command line; read...() fills `c` from the parsed
// line (options not given keep the values already in `c`).
void declareSharedFlightOptions(CommandLine& cl);
void readSharedFlightOptions(const CommandLine& cl, FlightConfig& c);

// q0 = q(+Y, yaw) * q(+Z, -alpha0).
btQuaternion initialOrientation(double alpha0_deg, double yaw_deg);

// One trajectory row: the state at time t and the aerodynamic load computed from that state
// (the load applied in the step that starts at t). World frame, centroid, SI. The final row has
// no step after it: its load comes from one extra call of the (quasi-steady) model on that state.
struct FlightRow {
	double t = 0;            // [s]
	btVector3 x_WP{0, 0, 0};   // [m]
	btQuaternion q_WP{0, 0, 0, 1};
	btVector3 v_WP{0, 0, 0};   // [m/s]
	btVector3 w_WP{0, 0, 0};   // [rad/s]
	btVector3 F_W{0, 0, 0};    // aerodynamic force only [N]
	btVector3 M_W{0, 0, 0};    // aerodynamic moment about the centroid [N m]
	long step = 0;           // step index (t = step dt)
};

struct FlightResult {
	std::vector<FlightRow> rows;   // steps 0, N, 2N, ... and the final state
	std::vector<FlightRow> all;    // every step (for classifiers and dimensionless curves)
	// dimensionless groups of the configuration (qs-models.md section 1)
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
	long steps = 0;                // Bullet steps taken
};

// Flies one plate. Throws InputError for bad input, SimulationError if the run breaks a guard.
FlightResult runFlight(const FlightConfig& c);

// omega* = |w| L / V with V = |U e_x - v| floored at 1e-6 m/s (qs-models.md section 2).
double omegaStar(const FlightRow& r, const FlightConfig& c);

// Dimensionless trajectory variables (qs-models.md section 1): Kx* = K g x / U^2,
// Kt* = K g t / U; Ky* = K g (y - H) / U^2 (the drop, negative downwards).
double ktStar(double t, const FlightResult& r, const FlightConfig& c);
double kxStar(double x, const FlightResult& r, const FlightConfig& c);

// Empirical references (qs-models.md section 6; validation only, never model inputs):
// Lin, Letchford & Holmes (2006): Kx* = 0.456 T^2 - 0.148 T^3 + 0.024 T^4 - 0.0014 T^5, T = Kt*,
// sigma 0.134 (unphysical past T ~ 7); u/U = 1 - exp(-sqrt(1.8 Kx*)), sigma_u 0.0814;
// the seed's Eq 24 rational fit to its CFD trajectories.
double linKxStar(double Kt);
double eq24KxStar(double Kt);
double linUOverU(double Kx);
constexpr double kLinSigmaKx = 0.134;   // = kLinFitSigma of windborne/dimensionless.h
constexpr double kLinSigmaU = 0.0814;   // = kLinSpeedSigma

// The trajectory CSV (header t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz), atomic.
std::string trajectoryCsv(const FlightResult& r);
// The summary JSON object (see wb_flight --help and docs).
Json flightSummary(const FlightConfig& c, const FlightResult& r);

}  // namespace wb

#endif
