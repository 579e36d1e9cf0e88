// A program built against an installed windborne (find_package(windborne), windborne::cfd): a
// plate flown by QS2 in a uniform wind and a decaying Taylor-Green vortex on the wind solver.
// Exits 0 when both behave as physics says, 1 with the failed check on stderr otherwise.
#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "windborne/aero_plugin.h"
#include "windborne/fluid/solver.h"
#include "windborne/force_model.h"
#include "windborne/plate.h"
#include "windborne/wind_field.h"

namespace {

int g_failures = 0;

void check(bool ok, const char* what, double value)
{
	if (!ok)
	{
		std::fprintf(stderr, "consumer: %s (value %.17g)\n", what, value);
		++g_failures;
	}
}

// a plate released at rest 20 m up, wind 20 m/s along +X, 0.3 s of 1 ms steps
void flyPlate()
{
	btDefaultCollisionConfiguration config;
	btCollisionDispatcher dispatcher(&config);
	btDbvtBroadphase broadphase;
	btSequentialImpulseConstraintSolver solver;
	btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
	world.setGravity(btVector3(0, -9.81, 0));

	wb::UniformWind wind(btVector3(20, 0, 0));
	auto model = wb::makeForceModel("qs2");
	wb::AeroPluginDef def;
	def.wind = &wind;
	def.model = model.get();
	wb::AeroPlugin aero(def);
	aero.install(&world);

	wb::PlateDef plateDef = wb::defaultPlateDef();
	plateDef.x_WP = btVector3(0, 20, 0);
	plateDef.q_WP = btQuaternion(btVector3(0, 0, 1), -0.5);  // 0.5 rad nose up about Z (planar)
	wb::Plate plate(plateDef);
	world.addRigidBody(plate.body());
	aero.addPlate(plate);

	const double dt = 1e-3;
	const int steps = 300;
	for (int i = 0; i < steps; ++i)
		world.stepSimulation(dt, 0);
	const double t = steps * dt;
	const btVector3 x = plate.body()->getCenterOfMassPosition();
	const btVector3 v = plate.body()->getLinearVelocity();
	// the air drags the plate downwind, never faster than the wind; the air slows its fall
	check(v.x() > 0.1, "plate not carried downwind: v_x [m/s]", v.x());
	check(v.x() < 20.0, "plate faster than the wind: v_x [m/s]", v.x());
	check(20.0 - x.y() < 0.5 * 9.81 * t * t, "plate fell at least as far as in vacuum: drop [m]", 20.0 - x.y());
	// QS2 is planar: no crosswind motion
	check(std::fabs(v.z()) < 1e-12, "planar model moved the plate crosswind: v_z [m/s]", v.z());

	world.removeRigidBody(plate.body());
	aero.uninstall();
}

// 2D Taylor-Green vortex, periodic box 2 pi, nu = 0.05: E(t) = E(0) exp(-4 nu t)
void decayVortex()
{
	namespace fl = wb::fluid;
	const double kPi = 3.14159265358979323846;
	fl::SolverDef d;
	d.grid.dim = 2;
	d.grid.nx = d.grid.ny = d.grid.nz = 32;
	d.grid.lx = d.grid.ly = d.grid.lz = 2 * kPi;
	for (auto& b : d.bc)
		b.type = fl::BcType::Periodic;
	d.nu = 0.05;
	d.threads = 1;
	d.fft_measure = false;
	fl::Solver s(d);
	const fl::Grid& g = s.grid();
	for (int j = 0; j < g.ny; ++j)
		for (int i = 0; i < g.nx; ++i)
		{
			s.u()(i, j, 0) = -std::cos(g.xf(i)) * std::sin(g.yc(j));
			s.v()(i, j, 0) = std::sin(g.xc(i)) * std::cos(g.yf(j));
		}
	s.applyBoundaryConditions(0.0);
	const double e0 = s.kineticEnergy();
	const double tEnd = 0.5;
	while (s.time() < tEnd - 1e-12)
		s.step(std::min(s.adaptiveDt(), tEnd - s.time()));
	const double ratio = s.kineticEnergy() / e0;
	const double exact = std::exp(-4 * d.nu * tEnd);
	check(std::fabs(ratio / exact - 1) < 0.01, "Taylor-Green energy decay off exp(-4 nu t) by >= 1%: E/E0", ratio);
}

}  // namespace

int main()
{
	flyPlate();
	decayVortex();
	if (g_failures == 0)
		std::printf("consumer: QS2 plate and Taylor-Green vortex behave as expected\n");
	return g_failures == 0 ? 0 : 1;
}
