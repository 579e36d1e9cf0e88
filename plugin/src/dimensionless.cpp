#include "windborne/dimensionless.h"

#include <cmath>

#include "windborne/errors.h"

namespace wb {

double tachikawaNumber(double rho, double U, double A, double m, double g)
{
	requirePositive("rho", rho, "kg/m^3");
	requireFinite("U", U, "m/s");
	requirePositive("A", A, "m^2");
	requirePositive("m", m, "kg");
	requirePositive("g", g, "m/s^2");
	return rho * U * U * A / (2.0 * m * g);
}

double froudeNumber(double U, double L, double g)
{
	requireFinite("U", U, "m/s");
	requirePositive("L", L, "m");
	requirePositive("g", g, "m/s^2");
	return U / std::sqrt(g * L);
}

double inertiaParameter(double m, double L, double I)
{
	requirePositive("m", m, "kg");
	requirePositive("L", L, "m");
	requirePositive("I", I, "kg m^2");
	return m * L * L / I;
}

double rotationRate(double omega, double L, double V)
{
	requireFinite("omega", omega, "rad/s");
	requirePositive("L", L, "m");
	requirePositive("V", V, "m/s");
	return omega * L / V;
}

double scaledDistance(double x, double U, double g)
{
	requirePositive("U", U, "m/s");
	return g * x / (U * U);
}

double scaledTime(double t, double U, double g)
{
	requirePositive("U", U, "m/s");
	return g * t / U;
}

double kScaledDistance(double K, double x, double U, double g)
{
	return K * scaledDistance(x, U, g);
}

double kScaledTime(double K, double t, double U, double g)
{
	return K * scaledTime(t, U, g);
}

double linFit(double T)
{
	// Lin et al. (2006), four-term form (docs/validation/sweep.md)
	const double T2 = T * T;
	return T2 * (0.456 + T * (-0.148 + T * (0.024 - 0.0014 * T)));
}

double linSpeedFit(double Kx)
{
	// seed Eq 25
	requireClosed("Kx*", Kx, 0.0, HUGE_VAL);
	return 1.0 - std::exp(-std::sqrt(1.8 * Kx));
}

double eq24Fit(double T)
{
	// seed Eq 24, Table 1
	const double num = T * (0.0174 + T * (0.0666 + T * (0.6404 + T * (0.0861 + T * 0.0030))));
	const double den = 1.0 + T * (0.9675 + T * (0.5874 + T * (0.0926 + T * 0.0034)));
	return num / den;
}

}  // namespace wb
