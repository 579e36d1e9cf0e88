// Trajectories through the whole plugin path (AeroPlugin + Bullet) against independent
// integrations of the same equations written in this test: first-order convergence, free
// autorotation, Tachikawa similarity.
//
// The QS2 equations are restated here from qs-models.md sections 2, 4 and 5 (the project's model
// specification; the seed's Eqs 26-29 with signs restored), independently of plugin/src.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "windborne/aero_plugin.h"
#include "world_test_context.h"

namespace wb {
namespace {

constexpr double kG = 9.81;
constexpr double kRho = 1.225;

// ---- QS2, restated (qs-models.md) -------------------------------------------------------------
struct Qs2Load {
	double Fx, Fy, Mz;
};

// Plate of chord L, span W at chord angle theta [rad], velocity (u, v) [m/s], rate omega [rad/s]
// in a horizontal wind U [m/s].
Qs2Load qs2(double L, double W, double U, double theta, double u, double v, double omega)
{
	// section 2: relative wind and angle of attack
	const double wx = U - u, wy = -v;
	double V = std::sqrt(wx * wx + wy * wy);
	const double beta = std::atan2(wy, wx);
	double alpha = std::remainder(beta - theta, 2 * M_PI);
	if (alpha <= -M_PI) alpha += 2 * M_PI;
	const double Vf = std::max(V, 1e-6);
	const double ex = V > 0 ? wx / V : 1.0, ey = V > 0 ? wy / V : 0.0;
	const double ws = std::fabs(omega * L / Vf);
	const double s = omega > 0 ? 1.0 : (omega < 0 ? -1.0 : 0.0);
	// section 4: ESTIMATE rotating-plate means and rms
	const double CbD = 0.63 + 0.60 * (1 - std::exp(-ws / 0.6));
	const double CbL = 0.90 * (1 - std::exp(-ws / 0.4));
	const double CbM = 0.04 * (1 - (ws / 0.75) * (ws / 0.75));
	const double AD = std::sqrt(2 * 0.41 * 0.41), AL = std::sqrt(2 * 0.49 * 0.49), AM = std::sqrt(2 * 0.0625 * 0.0625);
	// section 5, Eqs 26-28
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

// the seed's reference plate (qs-models.md section 1) starting at rest at alpha0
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
// impulses) to an RK4 integration of the same QS2 equations: the error halves with dt.
TEST(Trajectory, Qs2ConvergesAtFirstOrderToRk4)
{
	const double U = 20, T = 1.0, alpha0 = 30 * M_PI / 180;
	const PlateDef def = referencePlate(alpha0, 50);
	const Plate3dof p{1.0, 1.0, 3.0, plateInertia(def.geometry, 3.0).z(), U};
	const State ref = rk4Reference(p, {0, 50, -alpha0, 0, 0, 0}, T, 1e-4);
	// the RK4 reference itself is converged far below the Bullet errors (its order drops where
	// s = sgn(omega) of Eq 29 jumps, at the start from rest: 7e-5 m between h = 2e-4 and 1e-4)
	const State ref2 = rk4Reference(p, {0, 50, -alpha0, 0, 0, 0}, T, 2e-4);
	EXPECT_LT(std::hypot(ref[0] - ref2[0], ref[1] - ref2[1]), 2e-4);

	TestQs2Model model;
	std::vector<double> err;
	for (double dt : {1.0 / 120, 1.0 / 240, 1.0 / 480})
	{
		const Flight f = flyBullet(&model, def, U, dt, T);
		err.push_back(std::hypot(f.x - ref[0], f.y - ref[1]) + std::fabs(f.theta - ref[2]));
	}
	std::printf("[measured] QS2 flight 1 s, |error| at dt = 1/120, 1/240, 1/480: %.3e %.3e %.3e, ratios %.3f %.3f\n",
	            err[0], err[1], err[2], err[0] / err[1], err[1] / err[2]);
	EXPECT_GT(err[0] / err[1], 1.7);
	EXPECT_LT(err[0] / err[1], 2.3);
	EXPECT_GT(err[1] / err[2], 1.7);
	EXPECT_LT(err[1] / err[2], 2.3);
	EXPECT_LT(err[2], 0.1);  // and it is small: 6 cm + rad over a 1 s flight at 1/480 s
	// the flight really moved and turned (the comparison is not trivial)
	EXPECT_GT(ref[0], 2.0);
	EXPECT_GT(std::fabs(ref[2] + alpha0), 1.0);
}

// Substep invariance with the state-dependent QS2 load.
TEST(Trajectory, Qs2SubstepInvariance)
{
	TestQs2Model model;
	test::ConstantWind wind(btVector3(20, 0, 0));
	const PlateDef def = referencePlate(30 * M_PI / 180, 50);
	test::WorldTestContext a(&model, &wind, flightOptions());
	test::WorldTestContext b(&model, &wind, flightOptions());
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
	TestQs2Model model;
	for (double w0 : {0.3, 1.5})
	{
		const double ws = pinnedAutorotation(&model, w0);
		std::printf("[measured] pinned QS2 plate from omega* = %.2f: cycle-averaged omega* = %.4f\n", w0, ws);
		EXPECT_NEAR(ws, 0.75, 0.05) << "from omega* = " << w0;
	}
}

// Tachikawa similarity (qs-models.md section 1): same K, Fr_L, D and alpha0 give the same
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
	test::ConstantWind wind(btVector3(U, 0, 0));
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
	TestQs2Model model;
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
		test::ConstantWind wind(btVector3(20, 0, 0));
		test::WorldTestContext ctx(&model, &wind, flightOptions());
		Plate& p = ctx.addPlate(def);
		ctx.run(1.0 / 240, int(a.size()));
		return kG * p.body()->getCenterOfMassPosition().x() / 400.0;
	}();
	EXPECT_GT(std::fabs(heavy - a.back()[0]), 0.05);
}

}  // namespace
}  // namespace wb
