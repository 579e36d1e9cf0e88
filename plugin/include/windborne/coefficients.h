// windborne: flat-plate aerodynamic coefficients shared by the quasi-steady models.
//
// Static coefficients (docs/models/static-coefficients.md): Hoerner's separated-flow normal force scaled to
// the broadside value C_N90, the Rayleigh/Kirchhoff centre of pressure, and their drag / lift /
// moment projections in the 2D convention of section 2 (drag along the relative wind w, lift
// along Z x w, moment about +Z, alpha = wrap(beta - theta)).
//
// Rotating-plate cycle-mean and rms coefficients as functions of |omega*|: either the
// ESTIMATE defaults of docs/models/static-coefficients.md or a table loaded from CSV.
#ifndef WINDBORNE_COEFFICIENTS_H
#define WINDBORNE_COEFFICIENTS_H

#include <string>
#include <vector>

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>

#include "windborne/plate.h"

namespace wb {

// Broadside normal-force coefficient of a square plate (Hoerner) [-]; 1.98 for a 2D strip.
constexpr double kCn90Default = 1.17;
// Relative speeds below this give exactly zero load (no direction can be defined) [m/s].
constexpr double kMinRelativeSpeed = 1e-12;
// Floor of V in omega* = omega L / V [m/s] (docs/models/static-coefficients.md).
constexpr double kOmegaStarSpeedFloor = 1e-6;

// |cos alpha| at or below this is broadside: the centre-of-pressure offset is taken as zero
// (e/L < 2e-13 there), in the 2D projections and the vector form alike.
constexpr double kBroadsideCos = 1e-12;

// Wraps an angle [rad] into (-pi, pi]. Non-finite input gives NaN.
double wrapAngle(double a);

// Sign with sgn(0) = 0 (the seed's k1, Eq 29).
inline double sgn(double x) { return (x > 0) ? 1.0 : ((x < 0) ? -1.0 : 0.0); }

// C_N(alpha) = C_N90 0.505 / (0.222 + 0.283/|sin alpha|), C_N(0) = 0 [-].
double normalForceCoefficient(double alpha, double cn90 = kCn90Default);
// The same from |sin alpha| (no trigonometry, no division by zero).
inline double normalForceCoefficientAbsSin(double absSin, double cn90)
{
	return cn90 * 0.505 * absSin / (0.222 * absSin + 0.283);
}

// Centre-of-pressure offset over chord e/L = 0.75 |cos alpha| / (4 + pi |sin alpha|) [-],
// measured from the centroid toward the upwind (leading) edge.
double centreOfPressureRatio(double alpha);
inline double centreOfPressureRatioAbs(double absSin, double absCos)
{
	return 0.75 * absCos / (4.0 + 3.14159265358979323846 * absSin);
}

// Drag, lift and moment coefficients in the section-2 convention [-].
struct PlateCoefficients {
	double cd = 0;  // along w
	double cl = 0;  // along Z x w
	double cm = 0;  // about +Z, reference length L
};

// Static coefficients: C_Ds = C_N |sin a|, C_Ls = C_N cos a sgn(sin a),
// C_Ms = -C_N (e/L) sgn(sin 2a).
PlateCoefficients staticCoefficients(double alpha, double cn90 = kCn90Default);
// The same from sin alpha and cos alpha (what the models use: no atan2, no sin/cos).
PlateCoefficients staticCoefficientsSinCos(double sinA, double cosA, double cn90);

// Cycle mean of C_Ds over a full rotation, Cbar_Ds = (1/2pi) int C_Ds d alpha [-]
// (0.6314 for C_N90 = 1.17). Computed numerically once (composite Simpson, error < 1e-13).
double meanStaticDrag(double cn90 = kCn90Default);

// Vector form of the static load on a rectangular plate (the QS3D static part):
// F_N = q A C_N sgn(Wv.n) n applied at r_cp = e u_up, M = r_cp x F_N, where n is the plate normal
// (body y), u_up the unit in-plane vector toward the upwind edge (minus the in-plane part of Wv,
// normalised) and e uses the planform chord along u_up. Wind along the normal (in-plane part
// at or below kBroadsideCos V): r_cp = 0.
struct StaticPlateLoad {
	btVector3 F_W{0, 0, 0};     // [N]
	btVector3 M_W{0, 0, 0};     // about the centroid [N m]
	btVector3 r_cp_W{0, 0, 0};  // centre of pressure relative to the centroid [m]
	double sinA = 0;            // |Wv.n| / V
	double cosA = 0;            // |in-plane part of Wv| / V
};
// Wv_W = u_air_W - v_WP [m/s]; R_WP body -> world; rho [kg/m^3]. Zero below kMinRelativeSpeed.
StaticPlateLoad staticPlateLoad(const btVector3& Wv_W, const btMatrix3x3& R_WP,
                                const PlateGeometry& g, double rho, double cn90 = kCn90Default);

// Chord length [m] of an L x W rectangle through its centroid along the in-plane body direction
// (ux, uz) (components along body x and body z, any length > 0).
double planformChord(const PlateGeometry& g, double ux, double uz);

// Cycle-mean and rms coefficients of a plate rotating at omega* [-].
struct RotatingValues {
	double cd_mean = 0, cl_mean = 0, cm_mean = 0;  // Cbar_D, Cbar_L (magnitude), Cbar_M
	double cd_rms = 0, cl_rms = 0, cm_rms = 0;     // Crms about zero
};

// Cycle means and the amplitudes A_X = sqrt(max(0, 2 (Crms_X^2 - Cbar_X^2))) of QS2's sinusoids [-].
struct RotatingSinusoid {
	double cd_mean = 0, cl_mean = 0, cm_mean = 0;
	double cd_amp = 0, cl_amp = 0, cm_amp = 0;
};

// One row of a rotating-plate table.
struct RotatingRow {
	double omega_star = 0;
	RotatingValues v;
};

// Rotating-plate coefficients as functions of |omega*|.
// Default-constructed: the ESTIMATE fits of docs/models/static-coefficients.md (built from the seed's stated
// constraints, not read off its Figs 6-7; factor-2 uncertainty on the lift and moment means):
//   Cbar_D = 0.63 + 0.60 (1 - exp(-w/0.6)),  Crms_D = sqrt(Cbar_D^2 + 0.41^2)
//   Cbar_L = 0.90 (1 - exp(-w/0.4)),         Crms_L = sqrt(Cbar_L^2 + 0.49^2)
//   Cbar_M = 0.04 (1 - (w/0.75)^2),          Crms_M = sqrt(Cbar_M^2 + 0.0625^2),  w = |omega*|.
// From a table: linear interpolation in |omega*|, constant beyond the ends.
class RotatingCoefficients {
public:
	RotatingCoefficients();  // the ESTIMATE defaults
	static RotatingCoefficients estimate() { return RotatingCoefficients(); }
	// CSV with a header line naming the columns omega_star, CD_mean, CL_mean, CM_mean, CD_rms,
	// CL_rms, CM_rms (any order; other columns ignored); comma-separated; blank lines and lines
	// starting with '#' skipped. omega_star >= 0 strictly increasing; rms >= 0; all finite.
	// Throws wb::InputError naming the file, the line and what is wrong.
	static RotatingCoefficients fromCsv(const std::string& path);
	// A table given in memory (validated like a file; `source` names it in messages).
	static RotatingCoefficients fromRows(std::vector<RotatingRow> rows, const std::string& source);

	// Values at |omegaStar| (the sign is ignored; callers apply s = sgn(omega)).
	RotatingValues at(double omegaStar) const;
	// The means alone (what QS1 and QS3D need; the rms fields are left 0).
	RotatingValues meansAt(double omegaStar) const;
	// Means and QS2 amplitudes (ESTIMATE: the amplitudes are the constants sqrt(2) 0.41,
	// sqrt(2) 0.49, sqrt(2) 0.0625; table: from the interpolated mean and rms).
	RotatingSinusoid sinusoidAt(double omegaStar) const;
	// True for the ESTIMATE defaults (tools print this in their summaries).
	bool isEstimate() const { return m_rows.empty(); }
	// "ESTIMATE (docs/models/static-coefficients.md defaults)" or the table's file name.
	const std::string& source() const { return m_source; }
	const std::vector<RotatingRow>& rows() const { return m_rows; }

	// Amplitude of a sinusoid with the variance rms^2 - mean^2: sqrt(max(0, 2 (rms^2 - mean^2))).
	static double amplitude(double rms, double mean);

private:
	std::vector<RotatingRow> m_rows;  // empty: ESTIMATE defaults
	std::string m_source;
};

}  // namespace wb

#endif
