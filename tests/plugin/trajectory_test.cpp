// Trajectories through the whole plugin path (AeroPlugin + Bullet) against independent
// integrations of the same equations written in this test: first-order convergence, free
// autorotation, Tachikawa similarity.
//
// The QS2 equations are restated here from docs/models/static-coefficients.md and qs2.md (the project's model
// specification; the seed's Eqs 26-29 with signs restored), independently of plugin/src.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "windborne/aero_plugin.h"
#include "windborne/force_model.h"
#include "windborne/wind_field.h"
#include "world_test_context.h"

namespace wb {
namespace {

constexpr double kG = 9.81;
constexpr double kRho = 1.225;

// ---- QS2, restated (docs/models/qs2.md) ----------------------------------------------------
struct Qs2Load {
	double Fx, Fy, Mz;
};

// Plate of chord L, span W at chord angle theta [rad], velocity (u, v) [m/s], rate omega [rad/s]
// in a horizontal wind U [m/s].
Qs2Load qs2(double L, double W, double U, double theta, double u, double v, double omega)
{
	// relative wind and angle of attack
	const double wx = U - u, wy = -v;
	double V = std::sqrt(wx * wx + wy * wy);
	const double beta = std::atan2(wy, wx);
	double alpha = std::remainder(beta - theta, 2 * M_PI);
	if (alpha <= -M_PI) alpha += 2 * M_PI;
	const double Vf = std::max(V, 1e-6);
	const double ex = V > 0 ? wx / V : 1.0, ey = V > 0 ? wy / V : 0.0;
	const double ws = std::fabs(omega * L / Vf);
	const double s = omega > 0 ? 1.0 : (omega < 0 ? -1.0 : 0.0);
	// ESTIMATE rotating-plate means and rms
	const double CbD = 0.63 + 0.60 * (1 - std::exp(-ws / 0.6));
	const double CbL = 0.90 * (1 - std::exp(-ws / 0.4));
	const double CbM = 0.04 * (1 - (ws / 0.75) * (ws / 0.75));
	const double AD = std::sqrt(2 * 0.41 * 0.41), AL = std::sqrt(2 * 0.49 * 0.49), AM = std::sqrt(2 * 0.0625 * 0.0625);
	// Eqs 26-28
	const double CD = CbD - AD * std::cos(2 * alpha);
	const double CL = -s * CbL + AL * std::sin(2 * alpha);
	const double CM = s * CbM - AM * std::sin(2 * alpha);
	const double qA = 0.5 * kRho * V * V * L * W;
	// drag along w, lift along Z x w = (-w_y, w_x)
	return {qA * (CD * ex - CL * ey), qA * (CD * ey + CL * ex), qA * L * CM};
}

// The restated QS2 as a force model for the plugin (3DOF).
class TestQs2Model : public ForceModel {
public:
	std::string name() const override { return "test-qs2"; }
	bool planar() const override { return true; }
	void computeLoads(const AeroContext& ctx, const AeroBody* bodies, AeroLoad* loads, std::size_t n) override
	{
		for (std::size_t i = 0; i < n; ++i)
		{
			const BodyState& s = bodies[i].state;
			btVector3 u_air(0, 0, 0);
			ctx.wind->velocity(ctx.t, &s.x_WP, &u_air, 1);
			const btVector3 chord = s.R_WP.getColumn(0);
			const double theta = std::atan2(chord.y(), chord.x());
			const Qs2Load q = qs2(bodies[i].geometry.length, bodies[i].geometry.width, u_air.x(), theta, s.v_WP.x(),
			                      s.v_WP.y(), s.w_WP.z());
			loads[i].F_W = btVector3(q.Fx, q.Fy, 0);
			loads[i].M_W = btVector3(0, 0, q.Mz);
		}
	}
};

// 3DOF state (x, y, theta, u, v, omega) and its RK4 integration with gravity.
using State = std::array<double, 6>;

struct Plate3dof {
	double L, W, m, Izz, U;
};

State rate(const Plate3dof& p, const State& s)
{
	const Qs2Load q = qs2(p.L, p.W, p.U, s[2], s[3], s[4], s[5]);
	return {s[3], s[4], s[5], q.Fx / p.m, q.Fy / p.m - kG, q.Mz / p.Izz};
}

State rk4Reference(const Plate3dof& p, State s, double T, double h)
{
	const int n = int(std::lround(T / h));
	for (int k = 0; k < n; ++k)
	{
		State k1 = rate(p, s), k2, k3, k4, t;
		for (int i = 0; i < 6; ++i) t[std::size_t(i)] = s[std::size_t(i)] + 0.5 * h * k1[std::size_t(i)];
		k2 = rate(p, t);
		for (int i = 0; i < 6; ++i) t[std::size_t(i)] = s[std::size_t(i)] + 0.5 * h * k2[std::size_t(i)];
		k3 = rate(p, t);
		for (int i = 0; i < 6; ++i) t[std::size_t(i)] = s[std::size_t(i)] + h * k3[std::size_t(i)];
		k4 = rate(p, t);
		for (std::size_t i = 0; i < 6; ++i) s[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
	}
	return s;
}

// chord angle of a planar body, unwrapped against a previous value
double chordAngle(const btRigidBody* b, double previous)
{
	const btVector3 c = b->getCenterOfMassTransform().getBasis().getColumn(0);
	const double a = std::atan2(c.y(), c.x());
	return previous + std::remainder(a - previous, 2 * M_PI);
}

test::WorldTestOptions flightOptions()
{
	test::WorldTestOptions o;
	o.ground = false;
	o.air_density = kRho;
	return o;
}

// the seed's reference plate (docs/models/conventions.md) starting at rest at alpha0
PlateDef referencePlate(double alpha0, double y0)
{
	PlateDef def;  // 1 x 1 x 0.0254 m, 3 kg
	def.planar = true;
	def.x_WP = btVector3(0, y0, 0);
	def.q_WP = btQuaternion(btVector3(0, 0, 1), -alpha0);  // theta0 = -alpha0
	return def;
}

struct Flight {
	double x, y, theta;
};

Flight flyBullet(ForceModel* model, const PlateDef& def, double U, double dt, double T)
{
	test::ConstantWind wind(btVector3(U, 0, 0));
	test::WorldTestContext ctx(model, &wind, flightOptions());
	Plate& p = ctx.addPlate(def);
	double theta = chordAngle(p.body(), 0);
	const int n = int(std::lround(T / dt));
	for (int k = 0; k < n; ++k)
	{
		ctx.step(dt);
		theta = chordAngle(p.body(), theta);
	}
	const btVector3 x = p.body()->getCenterOfMassPosition();
	return {x.x(), x.y(), theta};
}

// First-order convergence of the Bullet trajectory (semi-implicit Euler with per-substep
// impulses) to an RK4 integration of the same QS2 equations: the error halves with dt. Run with
// the project's QS2 (registry "qs2") and with the restated model of this file.
TEST(Trajectory, Qs2ConvergesAtFirstOrderToRk4)
{
	const std::unique_ptr<ForceModel> registryQs2 = makeForceModel("qs2");
	TestQs2Model restated;
	for (ForceModel* model : {registryQs2.get(), static_cast<ForceModel*>(&restated)})
	{
		SCOPED_TRACE(model->name());
		const double U = 20, T = 1.0, alpha0 = 30 * M_PI / 180;
		const PlateDef def = referencePlate(alpha0, 50);
		const Plate3dof p{1.0, 1.0, 3.0, plateInertia(def.geometry, 3.0).z(), U};
		const State ref = rk4Reference(p, {0, 50, -alpha0, 0, 0, 0}, T, 1e-4);
		// the RK4 reference itself is converged far below the Bullet errors (its order drops where
		// s = sgn(omega) of Eq 29 jumps, at the start from rest: 7e-5 m between h = 2e-4 and 1e-4)
		const State ref2 = rk4Reference(p, {0, 50, -alpha0, 0, 0, 0}, T, 2e-4);
		EXPECT_LT(std::hypot(ref[0] - ref2[0], ref[1] - ref2[1]), 2e-4);

		std::vector<double> err;
		for (double dt : {1.0 / 120, 1.0 / 240, 1.0 / 480})
		{
			const Flight f = flyBullet(model, def, U, dt, T);
			err.push_back(std::hypot(f.x - ref[0], f.y - ref[1]) + std::fabs(f.theta - ref[2]));
		}
		std::printf("[measured] %s flight 1 s, |error| at dt = 1/120, 1/240, 1/480: %.3e %.3e %.3e, ratios %.3f %.3f\n",
		            model->name().c_str(), err[0], err[1], err[2], err[0] / err[1], err[1] / err[2]);
		EXPECT_GT(err[0] / err[1], 1.7);
		EXPECT_LT(err[0] / err[1], 2.3);
		EXPECT_GT(err[1] / err[2], 1.7);
		EXPECT_LT(err[1] / err[2], 2.3);
		EXPECT_LT(err[2], 0.1);  // and small: |dx| [m] + |dtheta| [rad] = 0.06 after 1 s at 1/480 s
		// the flight really moved and turned (the comparison is not trivial)
		EXPECT_GT(ref[0], 2.0);
		EXPECT_GT(std::fabs(ref[2] + alpha0), 1.0);
	}
}

// Substep invariance with the state-dependent QS2 load (the project's model).
TEST(Trajectory, Qs2SubstepInvariance)
{
	const std::unique_ptr<ForceModel> model = makeForceModel("qs2");
	UniformWind wind(btVector3(20, 0, 0));
	const PlateDef def = referencePlate(30 * M_PI / 180, 50);
	test::WorldTestContext a(model.get(), &wind, flightOptions());
	test::WorldTestContext b(model.get(), &wind, flightOptions());
	Plate& pa = a.addPlate(def);
	Plate& pb = b.addPlate(def);
	for (int i = 0; i < 120; ++i)
	{
		ASSERT_EQ(a.stepFixed(1.0 / 60, 4, 1.0 / 240), 4);
		for (int k = 0; k < 4; ++k) b.step(1.0 / 240);
	}
	EXPECT_LT((pa.body()->getCenterOfMassPosition() - pb.body()->getCenterOfMassPosition()).length(), 1e-12);
	EXPECT_LT((pa.body()->getLinearVelocity() - pb.body()->getLinearVelocity()).length(), 1e-12);
	EXPECT_LT(std::fabs(pa.body()->getAngularVelocity().z() - pb.body()->getAngularVelocity().z()), 1e-12);
	EXPECT_GT(pa.body()->getCenterOfMassPosition().x(), 5.0);
}

// Cycle-averaged omega* = omega L / U of a plate pinned at its centroid on a spanwise axis.
double pinnedAutorotation(ForceModel* model, double omegaStar0)
{
	const double U = 20, L = 1.0, dt = 1.0 / 240;
	test::ConstantWind wind(btVector3(U, 0, 0));
	test::WorldTestContext ctx(model, &wind, flightOptions());
	PlateDef def = referencePlate(0, 10);
	def.w_WP = btVector3(0, 0, omegaStar0 * U / L);
	Plate& p = ctx.addPlate(def);
	p.body()->setLinearFactor(btVector3(0, 0, 0));  // pinned: no translation, no gravity effect
	double theta = chordAngle(p.body(), 0);
	std::vector<double> t, th;
	for (int k = 0; k < int(10.0 / dt); ++k)
	{
		ctx.step(dt);
		theta = chordAngle(p.body(), theta);
		t.push_back((k + 1) * dt);
		th.push_back(theta);
	}
	EXPECT_LT(p.body()->getCenterOfMassPosition().distance(def.x_WP), 1e-15);
	// average over the whole half-turns (the sin 2 alpha period) of the last 4 s
	std::size_t i0 = 0;
	while (t[i0] < 6.0) ++i0;
	const double start = th[i0];
	std::size_t i1 = i0;
	for (std::size_t i = i0; i < th.size(); ++i)
		if (std::floor(std::fabs(th[i] - start) / M_PI) > std::floor(std::fabs(th[i1] - start) / M_PI)) i1 = i;
	return (th[i1] - start) / (t[i1] - t[i0]) * L / U;
}

// Free autorotation: the QS2 mean moment vanishes at omega* = 0.75 (Iversen 1979, built into the
// section-4 Cbar_M); from 0.3 (driven) and from 1.5 (damped) the plate settles there.
TEST(Trajectory, Qs2FreeAutorotationSettlesAtIversenRate)
{
	const std::unique_ptr<ForceModel> model = makeForceModel("qs2");
	for (double w0 : {0.3, 1.5})
	{
		const double ws = pinnedAutorotation(model.get(), w0);
		std::printf("[measured] pinned QS2 plate from omega* = %.2f: cycle-averaged omega* = %.4f\n", w0, ws);
		EXPECT_NEAR(ws, 0.75, 0.05) << "from omega* = " << w0;
	}
}

// Tachikawa similarity (docs/models/conventions.md): same K, Fr_L, D and alpha0 give the same
// x*(t*), y*(t*) and theta(t*), with x* = g x / U^2 and t* = g t / U.
// Plate A is the reference plate in 20 m/s; plate B has chord s L. Keeping K = rho U^2 A / (2 m g),
// Fr_L = U / sqrt(g L) and D = m L^2 / Izz needs U ~ sqrt(s), thickness ~ s, m ~ U^2 L^2 ~ s^3,
// and the same dimensionless step: dt ~ U ~ sqrt(s).
std::vector<std::array<double, 3>> dimensionlessFlight(ForceModel* model, double s, double alpha0)
{
	const double U = 20.0 * std::sqrt(s), dt = std::sqrt(s) / 240;
	PlateDef def = referencePlate(alpha0, 10.0 * s);  // y* = g y / U^2 equal: y ~ U^2 ~ s
	def.geometry.length = 1.0 * s;
	def.geometry.width = 1.0 * s;
	def.geometry.thickness = 0.0254 * s;
	def.mass = 3.0 * s * s * s;
	UniformWind wind(btVector3(U, 0, 0));
	test::WorldTestContext ctx(model, &wind, flightOptions());
	Plate& p = ctx.addPlate(def);
	double theta = chordAngle(p.body(), 0);
	std::vector<std::array<double, 3>> traj;
	const int n = int(std::lround(2.0 * U / kG / dt));  // to t* = 2
	for (int i = 0; i < n; ++i)
	{
		ctx.step(dt);
		theta = chordAngle(p.body(), theta);
		const btVector3 x = p.body()->getCenterOfMassPosition();
		traj.push_back({kG * x.x() / (U * U), kG * x.y() / (U * U), theta});
	}
	return traj;
}

TEST(Trajectory, Qs2TachikawaSimilarity)
{
	const std::unique_ptr<ForceModel> qs2 = makeForceModel("qs2");
	ForceModel& model = *qs2;
	const double alpha0 = 40 * M_PI / 180;
	const auto a = dimensionlessFlight(&model, 1.0, alpha0);
	// L = 0.25 m in 10 m/s (exact binary scaling) and L = 0.3 m in 10.95 m/s (round-off visible)
	for (double s : {0.25, 0.3})
	{
		const auto b = dimensionlessFlight(&model, s, alpha0);
		ASSERT_EQ(a.size(), b.size());
		double worst = 0;
		for (std::size_t i = 0; i < a.size(); ++i)
			for (std::size_t j = 0; j < 3; ++j) worst = std::max(worst, std::fabs(a[i][j] - b[i][j]));
		std::printf("[measured] Tachikawa similarity L = 1 m vs %.2f m: max |difference| of x*, y*, theta "
		            "over t* in [0, 2] = %.2e\n", s, worst);
		EXPECT_LT(worst, 1e-9) << "s = " << s;
	}
	// the dimensionless flight is not trivial: it travels and turns
	EXPECT_GT(a.back()[0], 0.5);
	EXPECT_GT(std::fabs(a.back()[2] + alpha0), 1.0);
	// and a plate with a different K does not match: twice the mass
	const auto heavy = [&] {
		PlateDef def = referencePlate(alpha0, 10.0);
		def.mass = 6.0;
		UniformWind wind(btVector3(20, 0, 0));
		test::WorldTestContext ctx(&model, &wind, flightOptions());
		Plate& p = ctx.addPlate(def);
		ctx.run(1.0 / 240, int(a.size()));
		return kG * p.body()->getCenterOfMassPosition().x() / 400.0;
	}();
	EXPECT_GT(std::fabs(heavy - a.back()[0]), 0.05);
}


// Full flights of three seed initial angles (autorotation 30 deg, transition 55 deg, flutter 90
// deg) with the project's QS2 equal the restated QS2 of this file: the registry model implements
// docs/models/qs2.md as written.
TEST(Trajectory, Qs2MatchesRestatedSpecification)
{
	const std::unique_ptr<ForceModel> qs2 = makeForceModel("qs2");
	TestQs2Model restated;
	for (double alpha0deg : {30.0, 55.0, 90.0})
	{
		const PlateDef def = referencePlate(alpha0deg * M_PI / 180, 20);
		const Flight a = flyBullet(qs2.get(), def, 20, 1.0 / 240, 2.0);
		const Flight b = flyBullet(&restated, def, 20, 1.0 / 240, 2.0);
		EXPECT_NEAR(a.x, b.x, 1e-8) << alpha0deg;
		EXPECT_NEAR(a.y, b.y, 1e-8) << alpha0deg;
		EXPECT_NEAR(a.theta, b.theta, 1e-8) << alpha0deg;
	}
}

// QS3D in planar motion equals QS1 to rounding (docs/models/qs3d.md): a 6DOF QS3D plate
// started in the XY plane with no out-of-plane perturbation against a 3DOF QS1 plate, 2 s.
TEST(Trajectory, Qs3dEqualsQs1InPlanarFlight)
{
	const std::unique_ptr<ForceModel> qs1 = makeForceModel("qs1");
	const std::unique_ptr<ForceModel> qs3d = makeForceModel("qs3d");
	UniformWind wind(btVector3(20, 0, 0));
	for (double alpha0deg : {30.0, 55.0, 90.0, -40.0})
	{
		SCOPED_TRACE(testing::Message() << "alpha0 = " << alpha0deg << " deg");
		const PlateDef d1 = referencePlate(alpha0deg * M_PI / 180, 30);
		PlateDef d3 = d1;
		d3.planar = false;
		test::WorldTestContext c1(qs1.get(), &wind, flightOptions());
		test::WorldTestContext c3(qs3d.get(), &wind, flightOptions());
		Plate& p1 = c1.addPlate(d1);
		Plate& p3 = c3.addPlate(d3);
		EXPECT_EQ(p3.body()->getLinearFactor(), btVector3(1, 1, 1));  // really 6DOF
		double worst = 0, th1 = chordAngle(p1.body(), 0), th3 = th1;
		for (int k = 0; k < 480; ++k)
		{
			c1.step(1.0 / 240);
			c3.step(1.0 / 240);
			th1 = chordAngle(p1.body(), th1);
			th3 = chordAngle(p3.body(), th3);
			worst = std::max(worst, (p1.body()->getCenterOfMassPosition() - p3.body()->getCenterOfMassPosition()).length());
			worst = std::max(worst, std::fabs(th1 - th3));
		}
		std::printf("[measured] QS3D vs QS1 planar flight alpha0 = %.0f deg: max |difference| = %.2e over 2 s\n",
		            alpha0deg, worst);
		EXPECT_LT(worst, 1e-9);
		EXPECT_EQ(p3.body()->getCenterOfMassPosition().z(), 0.0);
		EXPECT_EQ(p3.body()->getAngularVelocity().x(), 0.0);
		EXPECT_EQ(p3.body()->getAngularVelocity().y(), 0.0);
		EXPECT_GT(p1.body()->getCenterOfMassPosition().x(), 5.0);  // a real flight
	}
}

}  // namespace
}  // namespace wb
