#include "flight.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include "cli.h"
#include "flight_internal.h"
#include "flight_options.h"
#include "windborne/coefficients.h"
#include "windborne/dimensionless.h"
#include "windborne/errors.h"
#include "windborne/flight_mode.h"
#include "windborne/force_model.h"
#include "windborne/wind_field.h"

namespace wb {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kOmegaStarBound = 4.0;  // a-priori bound on |omega*| for the dt guard

// lowest point of the oriented body below its centroid [m]: a sphere's radius, else the sum of
// half-extents times |R_col.y|
double lowestPointDepth(const FlightConfig& c)
{
	const BodyShape sh = flightShape(c);
	if (sh.kind == ShapeKind::Sphere) return sh.radius();
	const btMatrix3x3 R(initialOrientation(c.alpha0_deg, c.yaw_deg));
	double d = 0;
	for (int k = 0; k < 3; ++k) d += 0.5 * sh.extent_P[k] * std::fabs(R[1][k]);
	return d;
}

// the rotating-plate table of the configuration (ESTIMATE defaults without a file); a file that
// does not parse is reported under --coefficients, with its line
RotatingCoefficients rotatingCoefficients(const FlightConfig& c)
{
	if (c.coefficients.empty()) return RotatingCoefficients();
	try {
		return RotatingCoefficients::fromCsv(c.coefficients);
	} catch (const InputError& e) {
		throw InputError("--coefficients = '" + c.coefficients + "': " + e.what());
	}
}

// min of the cycle-mean drag Cbar_D(omega*) over 0 <= omega* <= 4 (the table's own rows and a
// fine grid; the table is linear between rows)
double minMeanDrag(const RotatingCoefficients& rc)
{
	double m = rc.meansAt(0.0).cd_mean;
	for (int i = 1; i <= 400; ++i) m = std::min(m, rc.meansAt(kOmegaStarBound * i / 400.0).cd_mean);
	for (const RotatingRow& row : rc.rows())
		if (row.omega_star <= kOmegaStarBound) m = std::min(m, rc.meansAt(row.omega_star).cd_mean);
	return m;
}

// the planar models' start: yaw 0, v0 in the XY plane, omega0 along Z
void requirePlanarStart(const FlightConfig& c, const ForceModel& model)
{
	if (!model.planar()) return;
	const std::string why = " for the planar model " + c.model;
	if (c.yaw_deg != 0)
		throw InputError("--yaw = " + formatNumber(c.yaw_deg) + " deg is out of range: must be 0 deg" + why);
	if (c.v0_WP.z() != 0)
		throw InputError("--v0 = " + vectorText(c.v0_WP, 3) + " m/s is out of range: VZ must be 0 m/s" + why +
		                 " (motion in the XY plane)");
	if (c.w0_WP.x() != 0 || c.w0_WP.y() != 0)
		throw InputError("--omega0 = " + vectorText(c.w0_WP, 3) + " rad/s is out of range: WX and WY must be 0 rad/s" +
		                 why + " (rotation about Z only)");
}

}  // namespace

// the rotating-plate table in use (windborne/coefficients.h); a file is parsed here, so its
// errors (with the line number) come before the flight
CoefficientInfo coefficientInfo(const FlightConfig& c)
{
	if (c.coefficients.empty() && c.model == "none") return {"not used (model none)", false};
	const RotatingCoefficients rc = rotatingCoefficients(c);
	return {rc.source(), rc.isEstimate()};
}

// docs/models/conventions.md: K = rho U^2 A / (2 m g), Fr_L = U / sqrt(g L), D = m L^2 / Izz; K and
// Fr_L are left 0 when g = 0 (undefined)
Dimensionless dimensionlessGroups(const FlightConfig& c, double Izz)
{
	const BodyShape sh = flightShape(c);
	const double L = sh.referenceLength();
	const double D = inertiaParameter(c.mass, L, Izz);
	if (!gravityScaled(c)) return {0.0, 0.0, D};
	return {tachikawaNumber(c.air_density, c.wind, sh.referenceArea(), c.mass, c.gravity), froudeNumber(c.wind, L, c.gravity), D};
}

BodyShape flightShape(const FlightConfig& c)
{
	if (c.shape == "sphere") return BodyShape::sphere(0.5 * c.geometry.length);
	if (c.shape == "box") return BodyShape::box(btVector3(c.geometry.length, c.geometry.thickness, c.geometry.width));
	return BodyShape::plate(c.geometry);
}

std::unique_ptr<ForceModel> makeModel(const FlightConfig& c)
{
	ForceModelOptions opt;
	if (c.model == "cfd")
	{
		// the coupled model's options, as its registry entry reads them (cfd_model.h)
		const CfdFlightConfig& f = c.cfd;
		opt.values = {{"cfd-dim", std::to_string(f.dim)},
		              {"cells-per-length", std::to_string(f.cells_per_length)},
		              {"box", vectorText(f.box, 3)},
		              {"wall", f.wall},
		              {"viscosity", formatNumber(f.viscosity)},
		              {"coupling", f.coupling},
		              {"threads", std::to_string(f.threads)},
		              {"fft", f.fft}};
		if (f.anchor[0] != 0 || f.anchor[1] != 0 || f.anchor[2] != 0) opt.values["anchor"] = vectorText(f.anchor, 3);
		if (!c.coefficients.empty())
			throw InputError("--coefficients = '" + c.coefficients + "' applies to the quasi-steady models, not to --model cfd");
		std::unique_ptr<ForceModel> model = makeForceModel(c.model, opt);
		requirePlanarStart(c, *model);
		return model;
	}
	opt.coefficient_file = c.coefficients;
	std::unique_ptr<ForceModel> model;
	try {
		model = makeForceModel(c.model, opt);
	} catch (const InputError& e) {
		if (c.coefficients.empty()) throw;
		throw InputError("--coefficients = '" + c.coefficients + "': " + e.what());
	}
	requirePlanarStart(c, *model);
	return model;
}


btQuaternion initialOrientation(double alpha0_deg, double yaw_deg)
{
	const btQuaternion pitch(btVector3(0, 0, 1), -alpha0_deg * kDeg);
	const btQuaternion yaw(btVector3(0, 1, 0), yaw_deg * kDeg);
	return yaw * pitch;
}

StepBound stepBound(const FlightConfig& c)
{
	StepBound b;
	const double inf = std::numeric_limits<double>::infinity();
	// torque-free spin bound: |omega|^2 <= w0.I w0 / I_min, body frame at release
	const btMatrix3x3 R(initialOrientation(c.alpha0_deg, c.yaw_deg));
	const btVector3 w0_P = R.transpose() * c.w0_WP;
	const btVector3 I = flightShape(c).inertia(c.mass);
	const double iMin = std::min(I.x(), std::min(I.y(), I.z()));
	b.omega_spin = std::sqrt(w0_P.dot(I * w0_P) / iMin);
	b.omega_max = b.omega_spin;
	b.v_terminal = inf;
	if (c.model != "none") {
		const double W0 = (btVector3(c.wind, 0, 0) - c.v0_WP).length();
		b.cd_ref = minMeanDrag(rotatingCoefficients(c));
		if (b.cd_ref > 0)
			b.v_terminal = std::sqrt(2.0 * c.mass * c.gravity / (c.air_density * flightShape(c).referenceArea() * b.cd_ref));
		const double vEnergy = std::sqrt(W0 * W0 + 2.0 * c.gravity * std::max(c.height, 0.0));
		b.v_max = std::min(vEnergy, std::max(W0, b.v_terminal));
		b.omega_max = std::max(kOmegaStarBound * b.v_max / c.geometry.length, b.omega_spin);
	}
	b.dt_max = b.omega_max > 0 ? 0.25 * kPi / b.omega_max : inf;
	return b;
}

double maxStableDt(const FlightConfig& c) { return stepBound(c).dt_max; }

bool gravityScaled(const FlightConfig& c) { return c.gravity > 0; }

std::string coefficientsFingerprint(const FlightConfig& c)
{
	if (c.coefficients.empty()) return "";
	std::ifstream in(c.coefficients, std::ios::binary);
	if (!in) throw InputError("--coefficients = '" + c.coefficients + "' cannot be read (missing or unreadable file)");
	std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64-bit offset basis and prime
	char ch;
	while (in.get(ch)) {
		h ^= static_cast<unsigned char>(ch);
		h *= 1099511628211ull;
	}
	char hex[17];
	std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
	return hex;
}

void validateFlightConfig(const FlightConfig& c)
{
	checkFlightOptionRanges(c);
	requireCfdOptionsUnused(c);
	if (c.shape != "plate" && c.model != "cfd" && c.model != "none")
		throw InputError("--shape = '" + c.shape + "' is out of range for --model " + c.model +
		                 ": the quasi-steady models fly plates only (use --model cfd for boxes and spheres)");
	if (c.model == "cfd" && c.cfd.dim == 2 && c.shape == "sphere")
		throw InputError("--shape = 'sphere' is out of range for --cfd-dim 2: a sphere has no 2D strip (use --cfd-dim 3)");
	// the plate must start clear of the ground: above its thickness and its lowest point
	const Range heightRange = Range::above(std::max(c.geometry.thickness, lowestPointDepth(c)));
	if (!heightRange.contains(c.height))
		throw InputError("--height = " + formatNumber(c.height) + " m is out of range: " + heightRange.describe("m") +
		                 " (above the thickness and the plate's lowest point at this --alpha0 and --yaw)");
	const StepBound b = stepBound(c);
	const Range dtRange = Range::open(0, b.dt_max);
	if (!dtRange.contains(c.dt)) {
		char why[200];
		std::snprintf(why, sizeof why, " (rotation guard |omega| dt < pi/4 with |omega| <= %.4g rad/s = max(4 V_max / L, omega_spin), V_max = %.4g m/s: see --help)",
		              b.omega_max, b.v_max);
		throw InputError("--dt = " + formatNumber(c.dt) + " s is out of range: " + dtRange.describe("s") + why);
	}
	if (c.duration / c.dt > kMaxSteps)
		throw InputError("--duration / --dt = " + formatNumber(c.duration / c.dt) +
		                 " steps is out of range: must be <= " + formatNumber(kMaxSteps) + " steps");
}

void validateFlightModel(const FlightConfig& c) { makeModel(c); }

double omegaStar(const FlightRow& r, const FlightConfig& c)
{
	const btVector3 Wv = btVector3(c.wind, 0, 0) - r.v_WP;
	const double V = std::max(Wv.length(), 1e-6);
	return r.w_WP.length() * c.geometry.length / V;
}

double ktStar(double t, double K, const FlightConfig& c) { return kScaledTime(K, t, c.wind, c.gravity); }

double kxStar(double x, double K, const FlightConfig& c) { return kScaledDistance(K, x, c.wind, c.gravity); }

double ktStar(double t, const FlightResult& r, const FlightConfig& c) { return ktStar(t, r.K, c); }

double kxStar(double x, const FlightResult& r, const FlightConfig& c) { return kxStar(x, r.K, c); }

double linKxStar(double T) { return linFit(T); }
double eq24KxStar(double T) { return eq24Fit(T); }
double linUOverU(double Kx) { return linSpeedFit(std::max(Kx, 0.0)); }

Json flightSummary(const FlightConfig& c, const FlightResult& r)
{
	// the groups and variables scaled by g are undefined for g = 0: null
	const bool scaled = gravityScaled(c);
	auto scaledValue = [scaled](double v) { return scaled ? Json(v) : Json(); };
	Json j = Json::object();
	j.set("K", scaledValue(r.K));
	j.set("Fr_L", scaledValue(r.Fr_L));
	j.set("D", r.D);
	j.set("flight_time", r.flight_time);
	j.set("landed", Json(r.landed));
	if (r.landed) {
		Json im = Json::object();
		im.set("t", r.impact.t);
		im.set("x", r.impact.x_WP.x());
		im.set("y", r.impact.x_WP.y());
		im.set("z", r.impact.x_WP.z());
		im.set("vx", r.impact.v_WP.x());
		im.set("vy", r.impact.v_WP.y());
		im.set("vz", r.impact.v_WP.z());
		im.set("speed", r.impact.speed);
		im.set("kinetic_energy", r.impact.kinetic_energy);
		im.set("momentum", r.impact.momentum);
		im.set("Kx_star", scaled ? Json(kxStar(r.impact.x_WP.x(), r, c)) : Json());
		im.set("Kt_star", scaled ? Json(ktStar(r.impact.t, r, c)) : Json());
		im.set("u_over_U", r.impact.v_WP.x() / c.wind);
		j.set("impact", im);
	} else {
		j.set("impact", Json());
	}
	j.set("flight_mode", Json(r.flight_mode));
	j.set("flight_mode_reason", Json(r.flight_mode_reason));
	j.set("span_rotation_rad", r.span_rotation);
	j.set("reversals", Json(r.reversals));
	j.set("omega_star_mean", r.omega_star_mean);
	j.set("t_star", scaled ? Json(scaledTime(r.flight_time, c.wind, c.gravity)) : Json());
	j.set("Kt_star_end", scaled ? Json(ktStar(r.flight_time, r, c)) : Json());
	j.set("Kx_star_end", scaled ? Json(kxStar(r.landed ? r.impact.x_WP.x() : r.all.back().x_WP.x(), r, c)) : Json());
	j.set("model", Json(c.model));
	Json co = Json::object();
	co.set("source", Json(r.coefficients_source));
	co.set("estimate", Json(r.coefficients_estimate));
	if (!r.coefficients_fnv1a64.empty()) co.set("fnv1a64", Json(r.coefficients_fnv1a64));
	if (r.coefficients_estimate)
		co.set("note", Json("rotating-plate mean/rms coefficients are ESTIMATE defaults (docs/models/static-coefficients.md), "
		                    "not published fits; supply --coefficients to replace them"));
	j.set("coefficients", co);
	j.set("steps", Json(r.steps));
	j.set("hold", r.hold);
	if (r.cfd.used) {
		Json f = Json::object();
		f.set("dim", Json(r.cfd.dim));
		f.set("cells", r.cfd.cells);
		f.set("cells_per_length", Json(c.cfd.cells_per_length));
		Json box = Json::array();
		for (double b : c.cfd.box) box.push(Json(b));
		f.set("box", box);
		f.set("wall", Json(c.cfd.wall));
		f.set("coupling", Json(c.cfd.coupling));
		f.set("steps", Json(r.steps));
		f.set("fluid_steps", r.cfd.fluid_steps);
		f.set("wall_seconds", r.cfd.wall_seconds);
		f.set("ns_per_cell_step", r.cfd.cell_steps > 0 ? Json(1e9 * r.cfd.wall_seconds / r.cfd.cell_steps) : Json());
		f.set("threads", Json(long(r.cfd.threads)));
		if (c.cfd.coupling == "implicit") {
			f.set("iterations", Json(r.cfd.iterations));
			f.set("iterations_per_step", r.cfd.substeps > 0 ? Json(double(r.cfd.iterations) / r.cfd.substeps) : Json());
			f.set("iterations_max", Json(long(r.cfd.max_iterations)));
		}
		j.set("cfd", f);
	}
	j.set("inputs", flightInputs(c));
	return j;
}

}  // namespace wb
