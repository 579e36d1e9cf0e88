// Tests of the random-Fourier-mode inflow turbulence (fluid/src/inflow_turbulence.cpp): intensity,
// mean, integral length scale (against the von Karman closed form), divergence, frozen convection,
// the batched plane filler, reproducibility and the checkpoint guard.
#include "windborne/fluid/inflow_turbulence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace wb::fluid;

namespace {

InflowTurbulenceDef baseDef()
{
	InflowTurbulenceDef d;
	d.mean_velocity_W = {12.0, 0.0, 0.0};
	d.intensity = 0.08;
	d.length_scale = 0.2;
	d.min_wavelength = 0.05;  // 4 cells of 0.0125 m
	d.base_modes = 128;
	d.seed = 42;
	return d;
}

// trapezoid of f on [0, rmax] with n intervals
template <class F>
double integrate(F f, double rmax, int n)
{
	double s = 0.5 * (f(0.0) + f(rmax));
	for (int i = 1; i < n; ++i)
		s += f(rmax * i / n);
	return s * rmax / n;
}

// an inlet plane on `face` at time t (s): points at the tangential coordinates c1 x c2 (m), the
// velocity written into un, ut1, ut2 (c1.size() * c2.size() values each)
InflowPlane planeOf(Face face, double t, const std::vector<double>& c1, const std::vector<double>& c2,
	std::vector<double>& un, std::vector<double>& ut1, std::vector<double>& ut2)
{
	InflowPlane plane;
	plane.face = face;
	plane.t = t;
	plane.n1 = int(c1.size());
	plane.n2 = int(c2.size());
	plane.c1 = c1.data();
	plane.c2 = c2.data();
	plane.un = un.data();
	plane.ut1 = ut1.data();
	plane.ut2 = ut2.data();
	return plane;
}

}  // namespace

// The realised Reynolds stresses are exactly (I U)^2 delta_ij by construction (12 images of each
// base mode).
TEST(InflowTurbulence, RealisedStressesExactlyIsotropic)
{
	const InflowTurbulenceDef d = baseDef();
	const InflowTurbulence gen(d);
	EXPECT_EQ(gen.modeCount(), 12 * d.base_modes);
	const double target = std::pow(d.intensity * 12.0, 2);
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j)
			EXPECT_NEAR(gen.realisedStress(i, j), i == j ? target : 0.0, 1e-12 * target) << i << j;
}

// The spectrum: untruncated, L = sqrt(pi) Gamma(5/6) / Gamma(1/3) a = 0.74683 a, and the ensemble
// correlation computed from E(k) by the isotropic relation equals the von Karman closed form
// 2^(2/3)/Gamma(1/3) xi^(1/3) K_1/3(xi). Truncated, the solved a gives exactly the target L.
TEST(InflowTurbulence, SpectrumMatchesVonKarmanClosedForm)
{
	EXPECT_NEAR(InflowTurbulence::integralScale(1.0, 1e6), std::sqrt(M_PI) * std::tgamma(5.0 / 6.0) / std::tgamma(1.0 / 3.0), 2e-4);
	InflowTurbulenceDef d = baseDef();
	d.min_wavelength = 0.0;
	const InflowTurbulence untruncated(d);
	const double a = untruncated.spectrumScale();
	for (double r : {0.05, 0.1, 0.2, 0.4, 0.8})
		EXPECT_NEAR(untruncated.targetCorrelation(r), InflowTurbulence::vonKarmanCorrelation(r, a), 3e-3) << r;
	// the closed form integrates to L
	EXPECT_NEAR(integrate([&](double r) { return InflowTurbulence::vonKarmanCorrelation(r, a); }, 40 * d.length_scale, 40000),
		d.length_scale, 0.01 * d.length_scale);

	const InflowTurbulence truncated(baseDef());
	EXPECT_NEAR(InflowTurbulence::integralScale(truncated.spectrumScale(), truncated.maxWavenumber()), 0.2, 1e-9);
	EXPECT_NEAR(truncated.maxWavenumber(), 2 * M_PI / 0.05, 1e-9);
	// the truncated target correlation integrates to L too
	EXPECT_NEAR(integrate([&](double r) { return truncated.targetCorrelation(r); }, 12 * 0.2, 240), 0.2, 0.02 * 0.2);
}

// The realised longitudinal correlation of the modes is an unbiased sample of the target: its
// mean over 8 seeds (256 base modes each) is within 0.03 of the target. (One realisation with 128
// base modes scatters by up to ~0.08, i.e. its integral scale by up to ~15 %.)
TEST(InflowTurbulence, RealisedCorrelationUnbiased)
{
	InflowTurbulenceDef d = baseDef();
	d.base_modes = 256;
	const InflowTurbulence ref(d);
	for (double r : {0.02, 0.05, 0.1, 0.2, 0.4})
	{
		double mean = 0.0;
		for (std::uint64_t seed = 1; seed <= 8; ++seed)
		{
			d.seed = seed;
			mean += InflowTurbulence(d).realisedCorrelation(r) / 8.0;
		}
		EXPECT_NEAR(mean, ref.targetCorrelation(r), 0.03) << r;
	}
}

// Sampled signal on an inlet plane over a long record (frozen turbulence): mean = U, rms / U = I
// for every component within a few per cent, and the integral length scale from the temporal
// autocorrelation (Taylor: L = U int R dtau) within 20 % of the target (one realisation of 1536
// modes; 6 seeds gave ratios 0.99-1.12 with these settings).
TEST(InflowTurbulence, SampledStatisticsMatchTargets)
{
	const InflowTurbulenceDef d = baseDef();
	const InflowTurbulence gen(d);
	const double U = 12.0, L = d.length_scale, I = d.intensity;
	const int n1 = 12, n2 = 12, nt = 1600;
	const double dt = 0.125 * L / U;  // record of 200 L/U
	std::vector<double> c1(n1), c2(n2);
	for (int a = 0; a < n1; ++a)
		c1[a] = L * a;
	for (int b = 0; b < n2; ++b)
		c2[b] = L * b;
	const int np = n1 * n2;
	std::vector<double> un(np), ut1(np), ut2(np);
	std::vector<std::vector<double>> series(np, std::vector<double>(nt));
	double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0};
	for (int m = 0; m < nt; ++m)
	{
		InflowPlane plane = planeOf(Face::XMin, m * dt, c1, c2, un, ut1, ut2);
		gen.fillPlane(plane, 0.0);
		for (int q = 0; q < np; ++q)
		{
			const double val[3] = {un[q], ut1[q], ut2[q]};
			for (int c = 0; c < 3; ++c)
			{
				sum[c] += val[c];
				sum2[c] += val[c] * val[c];
			}
			series[q][m] = un[q] - U;
		}
	}
	const double n = double(np) * nt;
	const double mean[3] = {U, 0.0, 0.0};
	for (int c = 0; c < 3; ++c)
	{
		const double mu = sum[c] / n;
		const double rms = std::sqrt(sum2[c] / n - mu * mu);
		EXPECT_NEAR(mu, mean[c], 0.05 * I * U) << "component " << c;
		EXPECT_NEAR(rms / U, I, 0.05 * I) << "component " << c;
	}
	// temporal autocorrelation of u'_x up to lag 3 L / U, averaged over the plane
	const int lagMax = int(std::lround(3.0 * L / U / dt));
	std::vector<double> R(lagMax + 1, 0.0);
	for (int lag = 0; lag <= lagMax; ++lag)
	{
		double s = 0.0;
		for (int q = 0; q < np; ++q)
			for (int m = 0; m + lag < nt; ++m)
				s += series[q][m] * series[q][m + lag];
		R[lag] = s / (double(np) * (nt - lag));
	}
	double Lmeas = 0.5 * (R[0] + R[lagMax]);
	for (int lag = 1; lag < lagMax; ++lag)
		Lmeas += R[lag];
	Lmeas *= U * dt / R[0];
	const double Ltarget = integrate([&](double r) { return gen.targetCorrelation(r); }, 3.0 * L, 90);
	EXPECT_NEAR(Lmeas, Ltarget, 0.20 * Ltarget) << "measured " << Lmeas << " target(0..3L) " << Ltarget;
	EXPECT_GT(Ltarget, 0.85 * L);  // most of the integral scale lies within 3 L
}

// div u' = 0: the analytic gradient is traceless to round-off and agrees with central differences.
TEST(InflowTurbulence, DivergenceFreeAndGradientConsistent)
{
	const InflowTurbulence gen(baseDef());
	for (const Vec3& x : {Vec3{0.1, 0.3, -0.2}, Vec3{1.7, -0.4, 0.9}})
	{
		const double t = 0.37;
		const Gradient3 g = gen.fluctuationGradient(x, t);
		double mag = 0.0;
		for (auto& row : g)
			for (double v : row)
				mag += v * v;
		mag = std::sqrt(mag);
		ASSERT_GT(mag, 1.0);  // I U / L ~ 5 1/s
		EXPECT_LT(std::fabs(g[0][0] + g[1][1] + g[2][2]), 1e-12 * mag);
		const double h = 1e-5;
		for (int j = 0; j < 3; ++j)
		{
			Vec3 dp{j == 0 ? h : 0.0, j == 1 ? h : 0.0, j == 2 ? h : 0.0};
			const Vec3 up = gen.fluctuation(x + dp, t), um = gen.fluctuation(x - dp, t);
			EXPECT_NEAR((up.x() - um.x()) / (2 * h), g[0][j], 1e-6 * mag);
			EXPECT_NEAR((up.y() - um.y()) / (2 * h), g[1][j], 1e-6 * mag);
			EXPECT_NEAR((up.z() - um.z()) / (2 * h), g[2][j], 1e-6 * mag);
		}
	}
}

// Frozen turbulence: u'(x, t) = u'(x - U t e, 0). With a decorrelation time it is not frozen.
TEST(InflowTurbulence, FrozenConvection)
{
	InflowTurbulenceDef d = baseDef();
	d.mean_velocity_W = {6.0, 0.0, 8.0};  // |U| = 10, e = (0.6, 0, 0.8)
	const InflowTurbulence gen(d);
	const Vec3 x{0.2, 0.1, -0.3};
	const double t = 0.05;
	const Vec3 a = gen.fluctuation(x, t);
	const Vec3 b = gen.fluctuation(x - (10.0 * t) * Vec3{0.6, 0.0, 0.8}, 0.0);
	EXPECT_NEAR(a.x(), b.x(), 1e-10);
	EXPECT_NEAR(a.y(), b.y(), 1e-10);
	EXPECT_NEAR(a.z(), b.z(), 1e-10);
	d.decorrelation_time = 0.01;
	const InflowTurbulence gen2(d);
	const Vec3 c = gen2.fluctuation(x, t), e = gen2.fluctuation(x - (10.0 * t) * Vec3{0.6, 0.0, 0.8}, 0.0);
	EXPECT_GT(std::fabs(c.x() - e.x()) + std::fabs(c.y() - e.y()) + std::fabs(c.z() - e.z()), 1e-3);
}

// The batched plane filler equals the point evaluation on x- and y-faces (axis mapping and the
// angle-addition tables).
TEST(InflowTurbulence, FillPlaneMatchesPointEvaluation)
{
	const InflowTurbulenceDef d = baseDef();
	const InflowTurbulence gen(d);
	const int n1 = 5, n2 = 4;
	std::vector<double> c1 = {0.0, 0.1, 0.25, 0.4, 0.7}, c2 = {-0.2, 0.0, 0.3, 0.5};
	std::vector<double> un(n1 * n2), ut1(n1 * n2), ut2(n1 * n2);
	for (Face face : {Face::XMin, Face::YMax})
	{
		InflowPlane plane = planeOf(face, 0.123, c1, c2, un, ut1, ut2);
		const double xn = 0.8;
		gen.fillPlane(plane, xn);
		for (int b = 0; b < n2; ++b)
			for (int a = 0; a < n1; ++a)
			{
				const int q = a + n1 * b;
				if (face == Face::XMin)
				{
					const Vec3 v = gen.velocity({xn, c1[a], c2[b]}, plane.t);
					EXPECT_NEAR(un[q], v.x(), 1e-12);
					EXPECT_NEAR(ut1[q], v.y(), 1e-12);
					EXPECT_NEAR(ut2[q], v.z(), 1e-12);
				}
				else
				{
					const Vec3 v = gen.velocity({c1[a], xn, c2[b]}, plane.t);
					EXPECT_NEAR(un[q], v.y(), 1e-12);
					EXPECT_NEAR(ut1[q], v.x(), 1e-12);
					EXPECT_NEAR(ut2[q], v.z(), 1e-12);
				}
			}
	}
}

// Reproducible from the seed (bitwise), different for another seed; the checkpoint guard accepts
// the same generator and rejects another.
TEST(InflowTurbulence, ReproducibleAndCheckpointGuard)
{
	const InflowTurbulence a(baseDef()), b(baseDef());
	InflowTurbulenceDef d2 = baseDef();
	d2.seed = 43;
	const InflowTurbulence c(d2);
	EXPECT_EQ(a.modeHash(), b.modeHash());
	EXPECT_NE(a.modeHash(), c.modeHash());
	const Vec3 x{0.3, -0.1, 0.2};
	const Vec3 ua = a.fluctuation(x, 0.2), ub = b.fluctuation(x, 0.2), uc = c.fluctuation(x, 0.2);
	EXPECT_EQ(ua.x(), ub.x());
	EXPECT_EQ(ua.y(), ub.y());
	EXPECT_EQ(ua.z(), ub.z());
	EXPECT_NE(ua.x(), uc.x());
	const CheckpointHook hook = a.checkpointHook();
	EXPECT_EQ(hook.name, "inflow_turbulence");
	const std::string bytes = hook.save();
	EXPECT_NO_THROW(b.loadState(bytes));
	EXPECT_THROW(c.loadState(bytes), InputError);
}

TEST(InflowTurbulence, BadInputNamesParameter)
{
	InflowTurbulenceDef d = baseDef();
	d.intensity = 1.5;
	try
	{
		InflowTurbulence gen(d);
		FAIL() << "no InputError";
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("inflow_turbulence.intensity = 1.5"), std::string::npos) << e.what();
	}
	d = baseDef();
	d.length_scale = 0.01;  // below 0.49 lambda_min = 0.0245 m
	EXPECT_THROW(InflowTurbulence{d}, InputError);
	d = baseDef();
	d.mean_velocity_W = {0.0, 0.0, 0.0};
	EXPECT_THROW(InflowTurbulence{d}, InputError);
	d = baseDef();
	d.base_modes = 0;
	EXPECT_THROW(InflowTurbulence{d}, InputError);
	d = baseDef();
	d.length_scale = std::nan("");
	EXPECT_THROW(InflowTurbulence{d}, InputError);
}
