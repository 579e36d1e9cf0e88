// windborne: flight-mode classifier for plate flights, from the rotation history.
//
// Modes (after the seed, Kakimpa et al. 2012, and its Part II; docs/models/flight-modes.md):
// - "flutter": the plate never completes a rotation in one sense; "they rotate in one direction
//   and then the other" (it rocks back and forth).
// - "autorotation": the plate enters sustained rotation in one sense without ever reversing.
// - "transition": the plate flutters (reverses at least once), then settles into sustained
//   one-sense rotation.
// - "spin3d": substantial rotation about axes other than the span axis (6DOF flights only).
// - "undetermined": the history is too short, or matches none of the patterns above (e.g. a
//   single reversal without a full revolution, or a rotation that stopped).
//
// The rules, with the parameters of FlightModeParams:
// 1. The span axis s(t) is the body z axis in world (R_WP e_z) when orientations are given,
//    else world +Z (3DOF flights). The span-axis angle theta(t) = integral of w_W . s dt and the
//    off-axis angle phi = integral of |w_W - (w_W . s) s| dt use the trapezoidal rule.
// 2. Turning points with hysteresis: theta must retreat by reversal_hysteresis [rad] from its
//    running extreme in the current sense before that extreme counts as a turning point (a
//    reversal). The first excursion of reversal_hysteresis from the start sets the initial sense
//    and is not a reversal. A run is the one-sense excursion between turning points; the final
//    run ends at the extreme of the last sense.
// 3. A full revolution is 2 pi rad. Decision, in this order:
//    a. fewer than min_samples samples or zero duration: undetermined;
//    b. phi >= spin3d_min_angle and phi >= spin3d_ratio * integral |w_W . s| dt: spin3d;
//    c. no run reaches 2 pi and reversals >= min_flutter_reversals: flutter;
//    d. no reversal and the final run >= sustained_revolutions * 2 pi: autorotation;
//    e. at least one reversal and the final run >= sustained_revolutions * 2 pi: transition;
//    f. otherwise: undetermined (the result's reason says why).
#ifndef WINDBORNE_FLIGHT_MODE_H
#define WINDBORNE_FLIGHT_MODE_H

#include <string>
#include <vector>

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

namespace wb {

enum class FlightMode { Undetermined, Flutter, Transition, Autorotation, Spin3d };

// "undetermined", "flutter", "transition", "autorotation", "spin3d".
const char* flightModeName(FlightMode mode);
// The inverse; throws wb::InputError naming the value and the accepted names.
FlightMode flightModeFromName(const std::string& name);

struct FlightModeParams {
	double reversal_hysteresis = 0.2;   // retreat from the running extreme that makes a turning point [rad]
	double sustained_revolutions = 1.0; // final one-sense run for autorotation/transition [revolutions of 2 pi]
	int min_flutter_reversals = 2;      // reversals needed to call a flight flutter [-]
	double spin3d_min_angle = 6.283185307179586;  // off-axis rotation for spin3d [rad] (one revolution)
	double spin3d_ratio = 0.5;          // off-axis over span-axis absolute rotation for spin3d [-]
	int min_samples = 3;                // fewer samples: undetermined [-]
};

// Throws wb::InputError naming the first bad field.
void validate(const FlightModeParams& p);

// Rotation history of one flight. t strictly increasing [s]; w_W world angular velocity [rad/s]
// at each t; q_WP empty (3DOF: span axis = world Z) or one orientation per sample.
struct RotationHistory {
	std::vector<double> t;
	std::vector<btVector3> w_W;
	std::vector<btQuaternion> q_WP;
	void add(double time, const btVector3& w, const btQuaternion* q = nullptr);
};

struct FlightModeResult {
	FlightMode mode = FlightMode::Undetermined;
	double span_angle = 0;          // net rotation about the span axis theta(t_end) - theta(t_0) [rad]
	double span_abs_angle = 0;      // integral |w . s| dt [rad]
	double off_axis_angle = 0;      // integral |w - (w . s) s| dt [rad]
	int reversals = 0;              // turning points after the initial sense was set
	double max_run_angle = 0;       // largest one-sense run [rad]
	double final_run_angle = 0;     // the final run [rad]
	double last_reversal_time = -1; // time of the last turning point [s]; -1 if none
	std::string reason;             // one line saying which rule decided
};

// Classifies a history (validates it: sizes, finite values, increasing times; wb::InputError).
FlightModeResult classifyFlightMode(const RotationHistory& history, const FlightModeParams& p = FlightModeParams());

}  // namespace wb

#endif
