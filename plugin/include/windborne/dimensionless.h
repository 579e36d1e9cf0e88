// windborne: the dimensionless groups of plate debris flight (docs/models/conventions.md) and the
// empirical trajectory fits used for validation (docs/validation/sweep.md). SI units; g = kGravity.
#ifndef WINDBORNE_DIMENSIONLESS_H
#define WINDBORNE_DIMENSIONLESS_H

namespace wb {

// Standard gravity used throughout the project [m/s^2].
constexpr double kGravity = 9.81;

// Tachikawa number K = rho U^2 A / (2 m g) [-]; rho [kg/m^3], U [m/s], A [m^2], m [kg].
double tachikawaNumber(double rho, double U, double A, double m, double g = kGravity);
// Froude number Fr_L = U / sqrt(g L) [-].
double froudeNumber(double U, double L, double g = kGravity);
// Inertia parameter D = m L^2 / I [-]; I [kg m^2] about the rotation axis.
double inertiaParameter(double m, double L, double I);
// Rotation rate omega* = omega L / V [-]; omega [rad/s], V [m/s] > 0.
double rotationRate(double omega, double L, double V);
// x* = g x / U^2 and t* = g t / U [-].
double scaledDistance(double x, double U, double g = kGravity);
double scaledTime(double t, double U, double g = kGravity);
// Kx* = K g x / U^2 and Kt* = K g t / U [-].
double kScaledDistance(double K, double x, double U, double g = kGravity);
double kScaledTime(double K, double t, double U, double g = kGravity);

// Lin, Letchford & Holmes (2006), four-term fit: Kx* = 0.456 T^2 - 0.148 T^3 + 0.024 T^4
// - 0.0014 T^5, T = Kt* (unphysical past T ~ 7).
double linFit(double T);
constexpr double kLinFitSigma = 0.134;        // sigma of Kx* about linFit
// Lin et al. (2006) horizontal speed: u/U = 1 - exp(-sqrt(1.8 Kx*)) (seed Eq 25), Kx* >= 0.
double linSpeedFit(double Kx);
constexpr double kLinSpeedSigma = 0.0814;     // sigma of u/U in the experiments (seed Eq 25)
constexpr double kSeedCfdSpeedSigma = 0.162;  // sigma of u/U of the seed's CFD about Eq 25
// The seed's rational fit to its CFD trajectories (Eq 24, Table 1); slope -> C5/D4 = 0.882.
double eq24Fit(double T);

}  // namespace wb

#endif
