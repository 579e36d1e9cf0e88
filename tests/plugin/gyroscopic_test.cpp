// The plugin's torque-free rotation (Gyroscopic::TorqueFreeRk4) against an RK4 reference of the
// Euler equations, and Bullet's default implicit gyroscopic term for comparison.
// Bullet 3.24 internals, verified (third_party_notes/bullet.md): plate 1.0 x 0.5 x 0.01 m, 1 kg,
// spinning about its intermediate axis at 5 rad/s with a 0.01 rad/s perturbation, torque-free:
// the reference flips 7 times in 30 s, first at 2.283 s; Bullet's implicit term loses 19 % of
// the energy in 30 s at dt = 1/240 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "windborne/aero_plugin.h"
#include "world_test_context.h"

namespace wb {
namespace {

// Our plate frame has body x chord (1.0 m), body y thickness (0.01 m), body z span (0.5 m), so
// the intermediate axis is body z: Ixx = 0.02084, Iyy = 0.10417 (normal), Izz = 0.08334 kg m^2.
// t3's box had x 1.0, y 0.5, z 0.01 m (intermediate axis y). The proper rotation from its frame
// to ours takes its (x, y, z) to our (x, z, -y), so t3's w0 = (0.01, 5, 0.01) is (0.01, -0.01, 5)
// here (the sign matters: with (0.01, +0.01, 5) the first flip comes at 1.749 s instead).
struct Spin {
	double I[3];
	double w[3];
};

void eulerRate(const double I[3], const double w[3], double out[3])
{
	// I dw/dt = -w x I w, body frame
	out[0] = (I[1] - I[2]) * w[1] * w[2] / I[0];
	out[1] = (I[2] - I[0]) * w[2] * w[0] / I[1];
	out[2] = (I[0] - I[1]) * w[0] * w[1] / I[2];
}

void rk4(const double I[3], double w[3], double h)
{
	double k1[3], k2[3], k3[3], k4[3], t[3];
	eulerRate(I, w, k1);
	for (int i = 0; i < 3; ++i) t[i] = w[i] + 0.5 * h * k1[i];
	eulerRate(I, t, k2);
	for (int i = 0; i < 3; ++i) t[i] = w[i] + 0.5 * h * k2[i];
	eulerRate(I, t, k3);
	for (int i = 0; i < 3; ++i) t[i] = w[i] + h * k3[i];
	eulerRate(I, t, k4);
	for (int i = 0; i < 3; ++i) w[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

double energy(const double I[3], const double w[3])
{
	return 0.5 * (I[0] * w[0] * w[0] + I[1] * w[1] * w[1] + I[2] * w[2] * w[2]);
}

// zero crossings of the intermediate-axis component (linear interpolation between samples)
void addCrossing(std::vector<double>& flips, double t0, double a, double t1, double b)
{
	if ((a > 0) != (b > 0)) flips.push_back(t0 + (t1 - t0) * a / (a - b));
}

// a world without ground or gravity: the plate spins freely
test::WorldTestOptions freeSpace()
{
	test::WorldTestOptions o = test::noGround();
	o.gravity = btVector3(0, 0, 0);
	return o;
}

// the 1.0 x 0.5 x 0.01 m, 1 kg slab of the comment above
PlateDef slab()
{
	PlateDef def;
	def.geometry.length = 1.0;
	def.geometry.width = 0.5;
	def.geometry.thickness = 0.01;
	def.mass = 1.0;
	return def;
}

struct History {
	std::vector<double> flips;
	double energy0 = 0, energyEnd = 0, maxEnergyError = 0;
	btVector3 L0_W, LEnd_W;
};

History reference(const double I[3], const double w0[3], double tEnd, double h)
{
	History r;
	double w[3] = {w0[0], w0[1], w0[2]};
	r.energy0 = energy(I, w);
	const int n = int(std::lround(tEnd / h));
	for (int k = 0; k < n; ++k)
	{
		const double a = w[2];
		rk4(I, w, h);
		addCrossing(r.flips, k * h, a, (k + 1) * h, w[2]);
	}
	r.energyEnd = energy(I, w);
	return r;
}

History bullet(Gyroscopic g, const double w0_P[3], double tEnd, double dt)
{
	test::WorldTestOptions o = freeSpace();
	o.gyroscopic = g;
	test::WorldTestContext ctx(nullptr, nullptr, o);
	PlateDef def = slab();
	def.ccd = false;
	// a tilted start, so body and world components differ
	def.q_WP = btQuaternion(btVector3(1, 1, 0).normalized(), 0.4);
	const btMatrix3x3 R0(def.q_WP);
	def.w_WP = R0 * btVector3(w0_P[0], w0_P[1], w0_P[2]);
	Plate& p = ctx.addPlate(def);
	const btVector3 Ib = p.inertia_P();
	const double I[3] = {Ib.x(), Ib.y(), Ib.z()};
	auto bodyW = [&](double w[3]) {
		const btMatrix3x3& R = p.body()->getCenterOfMassTransform().getBasis();
		const btVector3 wb = R.transpose() * p.body()->getAngularVelocity();
		w[0] = wb.x();
		w[1] = wb.y();
		w[2] = wb.z();
	};
	auto L_W = [&]() {
		const btMatrix3x3& R = p.body()->getCenterOfMassTransform().getBasis();
		const btVector3 wb = R.transpose() * p.body()->getAngularVelocity();
		return R * (Ib * wb);
	};
	History r;
	double w[3];
	bodyW(w);
	r.energy0 = energy(I, w);
	r.L0_W = L_W();
	const int n = int(std::lround(tEnd / dt));
	for (int k = 0; k < n; ++k)
	{
		const double a = w[2];
		ctx.step(dt);
		bodyW(w);
		addCrossing(r.flips, k * dt, a, (k + 1) * dt, w[2]);
		r.maxEnergyError = std::max(r.maxEnergyError, std::fabs(energy(I, w) / r.energy0 - 1));
	}
	r.energyEnd = energy(I, w);
	r.LEnd_W = L_W();
	return r;
}

const double kW0[3] = {0.01, -0.01, 5.0};

TEST(Gyroscopic, TennisRacketFlipMatchesRk4Reference)
{
	const double I[3] = {(0.01 * 0.01 + 0.25) / 12, (1.0 + 0.25) / 12, (1.0 + 0.01 * 0.01) / 12};
	const History ref = reference(I, kW0, 30.0, 1e-4);
	// the t3 reference (third_party_notes/bullet.md): 7 flips, the first at 2.283 s
	ASSERT_EQ(ref.flips.size(), 7u);
	EXPECT_NEAR(ref.flips[0], 2.283, 0.002);
	EXPECT_NEAR(ref.energyEnd / ref.energy0, 1.0, 1e-12);

	const History b = bullet(Gyroscopic::TorqueFreeRk4, kW0, 30.0, 1.0 / 240);
	ASSERT_EQ(b.flips.size(), ref.flips.size());
	for (std::size_t i = 0; i < ref.flips.size(); ++i)
		EXPECT_NEAR(b.flips[i], ref.flips[i], 0.01 * ref.flips[i]) << "flip " << i;
	EXPECT_LT(b.maxEnergyError, 0.01);
	EXPECT_NEAR(b.energyEnd / ref.energyEnd, 1.0, 0.01);
	// in fact far better than 1 %: RK4 on the body-frame rate conserves E to 1e-9 here (measured 6e-10)
	EXPECT_LT(b.maxEnergyError, 1e-8);
	// the angular momentum is conserved in the world frame (direction drift < 0.5 deg in 30 s)
	EXPECT_NEAR(b.LEnd_W.length() / b.L0_W.length(), 1.0, 1e-9);
	EXPECT_LT(b.LEnd_W.angle(b.L0_W), 0.5 * SIMD_PI / 180);
	double worst = 0;
	for (std::size_t i = 0; i < ref.flips.size(); ++i) worst = std::max(worst, std::fabs(b.flips[i] / ref.flips[i] - 1));
	std::printf("[measured] flips %zu, first %.4f s (ref %.4f s), worst relative flip-time error %.2e, "
	            "max |E/E0 - 1| %.2e, L direction drift %.3f deg\n",
	            b.flips.size(), b.flips[0], ref.flips[0], worst, b.maxEnergyError, b.LEnd_W.angle(b.L0_W) * 180 / SIMD_PI);
}

// Bullet's default implicit gyroscopic step dissipates: at dt = 1/240 it loses far more than
// 5 % of the energy in 30 s (t3 measured -19 %). This is why the plugin does its own update.
TEST(Gyroscopic, BulletImplicitLosesEnergy)
{
	const History b = bullet(Gyroscopic::BulletImplicit, kW0, 30.0, 1.0 / 240);
	const double drift = 1 - b.energyEnd / b.energy0;
	EXPECT_GT(drift, 0.05);
	EXPECT_NEAR(drift, 0.19, 0.03);  // t3's number
	std::printf("[measured] Bullet implicit gyroscopic term: energy lost in 30 s at 1/240 s = %.1f %%\n", 100 * drift);
}

// Spin about the minor axis is stable: the RK4 update keeps the small wobble bounded and does
// not damp it away (the implicit term damps it to 0, third_party_notes/bullet.md).
TEST(Gyroscopic, MinorAxisWobbleIsKept)
{
	const double w0[3] = {5.0, 0.05, 0.05};
	test::WorldTestContext ctx(nullptr, nullptr, freeSpace());
	PlateDef def = slab();
	def.w_WP = btVector3(w0[0], w0[1], w0[2]);
	Plate& p = ctx.addPlate(def);
	double maxTransverse = 0, minTransverse = 1e9;
	for (int k = 0; k < 240 * 20; ++k)
	{
		ctx.step(1.0 / 240);
		const btMatrix3x3& R = p.body()->getCenterOfMassTransform().getBasis();
		const btVector3 wb = R.transpose() * p.body()->getAngularVelocity();
		const double tr = std::sqrt(wb.y() * wb.y() + wb.z() * wb.z());
		if (k > 240 * 18)
		{
			maxTransverse = std::max(maxTransverse, tr);
			minTransverse = std::min(minTransverse, tr);
		}
	}
	EXPECT_GT(minTransverse, 0.02);
	EXPECT_LT(maxTransverse, 0.2);
}

}  // namespace
}  // namespace wb
