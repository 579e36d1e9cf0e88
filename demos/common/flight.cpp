#include "flight.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include "cli.h"
#include "windborne/coefficients.h"
#include "windborne/dimensionless.h"
#include "windborne/errors.h"
#include "windborne/flight_mode.h"
#include "windborne/force_model.h"
#include "windborne/wind_field.h"

namespace wb {

namespace {

constexpr double kG = kGravity;          // [m/s^2], qs-models.md section 1
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMaxSteps = 1e7;        // memory bound on duration / dt
constexpr double kOmegaStarBound = 4.0;  // a-priori bound on |omega*| for the dt guard

// lowest point of the oriented plate below its centroid [m]: sum of half-extents times |R_col.y|
double lowestPointDepth(const FlightConfig& c)
{
	const btMatrix3x3 R(initialOrientation(c.alpha0_deg, c.yaw_deg));
	const double half[3] = {0.5 * c.geometry.length, 0.5 * c.geometry.thickness, 0.5 * c.geometry.width};
	double d = 0;
	for (int k = 0; k < 3; ++k) d += half[k] * std::fabs(R[1][k]);
	return d;
}

FlightRow readState(const btRigidBody* b, double t, long step)
{
	FlightRow r;
	r.t = t;
	r.step = step;
	const btTransform& X = b->getCenterOfMassTransform();
	r.x_WP = X.getOrigin();
	r.q_WP = X.getRotation();
	r.v_WP = b->getLinearVelocity();
	r.w_WP = b->getAngularVelocity();
	return r;
}

struct CoefficientInfo {
	std::string source;
	bool estimate = true;
};

// the rotating-plate table in use (windborne/coefficients.h); a file is parsed here, so its
// errors (with the line number) come before the flight
CoefficientInfo coefficientInfo(const FlightConfig& c)
{
	if (c.coefficients.empty()) {
		if (c.model == "none") return {"not used (model none)", false};
		const RotatingCoefficients rc;
		return {rc.source(), rc.isEstimate()};
	}
	try {
		const RotatingCoefficients rc = RotatingCoefficients::fromCsv(c.coefficients);
		return {rc.source(), rc.isEstimate()};
	} catch (const InputError& e) {
		throw InputError("--coefficients = '" + c.coefficients + "': " + e.what());
	}
}

struct Dimensionless {
	double K, Fr_L, D;
};

// qs-models.md section 1: K = rho U^2 A / (2 m g), Fr_L = U / sqrt(g L), D = m L^2 / Izz
Dimensionless dimensionlessGroups(const FlightConfig& c, double Izz)
{
	return {tachikawaNumber(c.air_density, c.wind, c.geometry.area(), c.mass), froudeNumber(c.wind, c.geometry.length),
	        inertiaParameter(c.mass, c.geometry.length, Izz)};
}

// the classifier of windborne/flight_mode.h over the flight up to the impact state
FlightModeResult classifyFlight(const FlightResult& r)
{
	RotationHistory h;
	for (const FlightRow& row : r.all) {
		if (r.landed && row.t > r.flight_time) break;
		h.add(row.t, row.w_WP, &row.q_WP);
	}
	return classifyFlightMode(h);
}

}  // namespace

btQuaternion initialOrientation(double alpha0_deg, double yaw_deg)
{
	const btQuaternion pitch(btVector3(0, 0, 1), -alpha0_deg * kDeg);
	const btQuaternion yaw(btVector3(0, 1, 0), yaw_deg * kDeg);
	return yaw * pitch;
}

double maxStableDt(const FlightConfig& c)
{
	const double vRef = std::max(std::fabs(c.wind), std::sqrt(2.0 * kG * std::max(c.height, 0.0)));
	const double omegaBound = kOmegaStarBound * vRef / c.geometry.length;
	return 0.25 * kPi / omegaBound;
}

void validateFlightConfig(const FlightConfig& c)
{
	bool known = false;
	for (const std::string& n : forceModelNames()) known = known || n == c.model;
	if (!known) {
		std::string list;
		for (const std::string& n : forceModelNames()) list += (list.empty() ? "" : ", ") + n;
		throw InputError("--model = '" + c.model + "' is not accepted: must be one of " + list);
	}
	requireInRange("alpha0", c.alpha0_deg, Range::closed(-180, 180), "deg");
	requireInRange("yaw", c.yaw_deg, Range::closed(-180, 180), "deg");
	requireInRange("wind", c.wind, Range::positive(), "m/s");
	requireInRange("length", c.geometry.length, Range::positive(), "m");
	requireInRange("width", c.geometry.width, Range::positive(), "m");
	requireInRange("thickness", c.geometry.thickness, Range::positive(), "m");
	requireInRange("mass", c.mass, Range::positive(), "kg");
	requireInRange("air-density", c.air_density, Range::positive(), "kg/m^3");
	// the plate must start clear of the ground: above its thickness and its lowest point
	const Range heightRange = Range::above(std::max(c.geometry.thickness, lowestPointDepth(c)));
	if (!heightRange.contains(c.height))
		throw InputError("--height = " + formatNumber(c.height) + " m is out of range: " + heightRange.describe("m") +
		                 " (above the thickness and the plate's lowest point at this --alpha0 and --yaw)");
	requireInRange("duration", c.duration, Range::positive(), "s");
	const Range dtRange = Range::open(0, maxStableDt(c));
	if (!dtRange.contains(c.dt))
		throw InputError("--dt = " + formatNumber(c.dt) + " s is out of range: " + dtRange.describe("s") +
		                 " (rotation guard |omega| dt < pi/4 with |omega| <= 4 V / L, V = max(U, sqrt(2 g H)))");
	if (c.duration / c.dt > kMaxSteps)
		throw InputError("--duration / --dt = " + formatNumber(c.duration / c.dt) +
		                 " steps is out of range: must be <= " + formatNumber(kMaxSteps) + " steps");
	if (c.every < 1)
		throw InputError("--every = " + std::to_string(c.every) + " is out of range: must be >= 1");
	if (!c.coefficients.empty()) {
		std::ifstream in(c.coefficients);
		if (!in) throw InputError("--coefficients = '" + c.coefficients + "' cannot be read (missing or unreadable file)");
	}
}

double omegaStar(const FlightRow& r, const FlightConfig& c)
{
	const btVector3 Wv = btVector3(c.wind, 0, 0) - r.v_WP;
	const double V = std::max(Wv.length(), 1e-6);
	return r.w_WP.length() * c.geometry.length / V;
}

double ktStar(double t, const FlightResult& r, const FlightConfig& c)
{
	return kScaledTime(r.K, t, c.wind);
}

double kxStar(double x, const FlightResult& r, const FlightConfig& c)
{
	return kScaledDistance(r.K, x, c.wind);
}

FlightResult runFlight(const FlightConfig& c)
{
	validateFlightConfig(c);
	FlightResult res;
	res.model = c.model;

	const CoefficientInfo info = coefficientInfo(c);
	res.coefficients_source = info.source;
	res.coefficients_estimate = info.estimate;

	// the force model (coefficient-file errors name --coefficients)
	ForceModelOptions opt;
	opt.coefficient_file = c.coefficients;
	std::unique_ptr<ForceModel> model;
	try {
		model = makeForceModel(c.model, opt);
	} catch (const InputError& e) {
		if (c.coefficients.empty()) throw;
		throw InputError("--coefficients = '" + c.coefficients + "': " + e.what());
	}
	if (model->planar() && c.yaw_deg != 0)
		throw InputError("--yaw = " + formatNumber(c.yaw_deg) + " deg is out of range: must be 0 deg for the planar model " + c.model);

	// the world: gravity, ground plane y = 0
	btDefaultCollisionConfiguration config;
	btCollisionDispatcher dispatcher(&config);
	btDbvtBroadphase broadphase;
	btSequentialImpulseConstraintSolver solver;
	btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
	world.setGravity(btVector3(0, -kG, 0));
	btStaticPlaneShape groundShape(btVector3(0, 1, 0), 0);
	btRigidBody::btRigidBodyConstructionInfo gi(0, nullptr, &groundShape);
	btRigidBody ground(gi);
	world.addRigidBody(&ground);

	// the plate at rest, centroid (0, H, 0), q0 = q(+Y, yaw) q(+Z, -alpha0)
	PlateDef def;
	def.geometry = c.geometry;
	def.mass = c.mass;
	def.x_WP = btVector3(0, c.height, 0);
	def.q_WP = initialOrientation(c.alpha0_deg, c.yaw_deg);
	def.planar = model->planar();
	Plate plate(def);
	world.addRigidBody(plate.body());

	UniformWind wind(btVector3(c.wind, 0, 0));
	AeroPluginDef pd;
	pd.air_density = c.air_density;
	pd.wind = &wind;
	pd.model = model.get();
	AeroPlugin plugin(pd);
	const int id = plugin.addPlate(plate);
	plugin.install(&world);

	res.mass = plate.mass();
	res.inertia_P = plate.inertia_P();
	const Dimensionless g = dimensionlessGroups(c, plate.inertia_P().z());
	res.K = g.K;
	res.Fr_L = g.Fr_L;
	res.D = g.D;

	// steps: record the state, step, attach the load applied in that step
	const long maxSteps = static_cast<long>(std::ceil(c.duration / c.dt - 1e-9));
	struct Cleanup {
		btDiscreteDynamicsWorld& w;
		AeroPlugin& p;
		btRigidBody* a;
		btRigidBody* b;
		~Cleanup()
		{
			p.uninstall();
			w.removeRigidBody(a);
			w.removeRigidBody(b);
		}
	} cleanup{world, plugin, plate.body(), &ground};
	long step = 0;
	res.all.reserve(static_cast<std::size_t>(maxSteps) + 1);
	for (; step < maxSteps; ++step) {
		FlightRow row = readState(plate.body(), plugin.time(), step);
		world.stepSimulation(c.dt, 0);
		row.F_W = plugin.lastLoad(id).F_W;
		row.M_W = plugin.lastLoad(id).M_W;
		res.all.push_back(row);
		if (plugin.impact(id).happened) {
			++step;
			break;
		}
	}
	res.steps = step;

	// the final state, its load computed the same way the plugin would (one model call). Only a
	// memoryless model (quasi-steady, none) may be called an extra time; a stateful one (a coupled
	// CFD model would advance its fluid) gets the last applied load instead.
	FlightRow last = readState(plate.body(), plugin.time(), step);
	const bool memoryless = dynamic_cast<QuasiSteadyModel*>(model.get()) || dynamic_cast<NoAeroModel*>(model.get());
	if (!memoryless) {
		last.F_W = plugin.lastLoad(id).F_W;
		last.M_W = plugin.lastLoad(id).M_W;
	} else {
		AeroBody b;
		b.geometry = c.geometry;
		b.state.x_WP = last.x_WP;
		b.state.R_WP = plate.body()->getCenterOfMassTransform().getBasis();
		b.state.v_WP = last.v_WP;
		b.state.w_WP = last.w_WP;
		b.id = 0;
		AeroLoad L;
		AeroContext ctx;
		ctx.t = last.t;
		ctx.dt = c.dt;
		ctx.air_density = c.air_density;
		ctx.wind = &wind;
		model->computeLoads(ctx, &b, &L, 1);
		last.F_W = L.F_W;
		last.M_W = L.M_W;
	}
	res.all.push_back(last);

	res.impact = plugin.impact(id);
	res.landed = res.impact.happened;
	res.flight_time = res.landed ? res.impact.t : last.t;

	// decimated rows: every N-th step and the final state
	for (const FlightRow& r : res.all)
		if (r.step % c.every == 0 || &r == &res.all.back()) res.rows.push_back(r);

	// mean |omega*| over the last third of the flight
	double sum = 0;
	long n = 0;
	for (const FlightRow& r : res.all)
		if (r.t >= res.flight_time * 2.0 / 3.0 && r.t <= res.flight_time) {
			sum += omegaStar(r, c);
			++n;
		}
	res.omega_star_mean = n > 0 ? sum / n : 0.0;
	const FlightModeResult mode = classifyFlight(res);
	res.flight_mode = flightModeName(mode.mode);
	res.flight_mode_reason = mode.reason;
	res.span_rotation = mode.span_angle;
	res.reversals = mode.reversals;
	return res;
}

double linKxStar(double T) { return linFit(T); }
double eq24KxStar(double T) { return eq24Fit(T); }
double linUOverU(double Kx) { return linSpeedFit(std::max(Kx, 0.0)); }

std::string trajectoryCsv(const FlightResult& r)
{
	std::string out = "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz\n";
	out.reserve(r.rows.size() * 260 + out.size());
	for (const FlightRow& row : r.rows) {
		const double v[20] = {row.t, row.x_WP.x(), row.x_WP.y(), row.x_WP.z(),
		                      row.q_WP.w(), row.q_WP.x(), row.q_WP.y(), row.q_WP.z(),
		                      row.v_WP.x(), row.v_WP.y(), row.v_WP.z(),
		                      row.w_WP.x(), row.w_WP.y(), row.w_WP.z(),
		                      row.F_W.x(), row.F_W.y(), row.F_W.z(),
		                      row.M_W.x(), row.M_W.y(), row.M_W.z()};
		for (int k = 0; k < 20; ++k) {
			if (k) out += ',';
			out += jsonNumber(v[k]);  // round-trip precision; throws on a non-finite value
		}
		out += '\n';
	}
	return out;
}

Json flightSummary(const FlightConfig& c, const FlightResult& r)
{
	Json j = Json::object();
	j.set("K", r.K);
	j.set("Fr_L", r.Fr_L);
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
		im.set("Kx_star", kxStar(r.impact.x_WP.x(), r, c));
		im.set("Kt_star", ktStar(r.impact.t, r, c));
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
	j.set("t_star", kG * r.flight_time / c.wind);
	j.set("Kt_star_end", ktStar(r.flight_time, r, c));
	j.set("Kx_star_end", kxStar(r.landed ? r.impact.x_WP.x() : r.all.back().x_WP.x(), r, c));
	j.set("model", Json(c.model));
	Json co = Json::object();
	co.set("source", Json(r.coefficients_source));
	co.set("estimate", Json(r.coefficients_estimate));
	if (r.coefficients_estimate)
		co.set("note", Json("rotating-plate mean/rms coefficients are ESTIMATE defaults (qs-models.md section 4), "
		                    "not published fits; supply --coefficients to replace them"));
	j.set("coefficients", co);
	j.set("steps", Json(r.steps));
	Json in = Json::object();
	in.set("model", Json(c.model));
	in.set("alpha0_deg", c.alpha0_deg);
	in.set("yaw_deg", c.yaw_deg);
	in.set("wind", c.wind);
	in.set("length", c.geometry.length);
	in.set("width", c.geometry.width);
	in.set("thickness", c.geometry.thickness);
	in.set("mass", c.mass);
	in.set("air_density", c.air_density);
	in.set("height", c.height);
	in.set("dt", c.dt);
	in.set("duration", c.duration);
	in.set("every", Json(c.every));
	in.set("coefficients", c.coefficients.empty() ? Json() : Json(c.coefficients));
	j.set("inputs", in);
	return j;
}

void declareSharedFlightOptions(CommandLine& cl)
{
	cl.option("model", "M", "force model: none, qs1, qs2, qs3d (default qs2; qs1/qs2 are planar)");
	cl.option("wind", "U", "uniform wind speed along +X [m/s] > 0 (default 20)");
	cl.option("length", "L", "chord L [m] > 0 (default 1.0)");
	cl.option("width", "W", "span W [m] > 0 (default 1.0)");
	cl.option("thickness", "T", "thickness [m] > 0 (default 0.0254)");
	cl.option("mass", "M", "mass [kg] > 0 (default 3.0)");
	cl.option("air-density", "RHO", "air density [kg/m^3] > 0 (default 1.225)");
	cl.option("height", "H", "initial centroid height [m] (default 10); plate must start clear of the ground");
	cl.option("dt", "DT", "time step = one Bullet substep [s] (default 1e-3); must be < (pi/4) / (4 V / L), "
	                      "V = max(U, sqrt(2 g H))");
	cl.option("duration", "S", "longest flight [s] > 0 (default 10)");
	cl.option("coefficients", "FILE", "rotating-plate coefficient table (default: the ESTIMATE defaults)");
}

void readSharedFlightOptions(const CommandLine& cl, FlightConfig& c)
{
	c.model = cl.text("model", c.model);
	c.wind = cl.number("wind", c.wind, Range::positive(), "m/s");
	c.geometry.length = cl.number("length", c.geometry.length, Range::positive(), "m");
	c.geometry.width = cl.number("width", c.geometry.width, Range::positive(), "m");
	c.geometry.thickness = cl.number("thickness", c.geometry.thickness, Range::positive(), "m");
	c.mass = cl.number("mass", c.mass, Range::positive(), "kg");
	c.air_density = cl.number("air-density", c.air_density, Range::positive(), "kg/m^3");
	c.height = cl.number("height", c.height, Range::positive(), "m");
	c.dt = cl.number("dt", c.dt, Range::positive(), "s");
	c.duration = cl.number("duration", c.duration, Range::positive(), "s");
	c.coefficients = cl.text("coefficients", c.coefficients);
}

}  // namespace wb
