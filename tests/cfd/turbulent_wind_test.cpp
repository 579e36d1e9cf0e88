// The turbulent atmospheric wind (cfd/src/turbulent_wind.cpp): intensity and one-sided spectrum of
// a long record at a point (Taylor's hypothesis) against the von Karman targets, divergence by
// finite differences, the seed, the mean profile, bad input.
#include "windborne/cfd/turbulent_wind.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "windborne/errors.h"
#include "windborne/fluid/spectrum.h"

namespace wb::cfd {
namespace {

constexpr double kPi = 3.14159265358979323846;

TurbulentWindDef baseDef()
{
	TurbulentWindDef d;
	d.mean = WindProfileDef::forTerrain(TerrainCategory::CatII, ProfileLaw::Log, 20.0);
	d.intensity = 0.15;
	d.length_scale = 20.0;
	d.vertical_ratio = 0.55;
	d.lateral_ratio = 0.78;
	d.seed = 7;
	return d;
}

// the von Karman one-sided longitudinal spectrum, S(n) = 4 sigma^2 L/U / (1 + (2 pi n a / U)^2)^(5/6)
// with a = L Gamma(1/3) / (sqrt(pi) Gamma(5/6)) (= 1.339 L; ESDU 74031's 70.8 = (2 pi 1.339)^2)
double vonKarmanSpectrum(double n, double sigma, double L, double U)
{
	const double a = L * std::tgamma(1.0 / 3.0) / (std::sqrt(kPi) * std::tgamma(5.0 / 6.0));
	const double k = 2 * kPi * n * a / U;
	return 4 * sigma * sigma * L / U / std::pow(1 + k * k, 5.0 / 6.0);
}

// the wind at the reference height over a record of 5000 L/U: rms of each component within 5 % of
// I_u U_ref (r_v, r_l times that across), the mean within 2 % of the profile
TEST(TurbulentWind, IntensityOfLongRecordAtAPointWithinFivePercent)
{
	const TurbulentWind wind(baseDef());
	const double U = 20.0, L = 20.0, sigma = 0.15 * U;
	const btVector3 x(3.0, 10.0, -4.0);
	const int n = 20000;
	const double dt = 0.25 * L / U;  // 5000 L / U
	double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
	for (int i = 0; i < n; ++i)
	{
		const btVector3 u = wind.velocityAt(i * dt, x);
		for (int c = 0; c < 3; ++c)
		{
			sum[c] += u[c];
			sum2[c] += u[c] * u[c];
		}
	}
	const double target[3] = {sigma, 0.55 * sigma, 0.78 * sigma};
	const double mean[3] = {U, 0, 0};
	for (int c = 0; c < 3; ++c)
	{
		const double mu = sum[c] / n, rms = std::sqrt(sum2[c] / n - mu * mu);
		EXPECT_NEAR(rms, target[c], 0.05 * target[c]) << "component " << c;
		EXPECT_NEAR(mu, mean[c], 0.02 * U) << "component " << c;
	}
}

// u along the mean wind at a point, sampled 64 times per L/U over 512 L/U (aliasing < 2 %): the
// one-sided spectrum averaged over the bands n L / U in [0.5, 1.5) and [1.5, 4.5) (the inertial
// range, S ~ n^-5/3) within 10 % of von Karman's
TEST(TurbulentWind, SpectrumAtAPointMatchesVonKarmanInInertialRange)
{
	TurbulentWindDef d = baseDef();
	d.mean.law = ProfileLaw::Power;
	d.base_modes = 256;
	const TurbulentWind wind(d);
	const double U = 20.0, L = 20.0, sigma = 0.15 * U;
	const double dt = L / U / 64;
	const std::size_t n = 1 << 15, m = 1 << 11;
	std::vector<double> u(n);
	const btVector3 x(0.0, 10.0, 0.0);
	for (std::size_t i = 0; i < n; ++i) u[i] = wind.velocityAt(i * dt, x).x() - U;
	const std::vector<double> S = fluid::welchSpectrum(u, dt, m);
	const double dn = 1.0 / (m * dt);
	for (double lo : {0.5, 1.5})
	{
		double measured = 0, target = 0;
		int count = 0;
		for (std::size_t k = 1; k < S.size(); ++k)
		{
			const double nLU = k * dn * L / U;
			if (nLU < lo || nLU >= 3 * lo) continue;
			measured += S[k];
			target += vonKarmanSpectrum(k * dn, sigma, L, U);
			++count;
		}
		ASSERT_GT(count, 10);
		EXPECT_NEAR(measured / target, 1.0, 0.10) << "band n L/U in [" << lo << ", " << 3 * lo << ")";
	}
}

// central-difference divergence against the gradient's magnitude: small, and falling as h^2
TEST(TurbulentWind, DivergenceFreeToTruncationOrder)
{
	TurbulentWindDef d = baseDef();
	d.min_wavelength = 4.0;
	d.mean.direction = btVector3(1, 0, 1);  // the stretch in a rotated wind frame
	const TurbulentWind wind(d);
	const btVector3 x(12.0, 7.0, -3.0);
	const double t = 1.3;
	auto divergence = [&](double h, double& grad) {
		double div = 0;
		grad = 0;
		for (int j = 0; j < 3; ++j)
		{
			btVector3 dx(0, 0, 0);
			dx[j] = h;
			const btVector3 g = (wind.velocityAt(t, x + dx) - wind.velocityAt(t, x - dx)) / (2 * h);
			div += g[j];
			grad += g.length2();
		}
		grad = std::sqrt(grad);
		return div;
	};
	double g1 = 0, g2 = 0;
	const double div1 = divergence(0.02, g1), div2 = divergence(0.01, g2);
	ASSERT_GT(g2, 0.1);  // sigma / L ~ 0.15 1/s
	EXPECT_LT(std::fabs(div1), 1e-3 * g1);
	EXPECT_LT(std::fabs(div2), 0.35 * std::fabs(div1) + 1e-9 * g2);
}

TEST(TurbulentWind, SameSeedSameFieldOtherSeedOtherField)
{
	const TurbulentWind a(baseDef()), b(baseDef());
	TurbulentWindDef d = baseDef();
	d.seed = 8;
	const TurbulentWind c(d);
	const btVector3 x(5.0, 3.0, 2.0);
	for (double t : {0.0, 0.7, 31.0})
	{
		EXPECT_EQ(a.velocityAt(t, x), b.velocityAt(t, x));
		EXPECT_GT((a.velocityAt(t, x) - c.velocityAt(t, x)).length(), 1e-6);
	}
}

// frozen: u'(x, t) = u'(x - U_ref t e, 0); no wind in the ground; zero intensity is the profile
TEST(TurbulentWind, FrozenConvectionAtReferenceSpeedAndProfileMean)
{
	TurbulentWindDef d = baseDef();
	d.mean.direction = btVector3(3, 0, 4);
	const TurbulentWind wind(d);
	const btVector3 e(0.6, 0, 0.8), x(1.0, 4.0, 2.0);
	EXPECT_LT((wind.fluctuation(2.5, x + 2.5 * 20.0 * e) - wind.fluctuation(0.0, x)).length(), 1e-9);
	EXPECT_EQ(wind.velocityAt(1.0, btVector3(0, 0, 0)), btVector3(0, 0, 0));
	d.intensity = 0;
	const TurbulentWind calm(d);
	EXPECT_LT((calm.velocityAt(3.0, x) - calm.profile().velocity(4.0)).length(), 1e-12);
}

TEST(TurbulentWind, BadInputNamesParameter)
{
	auto expectError = [](auto edit, const std::string& name) {
		TurbulentWindDef d = baseDef();
		edit(d);
		try {
			TurbulentWind w(d);
			ADD_FAILURE() << "accepted bad " << name;
		} catch (const InputError& e) {
			EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
		}
	};
	expectError([](TurbulentWindDef& d) { d.intensity = 1.5; }, "intensity = 1.5");
	expectError([](TurbulentWindDef& d) { d.length_scale = 0; }, "length_scale = 0");
	expectError([](TurbulentWindDef& d) { d.vertical_ratio = 0; }, "vertical_ratio = 0");
	expectError([](TurbulentWindDef& d) { d.lateral_ratio = 2.5; }, "lateral_ratio = 2.5");
	expectError([](TurbulentWindDef& d) { d.mean.u_ref = 0; }, "mean.u_ref = 0");
	expectError([](TurbulentWindDef& d) { d.base_modes = 0; }, "base_modes = 0");
	expectError([](TurbulentWindDef& d) { d.min_wavelength = 100; }, "length_scale");
}

}  // namespace
}  // namespace wb::cfd
