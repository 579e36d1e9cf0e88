// Dimensionless groups (docs/models/conventions.md) and the empirical fits (docs/validation/sweep.md).
#include <gtest/gtest.h>

#include <cmath>

#include "windborne/dimensionless.h"
#include "windborne/errors.h"

namespace wb {
namespace {

// the seed's reference plate: L = W = 1 m, t = 0.0254 m, m = 3 kg, U = 20 m/s, rho = 1.225
// -> K = 8.33, Fr_L = 6.39, D = 11.99 (docs/models/conventions.md)
TEST(Dimensionless, ReferencePlate)
{
	EXPECT_EQ(kGravity, 9.81);
	// 1.225 * 400 / (2 * 3 * 9.81) = 8.325; the spec's rounded 8.33 matches g = 9.8 (8.333)
	EXPECT_NEAR(tachikawaNumber(1.225, 20, 1.0, 3.0), 8.33, 0.01);
	EXPECT_NEAR(tachikawaNumber(1.225, 20, 1.0, 3.0), 1.225 * 400 / (2 * 3 * 9.81), 1e-14);
	EXPECT_NEAR(froudeNumber(20, 1.0), 6.39, 0.005);
	const double Izz = 3.0 * (1.0 + 0.0254 * 0.0254) / 12;
	EXPECT_NEAR(inertiaParameter(3.0, 1.0, Izz), 11.99, 0.005);
	EXPECT_NEAR(rotationRate(15.0, 1.0, 20.0), 0.75, 1e-15);
	EXPECT_NEAR(rotationRate(-15.0, 2.0, 20.0), -1.5, 1e-15);
}

TEST(Dimensionless, ScaledVariables)
{
	EXPECT_NEAR(scaledDistance(40.77, 20), 9.81 * 40.77 / 400, 1e-14);
	EXPECT_NEAR(scaledTime(2.0, 20), 0.981, 1e-14);
	const double K = 8.33;
	EXPECT_NEAR(kScaledDistance(K, 10, 20), K * 9.81 * 10 / 400, 1e-13);
	EXPECT_NEAR(kScaledTime(K, 1.5, 20), K * 9.81 * 1.5 / 20, 1e-13);
	// same K, Fr_L, D under scaling L -> s L, U -> sqrt(s) U, m -> s^3 m (rho fixed, A = L^2)
	const double s = 4.0;
	EXPECT_NEAR(tachikawaNumber(1.225, 20 * std::sqrt(s), s * s, 3.0 * s * s * s), tachikawaNumber(1.225, 20, 1, 3), 1e-12);
	EXPECT_NEAR(froudeNumber(20 * std::sqrt(s), s), froudeNumber(20, 1), 1e-12);
}

TEST(Dimensionless, Validation)
{
	EXPECT_THROW(tachikawaNumber(1.225, 20, 1, 0), InputError);
	EXPECT_THROW(tachikawaNumber(-1, 20, 1, 3), InputError);
	EXPECT_THROW(froudeNumber(20, 0), InputError);
	EXPECT_THROW(inertiaParameter(3, 1, -1), InputError);
	EXPECT_THROW(rotationRate(1, 1, 0), InputError);
	EXPECT_THROW(scaledTime(1, 0), InputError);
	EXPECT_THROW(linSpeedFit(-0.1), InputError);
}

// seed Eq 24 with Table 1: T = 2 -> 1.135, 4 -> 3.192, 8 -> 7.275, 20 -> 18.52 (within 0.5 %),
// slope -> C5/D4 = 0.882 (docs/validation/sweep.md)
TEST(EmpiricalFits, Eq24PublishedValues)
{
	EXPECT_NEAR(eq24Fit(2), 1.135, 0.005 * 1.135);
	EXPECT_NEAR(eq24Fit(4), 3.192, 0.005 * 3.192);
	EXPECT_NEAR(eq24Fit(8), 7.275, 0.005 * 7.275);
	EXPECT_NEAR(eq24Fit(20), 18.52, 0.005 * 18.52);
	EXPECT_NEAR(eq24Fit(12), 11.3, 0.02 * 11.3);
	EXPECT_NEAR(eq24Fit(16), 14.9, 0.02 * 14.9);
	EXPECT_EQ(eq24Fit(0), 0.0);
	EXPECT_NEAR((eq24Fit(1e5 + 1) - eq24Fit(1e5)), 0.0030 / 0.0034, 1e-3);
}

// Lin et al. (2006): Kx* = 0.456 T^2 - 0.148 T^3 + 0.024 T^4 - 0.0014 T^5
TEST(EmpiricalFits, LinFits)
{
	EXPECT_NEAR(linFit(1.0), 0.456 - 0.148 + 0.024 - 0.0014, 1e-15);
	EXPECT_NEAR(linFit(2.0), 0.456 * 4 - 0.148 * 8 + 0.024 * 16 - 0.0014 * 32, 1e-14);
	EXPECT_NEAR(linFit(4.0), 2.5344, 1e-12);
	EXPECT_EQ(linFit(0.0), 0.0);
	EXPECT_EQ(kLinFitSigma, 0.134);
	// u/U = 1 - exp(-sqrt(1.8 Kx*)) (seed Eq 25)
	EXPECT_EQ(linSpeedFit(0), 0.0);
	EXPECT_NEAR(linSpeedFit(2.0), 1 - std::exp(-std::sqrt(3.6)), 1e-15);
	EXPECT_NEAR(linSpeedFit(10.0), 0.98563, 1e-5);
	EXPECT_EQ(kLinSpeedSigma, 0.0814);
	EXPECT_EQ(kSeedCfdSpeedSigma, 0.162);
}

}  // namespace
}  // namespace wb
