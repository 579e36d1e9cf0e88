// bench_force_models: the cost of each quasi-steady force model (none, qs1, qs2, qs3d) on N
// plates, against bare Bullet stepping of the same plates, measured side by side in one run.
//
// Scene: N reference plates (1 x 1 x 0.0254 m, 3 kg) on a cubic lattice 6 m apart, 100 m up, no
// ground, uniform wind 20 m/s along +X, plates launched at the wind speed (so that bare and loaded
// plates move alike and CCD costs the same), dt = 1 ms, one substep per step. Planar models get planar
// plates (3DOF), qs3d and none 6DOF plates. Per repetition a fresh world is built (untimed),
// warmed up for 20 steps, then S steps are timed:
//   bare:  stepSimulation only;
//   model: per step, gather the states (AeroBody), computeLoads, apply F dt and M dt as impulses
//          (the pre-tick pattern of the plugin), then stepSimulation.
// Bare and model repetitions alternate so machine-load drift hits both alike. Times are process
// CPU times (the machine is shared); OpenMP threads default to 1 (Bullet is single-threaded).
// The model's computeLoads alone is also timed (ns per plate).
//
// Usage: bench_force_models [--plates N] [--steps S] [--reps R] [--threads T]
// Last lines: <model>_overhead_ratio=<median model CPU / median bare CPU>.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <btBulletDynamicsCommon.h>

#include "cli.h"
#include "cli11_app.h"
#include "process_clock.h"
#include "provenance.h"
#include "windborne/force_model.h"
#include "windborne/plate.h"
#include "windborne/wind_field.h"

namespace {

using namespace wb;

double median(std::vector<double> v)
{
	std::sort(v.begin(), v.end());
	const std::size_t n = v.size();
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// a minimal Bullet world with N free plates
struct Scene {
	btDefaultCollisionConfiguration config;
	btCollisionDispatcher dispatcher{&config};
	btDbvtBroadphase broadphase;
	btSequentialImpulseConstraintSolver solver;
	btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
	std::vector<std::unique_ptr<Plate>> plates;

	Scene(int n, bool planar)
	{
		world.setGravity(btVector3(0, -9.81, 0));
		int side = 1;
		while (side * side * side < n) ++side;
		for (int k = 0; k < n; ++k)
		{
			PlateDef d = defaultPlateDef();
			d.planar = planar;
			const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
			d.x_WP = btVector3(6.0 * ix, 100.0 + 6.0 * iy, 6.0 * iz);
			const double alpha = (-80.0 + 17.0 * (k % 10)) * SIMD_PI / 180.0;
			d.q_WP = btQuaternion(btVector3(0, 0, 1), -alpha);
			if (!planar) d.q_WP = btQuaternion(btVector3(0, 1, 0), 0.1 * (k % 7)) * d.q_WP;
			// drifting with the wind, so bare and loaded plates both move fast (CCD active alike)
			d.v_WP = btVector3(20, 0, 0);
			plates.push_back(std::make_unique<Plate>(d));
			world.addRigidBody(plates.back()->body());
		}
	}
	~Scene()
	{
		for (auto& p : plates) world.removeRigidBody(p->body());
	}
};

struct Args {
	int plates = 1000, steps = 300, reps = 5, threads = 1;
};

// CPU seconds per step: bare (model == nullptr) or with the model's loads applied each step
double run(const Args& a, ForceModel* model, bool planar, const WindField& wind)
{
	Scene s(a.plates, planar);
	const double dt = 1e-3;
	std::vector<AeroBody> bodies(s.plates.size());
	std::vector<AeroLoad> loads(s.plates.size());
	for (std::size_t i = 0; i < bodies.size(); ++i)
	{
		bodies[i].geometry = s.plates[i]->geometry();
		bodies[i].id = int(i);
	}
	AeroContext ctx;
	ctx.dt = dt;
	ctx.wind = &wind;
	auto step = [&]()
	{
		if (model)
		{
			for (std::size_t i = 0; i < bodies.size(); ++i)
			{
				const btRigidBody* b = s.plates[i]->body();
				BodyState& st = bodies[i].state;
				st.x_WP = b->getCenterOfMassPosition();
				st.R_WP = b->getCenterOfMassTransform().getBasis();
				st.v_WP = b->getLinearVelocity();
				st.w_WP = b->getAngularVelocity();
			}
			model->computeLoads(ctx, bodies.data(), loads.data(), bodies.size());
			for (std::size_t i = 0; i < bodies.size(); ++i)
			{
				btRigidBody* b = s.plates[i]->body();
				b->applyCentralImpulse(loads[i].F_W * dt);
				b->applyTorqueImpulse(loads[i].M_W * dt);
			}
		}
		s.world.stepSimulation(dt, 0);
		ctx.t += dt;
	};
	for (int k = 0; k < 20; ++k) step();
	const double c0 = wb::processCpuSeconds();
	for (int k = 0; k < a.steps; ++k) step();
	return (wb::processCpuSeconds() - c0) / a.steps;
}

// CPU ns per plate of computeLoads alone on a fixed batch of states
double loadsOnly(ForceModel& model, int n, const WindField& wind)
{
	std::vector<AeroBody> bodies(static_cast<std::size_t>(n));
	for (int i = 0; i < n; ++i)
	{
		BodyState& st = bodies[std::size_t(i)].state;
		st.R_WP.setRotation(btQuaternion(btVector3(0, 0, 1), 0.37 * i));
		st.v_WP.setValue(0.01 * (i % 50), -0.2 * (i % 9), 0);
		st.w_WP.setValue(0, 0, 0.5 * (i % 13) - 3);
		st.x_WP.setValue(i, 100, 0);
	}
	std::vector<AeroLoad> loads(static_cast<std::size_t>(n));
	AeroContext ctx;
	ctx.wind = &wind;
	const int reps = 200;
	model.computeLoads(ctx, bodies.data(), loads.data(), bodies.size());
	const double c0 = wb::processCpuSeconds();
	for (int r = 0; r < reps; ++r) model.computeLoads(ctx, bodies.data(), loads.data(), bodies.size());
	return 1e9 * (wb::processCpuSeconds() - c0) / (double(reps) * n);
}

int runBench(int argc, char** argv)
{
	Args a;
	long plates = a.plates, steps = a.steps, reps = a.reps, threads = a.threads;
	CLI::App app("bench_force_models: the step cost of each force model against bare Bullet.", "bench_force_models");
	wb::setupToolApp(app, std::string("bench_force_models ") + wb::windborneVersion());
	wb::Cli11Options o(app);
	o.integer({"plates", "", "N", "", "plates of the scene"}, plates, 1, 100000);
	o.integer({"steps", "", "K", "", "timed steps"}, steps, 1, 100000);
	o.integer({"reps", "", "R", "", "repetitions"}, reps, 1, 100000);
	o.integer({"threads", "", "T", "", "OpenMP threads"}, threads, 1, 256);
	if (!wb::parseToolCommandLine(app, argc, argv, std::cout))
		return 0;
	a.plates = int(plates);
	a.steps = int(steps);
	a.reps = int(reps);
	a.threads = int(threads);
#ifdef _OPENMP
	omp_set_num_threads(a.threads);
#endif
	const UniformWind wind(btVector3(20, 0, 0));
	std::printf("bench_force_models: %d plates, %d timed steps x %d repetitions, dt = 1 ms, OpenMP threads = %d\n",
	            a.plates, a.steps, a.reps, a.threads);
	std::printf("%-6s %-8s %14s %14s %10s %18s\n", "model", "dof", "bare [us/step]", "model [us/step]", "ratio",
	            "loads only [ns/plate]");
	std::vector<std::string> lines;
	for (const std::string name : {"none", "qs1", "qs2", "qs3d"})
	{
		std::unique_ptr<ForceModel> model = makeForceModel(name);
		const bool planar = model->planar();
		std::vector<double> bare, with;
		for (int r = 0; r < a.reps; ++r)
		{
			bare.push_back(run(a, nullptr, planar, wind));
			with.push_back(run(a, model.get(), planar, wind));
		}
		const double mb = median(bare), mw = median(with);
		const double ns = loadsOnly(*model, a.plates, wind);
		std::printf("%-6s %-8s %14.1f %14.1f %10.3f %18.1f\n", name.c_str(), planar ? "3DOF" : "6DOF", 1e6 * mb,
		            1e6 * mw, mw / mb, ns);
		char buf[96];
		std::snprintf(buf, sizeof buf, "%s_overhead_ratio=%.3f", name.c_str(), mw / mb);
		lines.push_back(buf);
	}
	for (const std::string& l : lines) std::printf("%s\n", l.c_str());
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("bench_force_models", runBench, argc, argv);
}
