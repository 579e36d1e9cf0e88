// windborne demos: a plate's aerodynamic coefficients along a trajectory and their phase average
// over its last autorotation cycles, against the effective angle of attack (the seed's Fig 9,
// Kakimpa et al. 2012; definitions of docs/models/static-coefficients.md).
//
// At a trajectory row (state and aerodynamic load, world frame, uniform wind U along +X):
//   relative wind W = U e_x - v, V = |W| (floored at 1e-6 m/s), w = W / V, q = rho V^2 / 2, A = L W
//   C_D = F . w / (q A),   C_L = F . (e_z x w) / (q A),   C_M = M_z / (q A L)
//   beta = atan2(W_y, W_x); theta = atan2(c_y, c_x), c = R_WP e_x the chord direction (for a
//   rotation about +Z only, q_WP = (cos theta/2, 0, 0, sin theta/2), this is that rotation angle);
//   alpha = beta - theta, folded into [0, 180) deg.
// A half turn of the plate maps it onto itself (the plate is symmetric under a rotation of pi
// about its span axis), so its loads repeat after a half turn relative to the wind: alpha is
// folded with period 180 deg and a cycle is a half turn. Cycles are counted on the unwrapped
// alpha_u(t) = beta_u(t) - theta_u(t) (beta and theta each unwrapped along the rows): a cycle ends
// when alpha_u crosses a multiple of pi. theta and alpha_u differ by beta, which drifts slowly in
// autorotation; counting on alpha_u makes every cycle sweep [0, 180) once, so each bin is sampled
// once per cycle. The last complete cycle ends at the last crossing before the impact (the level
// L pi, crossed in the sense s); the cycle before it begins at the last crossing of (L - s) pi
// before that, and so on. Fewer than the requested number of cycles: the flight does not
// autorotate (a fluttering plate rocks about one level and never crosses successive ones).
// Inside the window the load of row i acts over [t_i, t_(i+1)] (the step that starts at t_i)
// and is weighted by the part of that interval inside the window; a bin's value is the
// time-weighted mean of the rows whose alpha lies in it, a cycle mean that of all rows.
#ifndef WINDBORNE_DEMOS_PHASE_AVERAGE_H
#define WINDBORNE_DEMOS_PHASE_AVERAGE_H

#include <string>
#include <vector>

#include <LinearMath/btQuaternion.h>

#include "flight.h"

namespace wb {

// The coefficients at one row.
struct RowCoefficients {
	double V = 0;          // relative wind speed [m/s]
	double beta = 0;       // direction of the relative wind from +X [rad], (-pi, pi]
	double theta = 0;      // chord angle about +Z [rad], (-pi, pi]
	double alpha_deg = 0;  // effective angle of attack folded into [0, 180) [deg]
	double C_D = 0, C_L = 0, C_M = 0;
};
RowCoefficients rowCoefficients(const FlightRow& r, const FlightConfig& c);

// theta: the angle of the chord direction R_WP e_x in the XY plane from +X [rad], (-pi, pi].
double chordAngle(const btQuaternion& q_WP);

// The phase average of a flight (rows from the release to the impact, in time order).
struct PhaseAverage {
	int bins = 0;
	int cyclesWanted = 0;
	int cyclesFound = 0;       // complete half-turn cycles counted back from the impact (up to cyclesWanted)
	bool autorotates = false;  // cyclesFound == cyclesWanted
	std::string reason;        // why not, when !autorotates
	double tStart = 0, tEnd = 0;  // the window [s]
	int sense = 0;             // +1: alpha_u grows (the plate turns clockwise relative to the wind), -1
	double meanC_D = 0, meanC_L = 0, meanC_M = 0;  // cycle means (time-weighted over the window)
	std::vector<double> centre_deg;                // bin centres [deg]
	std::vector<double> weight;                    // time in each bin [s]; 0: empty (its values are NaN)
	std::vector<double> C_D, C_L, C_M;
};
// bins >= 1, cycles >= 1; rows with t < 0 are skipped.
PhaseAverage phaseAverage(const std::vector<const FlightRow*>& rows, const FlightConfig& c, int bins, int cycles);

}  // namespace wb

#endif
