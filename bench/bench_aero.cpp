// bench_aero: the cost of windborne's QS2 aerodynamics on 1000 plates, against bare Bullet
// stepping of the same scene (same world, same plates, no plugin), measured in the same run.
//
// The scene is makeBenchmarkScene(1000) (demos/common/scene.h): plates on a 10 x 10 x 10 lattice
// 6 m apart, no ground, uniform wind 20 m/s, dt = 1 ms, CCD on (the plates' default), planar (QS2
// is a 3DOF model). The plates are launched at the wind speed, so in both runs they drift with the
// wind: bare and aero plates all stay above Bullet's CCD motion threshold and Bullet does the same
// collision (CCD sweep) work in both (the output counts them). Each repetition builds a fresh
// scene (untimed), steps 20 steps to warm up, then times S steps; bare and aero repetitions
// alternate so that machine load drifts hit both alike. The ratio is median(aero) / median(bare);
// min-based ratios printed too. The side-by-side is repeated with CCD off, Bullet's cheapest
// stepping of these bodies and so the strictest baseline (its ratio on its own line). A breakdown
// of the aero time is taken from instrumented scenes (CCD on and off): the plugin's pre-tick work
// (applyAerodynamics) and its post-step impact scan (updateAction) are timed separately through
// wrappers (also per plate); the QS2 model and the wind are timed alone with Google Benchmark.
//
// Times are process CPU times (all threads; OpenMP spin-waits included) because the machine is
// shared and its wall clock mostly measures the other processes; wall times are printed too.
// OpenMP threads default to 1 (bare Bullet is single-threaded); --threads N to change.
//
// Usage: bench_aero [--plates N] [--steps S] [--reps R] [--threads T] [Google Benchmark flags]
// The second-to-last line is aero_overhead_ratio_ccd_off=<the same ratio with CCD off>; the LAST
// output line is exactly aero_overhead_ratio=<median aero CPU time / median bare CPU time> for
// the scene as it is (CCD on).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cli.h"
#include "cli11_app.h"
#include "process_clock.h"
#include "provenance.h"
#include "scene.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

int gPlates = 1000;
int gSteps = 300;
int gReps = 7;

struct Timing
{
	double wall = 0, cpu = 0;  // [s]
	int ccd = 0;               // plates above the CCD motion threshold at the end
};

double median(std::vector<double> v)
{
	std::sort(v.begin(), v.end());
	const std::size_t n = v.size();
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool gCcd = true;  // false: the no-CCD variant (printed for information, not the final ratio)

SceneDef benchScene(bool aero)
{
	SceneDef def = makeBenchmarkScene(gPlates);
	def.aero = aero;
	for (PlateDef& p : def.plates) p.ccd = gCcd;
	return def;
}

// times `steps` steps of a fresh scene after a 20-step warm-up
Timing timeScene(bool aero, int steps)
{
	Scene s(benchScene(aero));
	for (int k = 0; k < 20; ++k) s.step();
	const double t0 = wb::wallSeconds();
	const double c0 = wb::processCpuSeconds();
	for (int k = 0; k < steps; ++k) s.step();
	Timing t;
	t.cpu = wb::processCpuSeconds() - c0;
	t.wall = wb::wallSeconds() - t0;
	// plates moving more than their CCD threshold in the last step (Bullet sweeps those)
	for (int i = 0; i < s.plateCount(); ++i)
	{
		const btRigidBody* b = s.plate(i).body();
		t.ccd += (b->getLinearVelocity() * s.def().dt).length2() > b->getCcdSquareMotionThreshold();
	}
	benchmark::DoNotOptimize(s.plate(0).body()->getCenterOfMassPosition());
	return t;
}

// instrumented aero scene: wrappers time the plugin's two hooks
struct Timers
{
	AeroPlugin* plugin = nullptr;
	double preTick = 0, action = 0;
};

void timedPreTick(btDynamicsWorld* world, btScalar dt)
{
	Timers* t = static_cast<Timers*>(world->getWorldUserInfo());
	const double a = wb::processCpuSeconds();
	t->plugin->applyAerodynamics(dt);
	t->preTick += wb::processCpuSeconds() - a;
}

class TimedAction : public btActionInterface
{
public:
	explicit TimedAction(Timers& t) : m_t(t) {}
	void updateAction(btCollisionWorld* world, btScalar dt) override
	{
		const double a = wb::processCpuSeconds();
		m_t.plugin->updateAction(world, dt);
		m_t.action += wb::processCpuSeconds() - a;
	}
	void debugDraw(btIDebugDraw*) override {}

private:
	Timers& m_t;
};

struct Breakdown
{
	double total = 0, preTick = 0, action = 0;
};

Breakdown instrumentedRun(int steps)
{
	Scene s(benchScene(true));
	Timers timers;
	timers.plugin = s.plugin();
	TimedAction action(timers);
	// replace the plugin's hooks by timing wrappers around the same public calls
	// (aero_plugin.h: "if you own the pre-tick callback, call applyAerodynamics yourself")
	s.world()->removeAction(s.plugin());
	s.world()->setInternalTickCallback(&timedPreTick, &timers, true);
	s.world()->addAction(&action);
	for (int k = 0; k < 20; ++k) s.step();
	timers.preTick = timers.action = 0;
	const double t0 = wb::processCpuSeconds();
	for (int k = 0; k < steps; ++k) s.step();
	Breakdown b;
	b.total = wb::processCpuSeconds() - t0;
	b.preTick = timers.preTick;
	b.action = timers.action;
	s.world()->removeAction(&action);
	s.world()->setInternalTickCallback(nullptr, nullptr, true);
	s.world()->addAction(s.plugin());  // the scene's destructor uninstalls it
	return b;
}

// the QS2 model and the wind alone on the benchmark's bodies (Google Benchmark)
std::vector<AeroBody> benchBodies()
{
	const SceneDef def = makeBenchmarkScene(gPlates);
	std::vector<AeroBody> bodies;
	for (std::size_t i = 0; i < def.plates.size(); ++i)
	{
		const PlateDef& p = def.plates[i];
		AeroBody b;
		b.geometry = p.geometry;
		b.state.x_WP = p.x_WP;
		b.state.R_WP = btMatrix3x3(p.q_WP);
		b.state.v_WP = btVector3(1.0, -2.0, 0);
		b.state.w_WP = btVector3(0, 0, 3.0);
		b.id = int(i);
		bodies.push_back(b);
	}
	return bodies;
}

void BM_Qs2ComputeLoads(benchmark::State& state)
{
	const std::vector<AeroBody> bodies = benchBodies();
	std::vector<AeroLoad> loads(bodies.size());
	std::unique_ptr<ForceModel> model = makeForceModel("qs2");
	UniformWind wind(btVector3(20, 0, 0));
	AeroContext ctx;
	ctx.dt = 1e-3;
	ctx.wind = &wind;
	for (auto _ : state)
	{
		model->computeLoads(ctx, bodies.data(), loads.data(), bodies.size());
		benchmark::DoNotOptimize(loads.data());
	}
	state.SetItemsProcessed(state.iterations() * std::int64_t(bodies.size()));
}

void BM_UniformWindBatch(benchmark::State& state)
{
	const std::vector<AeroBody> bodies = benchBodies();
	std::vector<btVector3> x(bodies.size()), u(bodies.size());
	for (std::size_t i = 0; i < bodies.size(); ++i) x[i] = bodies[i].state.x_WP;
	UniformWind wind(btVector3(20, 0, 0));
	for (auto _ : state)
	{
		wind.velocity(0.0, x.data(), u.data(), x.size());
		benchmark::DoNotOptimize(u.data());
	}
	state.SetItemsProcessed(state.iterations() * std::int64_t(x.size()));
}

void BM_StepBare(benchmark::State& state)
{
	Scene s(benchScene(false));
	for (auto _ : state) s.step();
	state.SetItemsProcessed(state.iterations() * std::int64_t(gPlates));
}

void BM_StepAeroQs2(benchmark::State& state)
{
	Scene s(benchScene(true));
	for (auto _ : state) s.step();
	state.SetItemsProcessed(state.iterations() * std::int64_t(gPlates));
}

// our options (CLI11); the --benchmark_* ones go to Google Benchmark
int run(int argc, char** argv)
{
	long plates = gPlates, steps = gSteps, reps = gReps, threadsOpt = 1;
	std::vector<char*> ours{argv[0]}, rest{argv[0]};
	for (int i = 1; i < argc; ++i)
		(std::string(argv[i]).rfind("--benchmark_", 0) == 0 ? rest : ours).push_back(argv[i]);
	CLI::App app("bench_aero: QS2 aerodynamics on many plates against bare Bullet stepping.", "bench_aero");
	wb::setupToolApp(app, std::string("bench_aero ") + wb::windborneVersion());
	app.footer("Google Benchmark's --benchmark_* options are passed on.");
	wb::Cli11Options o(app);
	o.integer({"plates", "", "N", "", "plates of the scene"}, plates, 1, 100000);
	o.integer({"steps", "", "K", "", "timed steps per repetition"}, steps, 1, 100000);
	o.integer({"reps", "", "R", "", "repetitions (bare and aero alternating)"}, reps, 1, 100000);
	o.integer({"threads", "", "T", "", "OpenMP threads"}, threadsOpt, 1, 256);
	if (!wb::parseToolCommandLine(app, int(ours.size()), ours.data(), std::cout))
		return 0;
	gPlates = int(plates);
	gSteps = int(steps);
	gReps = int(reps);
	int threads = int(threadsOpt);
#ifdef _OPENMP
	omp_set_num_threads(threads);
	threads = omp_get_max_threads();
#else
	threads = 1;
#endif
	int n = int(rest.size());
	benchmark::Initialize(&n, rest.data());
	benchmark::RegisterBenchmark("qs2_computeLoads/1000_bodies", BM_Qs2ComputeLoads)->Unit(benchmark::kMicrosecond);
	benchmark::RegisterBenchmark("uniform_wind_batch/1000_points", BM_UniformWindBatch)->Unit(benchmark::kMicrosecond);
	benchmark::RegisterBenchmark("step_bare_bullet/1000_plates", BM_StepBare)->Unit(benchmark::kMicrosecond)->Iterations(200);
	benchmark::RegisterBenchmark("step_aero_qs2/1000_plates", BM_StepAeroQs2)->Unit(benchmark::kMicrosecond)->Iterations(200);
	benchmark::RunSpecifiedBenchmarks();

	std::printf("\nside-by-side: %d plates, %d timed steps per repetition, %d repetitions (bare and aero alternating), "
	            "dt = 1 ms, OpenMP threads = %d\n",
	            gPlates, gSteps, gReps, threads);
	std::vector<double> bareCpu, aeroCpu, bareWall, aeroWall;
	int bareCcd = 0, aeroCcd = 0;
	for (int r = 0; r < gReps; ++r)
	{
		const Timing b = timeScene(false, gSteps), a = timeScene(true, gSteps);
		bareCpu.push_back(b.cpu);
		bareWall.push_back(b.wall);
		aeroCpu.push_back(a.cpu);
		aeroWall.push_back(a.wall);
		bareCcd = b.ccd;
		aeroCcd = a.ccd;
	}
	auto us = [](double t) { return 1e6 * t / gSteps; };
	auto mn = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
	std::printf("per step               CPU median   CPU min   wall median   wall min   [us]\n");
	std::printf("bare Bullet          %12.1f %9.1f %13.1f %10.1f\n", us(median(bareCpu)), us(mn(bareCpu)),
	            us(median(bareWall)), us(mn(bareWall)));
	std::printf("Bullet + QS2 aero    %12.1f %9.1f %13.1f %10.1f\n", us(median(aeroCpu)), us(mn(aeroCpu)),
	            us(median(aeroWall)), us(mn(aeroWall)));
	std::printf("ratios: CPU median %.3f, CPU min %.3f, wall median %.3f, wall min %.3f\n",
	            median(aeroCpu) / median(bareCpu), mn(aeroCpu) / mn(bareCpu), median(aeroWall) / median(bareWall),
	            mn(aeroWall) / mn(bareWall));

	std::printf("plates above the CCD motion threshold at the end: bare %d, aero %d (of %d): both drift with the "
	            "wind, so Bullet's CCD work is the same in both runs\n",
	            bareCcd, aeroCcd, gPlates);
	// the same without CCD: Bullet's cheapest stepping of these bodies, the strictest baseline
	std::vector<double> bareNoCcd, aeroNoCcd;
	gCcd = false;
	for (int r = 0; r < gReps; ++r)
	{
		bareNoCcd.push_back(timeScene(false, gSteps).cpu);
		aeroNoCcd.push_back(timeScene(true, gSteps).cpu);
	}
	std::printf("without CCD: bare %.1f us, aero %.1f us per step (CPU medians), ratio %.3f (CPU min %.3f)\n",
	            us(median(bareNoCcd)), us(median(aeroNoCcd)), median(aeroNoCcd) / median(bareNoCcd),
	            mn(aeroNoCcd) / mn(bareNoCcd));
	const Breakdown off = instrumentedRun(gSteps);
	gCcd = true;
	const Breakdown on = instrumentedRun(gSteps);
	for (const auto& [name, b] : {std::pair<const char*, Breakdown>{"CCD on", on}, {"CCD off", off}})
		std::printf("aero step breakdown, %s (instrumented run, CPU per step): total %.1f us = Bullet %.1f us + "
		            "applyAerodynamics %.1f us (%.1f ns per plate) + updateAction (impact scan) %.1f us\n",
		            name, us(b.total), us(b.total - b.preTick - b.action), us(b.preTick), 1e3 * us(b.preTick) / gPlates,
		            us(b.action));
	// ratios of process CPU times (medians): the machine is shared, wall times are not ours alone
	std::printf("aero_overhead_ratio_ccd_off=%.3f\n", median(aeroNoCcd) / median(bareNoCcd));
	std::printf("aero_overhead_ratio=%.3f\n", median(aeroCpu) / median(bareCpu));
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("bench_aero", run, argc, argv);
}
