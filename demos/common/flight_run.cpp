// windborne demos: one flight from release to landing (see flight.h): the Bullet world, the hold,
// the steps, the coupled model's outputs and the checkpoints.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/ConstraintSolver/btHingeConstraint.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>

#include "atomic_file.h"
#include "cfd_flight_outputs.h"
#include "flight.h"
#include "flight_internal.h"
#include "flight_options.h"
#include "windborne/cfd/cfd_model.h"
#include "windborne/errors.h"
#include "windborne/flight_mode.h"

namespace wb {

namespace {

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

// --- checkpoints ----------------------------------------------------------------------------------

constexpr char kMagic[8] = {'W', 'B', 'F', 'L', 'I', 'G', 'H', '1'};

template <class T>
void put(std::string& s, const T& v)
{
	s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

struct Reader {
	const std::string& b;
	const std::string& path;
	std::size_t pos = 0;
	template <class T>
	T get()
	{
		if (pos + sizeof(T) > b.size())
			throw InputError("--restart = '" + path + "' is truncated or not a wb_flight checkpoint");
		T v;
		std::memcpy(&v, b.data() + pos, sizeof(T));
		pos += sizeof(T);
		return v;
	}
	std::string bytes()
	{
		const auto n = get<std::uint64_t>();
		if (pos + n > b.size()) throw InputError("--restart = '" + path + "' is truncated or not a wb_flight checkpoint");
		std::string s = b.substr(pos, n);
		pos += n;
		return s;
	}
};

void putRow(std::string& s, const FlightRow& r)
{
	const double v[20] = {r.t, r.x_WP.x(), r.x_WP.y(), r.x_WP.z(), r.q_WP.w(), r.q_WP.x(), r.q_WP.y(), r.q_WP.z(),
	                      r.v_WP.x(), r.v_WP.y(), r.v_WP.z(), r.w_WP.x(), r.w_WP.y(), r.w_WP.z(),
	                      r.F_W.x(), r.F_W.y(), r.F_W.z(), r.M_W.x(), r.M_W.y(), r.M_W.z()};
	s.append(reinterpret_cast<const char*>(v), sizeof v);
	put<std::int64_t>(s, r.step);
}

FlightRow getRow(Reader& rd)
{
	double v[20];
	for (double& x : v) x = rd.get<double>();
	FlightRow r;
	r.t = v[0];
	r.x_WP.setValue(v[1], v[2], v[3]);
	r.q_WP = btQuaternion(v[5], v[6], v[7], v[4]);
	r.v_WP.setValue(v[8], v[9], v[10]);
	r.w_WP.setValue(v[11], v[12], v[13]);
	r.F_W.setValue(v[14], v[15], v[16]);
	r.M_W.setValue(v[17], v[18], v[19]);
	r.step = long(rd.get<std::int64_t>());
	return r;
}

// everything of a running flight that its continuation needs
struct LoopState {
	long step = 0;            // steps after the release
	long totalSteps = 0;      // all Bullet steps, the hold's included
	bool released = false;
	double nextCheckpoint = 0;
	std::vector<FlightRow> rows;
	std::vector<FlightRow> holdRows;  // the hold: the body at rest, the loads as the flow develops
};

std::string checkpointBytes(const FlightConfig& c, const LoopState& ls, const AeroPlugin& plugin, const CfdFlightOutputs* out)
{
	std::string s(kMagic, 8);
	const std::string inputs = flightInputs(c).dump(0);
	put<std::uint64_t>(s, inputs.size());
	s += inputs;
	put<std::int64_t>(s, ls.step);
	put<std::int64_t>(s, ls.totalSteps);
	put<std::uint8_t>(s, ls.released ? 1 : 0);
	put<double>(s, ls.nextCheckpoint);
	put<double>(s, out ? out->nextVtk() : 0.0);
	put<double>(s, out ? out->nextSnapshot() : 0.0);
	put<std::int64_t>(s, out ? out->vtkIndex() : 0);
	put<std::int64_t>(s, out ? out->snapshotIndex() : 0);
	put<std::uint64_t>(s, ls.rows.size());
	for (const FlightRow& r : ls.rows) putRow(s, r);
	put<std::uint64_t>(s, ls.holdRows.size());
	for (const FlightRow& r : ls.holdRows) putRow(s, r);
	const std::string ps = plugin.saveState();
	put<std::uint64_t>(s, ps.size());
	s += ps;
	s.append(kMagic, 8);
	return s;
}

void writeCheckpoint(const std::string& path, const std::string& bytes)
{
	std::error_code ec;
	const std::filesystem::path dir = std::filesystem::path(path).parent_path();
	if (!dir.empty()) std::filesystem::create_directories(dir, ec);
	writeFileAtomically(path, bytes);
}

void loadCheckpoint(const FlightConfig& c, LoopState& ls, AeroPlugin& plugin, CfdFlightOutputs* out)
{
	const std::string& path = c.cfd.restart;
	std::ifstream in(path, std::ios::binary);
	if (!in) throw InputError("--restart = '" + path + "' cannot be read (missing or unreadable file)");
	const std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
	if (b.size() < 16 || std::memcmp(b.data(), kMagic, 8) != 0 || std::memcmp(b.data() + b.size() - 8, kMagic, 8) != 0)
		throw InputError("--restart = '" + path + "' is not a complete wb_flight checkpoint");
	Reader rd{b, path, 8};
	const std::string inputs = rd.bytes();
	// the same flight: every option that defines it (outputs and threads may differ)
	const Json recorded = parseJson(inputs);
	InputDifference d;
	if (!sameFlightInputs(recorded, c, d))
		throw InputError("--restart = '" + path + "' was written with " + d.option + " = " + d.recorded + ", this run has " +
		                 d.current + ": restart with the options of the first run");
	ls.step = long(rd.get<std::int64_t>());
	ls.totalSteps = long(rd.get<std::int64_t>());
	ls.released = rd.get<std::uint8_t>() != 0;
	ls.nextCheckpoint = rd.get<double>();
	const double nv = rd.get<double>(), ns = rd.get<double>();
	const long iv = long(rd.get<std::int64_t>()), is = long(rd.get<std::int64_t>());
	const auto nrows = rd.get<std::uint64_t>();
	ls.rows.clear();
	ls.rows.reserve(nrows);
	for (std::uint64_t k = 0; k < nrows; ++k) ls.rows.push_back(getRow(rd));
	const auto nhold = rd.get<std::uint64_t>();
	ls.holdRows.clear();
	for (std::uint64_t k = 0; k < nhold; ++k) ls.holdRows.push_back(getRow(rd));
	try {
		plugin.loadState(rd.bytes());
	} catch (const InputError& e) {
		throw InputError("--restart = '" + path + "': " + e.what());
	}
	if (out) out->setState(nv, ns, iv, is);
}

}  // namespace

FlightResult runFlight(const FlightConfig& c, const FlightRunControl& control)
{
	const auto wallStart = std::chrono::steady_clock::now();
	validateFlightConfig(c);
	FlightResult res;
	res.model = c.model;

	const CoefficientInfo info = coefficientInfo(c);
	res.coefficients_source = info.source;
	res.coefficients_estimate = info.estimate;
	res.coefficients_fnv1a64 = coefficientsFingerprint(c);

	// the force model (coefficient-file errors name --coefficients; a planar model's start is checked)
	const std::unique_ptr<ForceModel> model = makeModel(c);
	cfd::CfdAeroModel* cfdModel = dynamic_cast<cfd::CfdAeroModel*>(model.get());

	// the world: gravity, ground plane y = 0. One body meets one plane, so the contact pools are
	// small: Bullet zeroes its 4096-entry default pools in every world (about 1 ms, a sixth of a
	// QS3D flight in an ensemble), and a full pool falls back to the heap.
	btDefaultCollisionConstructionInfo poolSizes;
	poolSizes.m_defaultMaxPersistentManifoldPoolSize = 64;
	poolSizes.m_defaultMaxCollisionAlgorithmPoolSize = 64;
	btDefaultCollisionConfiguration config(poolSizes);
	btCollisionDispatcher dispatcher(&config);
	btDbvtBroadphase broadphase;
	btSequentialImpulseConstraintSolver solver;
	btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
	world.setGravity(btVector3(0, -c.gravity, 0));
	btStaticPlaneShape groundShape(btVector3(0, 1, 0), 0);
	btRigidBody::btRigidBodyConstructionInfo gi(0, nullptr, &groundShape);
	btRigidBody ground(gi);
	world.addRigidBody(&ground);

	// the body: centroid (0, H, 0), q0 = q(+Y, yaw) q(+Z, -alpha0); at rest while held, then
	// released with velocity v0 and spin omega0
	const double hold = cfdModel ? c.cfd.hold : 0.0;
	DebrisDef def;
	def.shape = flightShape(c);
	def.mass = c.mass;
	def.x_WP = btVector3(0, c.height, 0);
	def.q_WP = initialOrientation(c.alpha0_deg, c.yaw_deg);
	def.v_WP = hold > 0 ? btVector3(0, 0, 0) : c.v0_WP;
	def.w_WP = hold > 0 ? btVector3(0, 0, 0) : c.w0_WP;
	def.planar = model->planar();
	Debris body(def);
	btRigidBody* rb = body.body();
	world.addRigidBody(rb);
	std::unique_ptr<btHingeConstraint> hinge;
	if (c.hinge)
	{
		// pinned at the centroid, free about the body's span axis (body z)
		hinge = std::make_unique<btHingeConstraint>(*rb, btVector3(0, 0, 0), btVector3(0, 0, 1));
		world.addConstraint(hinge.get());
	}

	const std::unique_ptr<WindField> windField = makeFlightWind(c);
	const WindField& wind = *windField;
	AeroPluginDef pd;
	pd.air_density = c.air_density;
	pd.wind = &wind;
	pd.model = model.get();
	pd.gravity_W = world.getGravity();
	AeroPlugin plugin(pd);
	const int id = plugin.addDebris(body);
	plugin.install(&world);
	struct Cleanup {
		btDiscreteDynamicsWorld& w;
		AeroPlugin& p;
		btRigidBody* a;
		btRigidBody* b;
		btTypedConstraint* h;
		~Cleanup()
		{
			p.uninstall();
			if (h) w.removeConstraint(h);
			w.removeRigidBody(a);
			w.removeRigidBody(b);
		}
	} cleanup{world, plugin, rb, &ground, hinge.get()};

	res.mass = body.mass();
	res.inertia_P = body.inertia_P();
	res.hold = hold;
	const Dimensionless g = dimensionlessGroups(c, body.inertia_P().z());
	res.K = g.K;
	res.Fr_L = g.Fr_L;
	res.D = g.D;

	std::unique_ptr<CfdFlightOutputs> outputs;
	if (cfdModel && (c.cfd.vtk_every > 0 || c.cfd.snapshot_every > 0))
		outputs = std::make_unique<CfdFlightOutputs>(c.cfd.out_dir, c.cfd.vtk_every, c.cfd.snapshot_every, c.air_density);

	// held at the initial pose with the motion filters zero; the release restores them
	const btVector3 lf = rb->getLinearFactor(), af = rb->getAngularFactor();
	auto release = [&]() {
		rb->setLinearFactor(lf);
		rb->setAngularFactor(af);
		rb->setLinearVelocity(c.v0_WP * lf);
		rb->setAngularVelocity(c.w0_WP * af);
	};
	LoopState ls;
	ls.nextCheckpoint = c.cfd.checkpoint_every;
	const std::string checkpointPath = c.cfd.out_dir + "/checkpoint.bin";
	if (!c.cfd.restart.empty())
	{
		loadCheckpoint(c, ls, plugin, outputs.get());
		if (outputs) outputs->resume(plugin.time() - hold);
		if (!ls.released)
		{
			rb->setLinearFactor(btVector3(0, 0, 0));
			rb->setAngularFactor(btVector3(0, 0, 0));
		}
	}
	else if (hold > 0)
	{
		rb->setLinearFactor(btVector3(0, 0, 0));
		rb->setAngularFactor(btVector3(0, 0, 0));
	}
	else
		ls.released = true;

	// steps of --dt, or shorter where the model asks (the coupled model's CFL step); the flight
	// ends at the first contact or --duration after the release
	const double tEnd = hold + c.duration;
	auto stepLength = [&](double t) {
		double dt = std::min(c.dt, model->preferredStep());
		if (!ls.released) dt = std::min(dt, hold - t);
		else dt = std::min(dt, tEnd - t);
		return dt;
	};
	if (ls.released && ls.rows.empty()) ls.rows.push_back(bodyStateRow(rb, plugin.time() - hold, ls.step));
	while (true)
	{
		const double t = plugin.time();
		if (!ls.released && t >= hold - 1e-12)
		{
			release();
			ls.released = true;
			ls.rows.push_back(bodyStateRow(rb, t - hold, ls.step));
		}
		if (ls.released && (t >= tEnd - 1e-12 || plugin.impact(id).happened)) break;
		const double dt = stepLength(t);
		if (!ls.released) ls.holdRows.push_back(bodyStateRow(rb, t - hold, -1));
		world.stepSimulation(dt, 0);
		++ls.totalSteps;
		if (!ls.released)
		{
			ls.holdRows.back().F_W = plugin.lastLoad(id).F_W;
			ls.holdRows.back().M_W = plugin.lastLoad(id).M_W;
		}
		else
		{
			FlightRow& last = ls.rows.back();
			last.F_W = plugin.lastLoad(id).F_W;
			last.M_W = plugin.lastLoad(id).M_W;
			++ls.step;
			ls.rows.push_back(bodyStateRow(rb, plugin.time() - hold, ls.step));
		}
		const double tr = plugin.time() - hold;
		if (outputs) outputs->afterStep(*cfdModel, tr, plugin.time());
		if (control.progress)
		{
			FlightProgress p;
			p.t = tr;
			p.t_end = c.duration;
			p.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
			p.steps = ls.totalSteps;
			p.height = rb->getCenterOfMassPosition().y();
			p.vy = rb->getLinearVelocity().y();
			control.progress(p);
		}
		const bool stop = control.stop && control.stop->load();
		const bool due = c.cfd.checkpoint_every > 0 && tr >= ls.nextCheckpoint - 1e-12;
		if (due)
			while (ls.nextCheckpoint <= tr + 1e-12) ls.nextCheckpoint += c.cfd.checkpoint_every;
		if (due || stop) writeCheckpoint(checkpointPath, checkpointBytes(c, ls, plugin, outputs.get()));
		if (stop) throw FlightInterrupted(checkpointPath, tr);
		if (ls.released && ls.step > kMaxSteps)
			throw InputError("--duration / --dt = " + formatNumber(c.duration / c.dt) + " steps is out of range: the flight took more than " +
			                 formatNumber(kMaxSteps) + " steps");
	}
	res.steps = ls.step;
	res.all = std::move(ls.rows);
	for (std::size_t k = 0; k < ls.holdRows.size(); ++k)
		if (long(k) % c.every == 0) res.hold_rows.push_back(ls.holdRows[k]);

	// the final state's load, computed the same way the plugin would (one model call). Only a
	// memoryless model (quasi-steady, none) may be called an extra time; a stateful one (the coupled
	// CFD model would advance its fluid) gets the last applied load instead.
	FlightRow& last = res.all.back();
	if (!model->memoryless())
	{
		last.F_W = plugin.lastLoad(id).F_W;
		last.M_W = plugin.lastLoad(id).M_W;
	}
	else
	{
		AeroBody b;
		b.shape = def.shape;
		b.geometry = def.shape.plateGeometry();
		b.state.x_WP = last.x_WP;
		b.state.R_WP = rb->getCenterOfMassTransform().getBasis();
		b.state.v_WP = last.v_WP;
		b.state.w_WP = last.w_WP;
		b.id = 0;
		AeroLoad L;
		AeroContext ctx;
		ctx.t = plugin.time();
		ctx.dt = c.dt;
		ctx.air_density = c.air_density;
		ctx.wind = &wind;
		ctx.gravity_W = world.getGravity();
		model->computeLoads(ctx, &b, &L, 1);
		last.F_W = L.F_W;
		last.M_W = L.M_W;
	}

	res.impact = plugin.impact(id);
	res.landed = res.impact.happened;
	if (res.landed) res.impact.t -= hold;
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
	if (cfdModel)
	{
		const cfd::CfdStats& st = cfdModel->stats();
		res.cfd.used = true;
		res.cfd.dim = c.cfd.dim;
		res.cfd.cells = double(cfdModel->cellsPerBox());
		res.cfd.substeps = double(st.substeps);
		res.cfd.fluid_steps = double(st.fluid_steps);
		res.cfd.cell_steps = st.cell_steps;
		res.cfd.wall_seconds = st.wall_seconds;
		res.cfd.iterations = st.iterations;
		res.cfd.max_iterations = st.max_iterations_used;
		res.cfd.threads = cfdModel->boxes().empty() ? 0 : cfdModel->boxes()[0].solver->threads();
	}
	return res;
}

}  // namespace wb
