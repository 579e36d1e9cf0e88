// windborne: flight-mode classifier (rules in flight_mode.h and docs/models/flight-modes.md).
#include "windborne/flight_mode.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <LinearMath/btMatrix3x3.h>

#include "windborne/errors.h"

namespace wb {
namespace {

constexpr double kRevolution = 2 * M_PI;

std::string num(double v)
{
	std::ostringstream s;
	s.precision(6);
	s << v;
	return s.str();
}

}  // namespace

const char* flightModeName(FlightMode mode)
{
	switch (mode)
	{
	case FlightMode::Flutter: return "flutter";
	case FlightMode::Transition: return "transition";
	case FlightMode::Autorotation: return "autorotation";
	case FlightMode::Spin3d: return "spin3d";
	case FlightMode::Undetermined: break;
	}
	return "undetermined";
}

FlightMode flightModeFromName(const std::string& name)
{
	for (FlightMode m : {FlightMode::Undetermined, FlightMode::Flutter, FlightMode::Transition, FlightMode::Autorotation,
	                     FlightMode::Spin3d})
		if (name == flightModeName(m)) return m;
	throw InputError("flight mode = '" + name +
	                 "' is out of range: must be one of undetermined, flutter, transition, autorotation, spin3d");
}

void validate(const FlightModeParams& p)
{
	requirePositive("reversal_hysteresis", p.reversal_hysteresis, "rad");
	requirePositive("sustained_revolutions", p.sustained_revolutions);
	requireClosed("min_flutter_reversals", p.min_flutter_reversals, 1, std::numeric_limits<int>::max());
	requirePositive("spin3d_min_angle", p.spin3d_min_angle, "rad");
	requireClosed("spin3d_ratio", p.spin3d_ratio, 0, std::numeric_limits<double>::max());
	requireClosed("min_samples", p.min_samples, 2, std::numeric_limits<int>::max());
}

void RotationHistory::add(double time, const btVector3& w, const btQuaternion* q)
{
	t.push_back(time);
	w_W.push_back(w);
	if (q) q_WP.push_back(*q);
}

FlightModeResult classifyFlightMode(const RotationHistory& h, const FlightModeParams& p)
{
	validate(p);
	const std::size_t n = h.t.size();
	if (h.w_W.size() != n)
		throw InputError("w_W size = " + std::to_string(h.w_W.size()) + " is out of range: must equal t size " +
		                 std::to_string(n));
	if (!h.q_WP.empty() && h.q_WP.size() != n)
		throw InputError("q_WP size = " + std::to_string(h.q_WP.size()) + " is out of range: must be 0 or t size " +
		                 std::to_string(n));
	for (std::size_t i = 0; i < n; ++i)
	{
		const btVector3& w = h.w_W[i];
		if (!std::isfinite(h.t[i]) || !std::isfinite(w.x()) || !std::isfinite(w.y()) || !std::isfinite(w.z()))
			throw InputError("history sample " + std::to_string(i) + " (t = " + num(h.t[i]) +
			                 " s) is out of range: t and w_W must be finite");
		if (i > 0 && !(h.t[i] > h.t[i - 1]))
			throw InputError("t[" + std::to_string(i) + "] = " + num(h.t[i]) +
			                 " s is out of range: times must be strictly increasing (previous " + num(h.t[i - 1]) + " s)");
	}

	FlightModeResult r;
	if (int(n) < p.min_samples || n < 2)
	{
		r.reason = "too short: " + std::to_string(n) + " samples < min_samples = " + std::to_string(p.min_samples);
		return r;
	}

	// 1. span-axis and off-axis angles (trapezoidal rule)
	auto spanAxis = [&](std::size_t i) {
		return h.q_WP.empty() ? btVector3(0, 0, 1) : btMatrix3x3(h.q_WP[i].normalized()).getColumn(2);
	};
	std::vector<double> theta(n, 0.0);
	double prevRate = h.w_W[0].dot(spanAxis(0));
	double prevOff = (h.w_W[0] - prevRate * spanAxis(0)).length();
	for (std::size_t i = 1; i < n; ++i)
	{
		const btVector3 s = spanAxis(i);
		const double rate = h.w_W[i].dot(s);
		const double off = (h.w_W[i] - rate * s).length();
		const double dt = h.t[i] - h.t[i - 1];
		theta[i] = theta[i - 1] + 0.5 * (rate + prevRate) * dt;
		r.off_axis_angle += 0.5 * (off + prevOff) * dt;
		// |rate| integrated exactly for a linear rate that changes sign inside the interval
		if ((rate >= 0) == (prevRate >= 0))
			r.span_abs_angle += 0.5 * std::fabs(rate + prevRate) * dt;
		else
			r.span_abs_angle += 0.5 * (rate * rate + prevRate * prevRate) / std::fabs(rate - prevRate) * dt;
		prevRate = rate;
		prevOff = off;
	}
	r.span_angle = theta[n - 1];

	// 2. turning points with hysteresis
	const double hys = p.reversal_hysteresis;
	int sense = 0;
	double hi = theta[0], lo = theta[0];
	double runStart = 0, ext = 0, extTime = h.t[0];
	for (std::size_t i = 1; i < n; ++i)
	{
		const double th = theta[i];
		if (sense == 0)
		{
			hi = std::max(hi, th);
			lo = std::min(lo, th);
			if (th - lo >= hys) sense = +1, runStart = lo, ext = th, extTime = h.t[i];
			else if (hi - th >= hys) sense = -1, runStart = hi, ext = th, extTime = h.t[i];
			continue;
		}
		if (sense * (th - ext) > 0)
		{
			ext = th;
			extTime = h.t[i];
		}
		else if (sense * (ext - th) >= hys)
		{
			r.max_run_angle = std::max(r.max_run_angle, std::fabs(ext - runStart));
			++r.reversals;
			r.last_reversal_time = extTime;
			sense = -sense;
			runStart = ext;
			ext = th;
			extTime = h.t[i];
		}
	}
	r.final_run_angle = sense == 0 ? 0.0 : std::fabs(ext - runStart);
	r.max_run_angle = std::max(r.max_run_angle, r.final_run_angle);

	// 3. decision
	const double sustained = p.sustained_revolutions * kRevolution;
	const bool completed = r.max_run_angle >= kRevolution;
	if (r.off_axis_angle >= p.spin3d_min_angle && r.off_axis_angle >= p.spin3d_ratio * r.span_abs_angle)
	{
		r.mode = FlightMode::Spin3d;
		r.reason = "off-axis rotation " + num(r.off_axis_angle) + " rad >= " + num(p.spin3d_min_angle) + " rad and >= " +
		           num(p.spin3d_ratio) + " x span-axis rotation " + num(r.span_abs_angle) + " rad";
	}
	else if (!completed && r.reversals >= p.min_flutter_reversals)
	{
		r.mode = FlightMode::Flutter;
		r.reason = std::to_string(r.reversals) + " reversals, largest one-sense run " + num(r.max_run_angle) +
		           " rad < 2 pi";
	}
	else if (r.reversals == 0 && r.final_run_angle >= sustained)
	{
		r.mode = FlightMode::Autorotation;
		r.reason = "no reversal, one-sense rotation " + num(r.final_run_angle) + " rad >= " + num(sustained) + " rad";
	}
	else if (r.reversals >= 1 && r.final_run_angle >= sustained)
	{
		r.mode = FlightMode::Transition;
		r.reason = std::to_string(r.reversals) + " reversals (last at t = " + num(r.last_reversal_time) +
		           " s), then one-sense rotation " + num(r.final_run_angle) + " rad >= " + num(sustained) + " rad";
	}
	else
	{
		r.mode = FlightMode::Undetermined;
		r.reason = "no rule applies: " + std::to_string(r.reversals) + " reversals, largest run " + num(r.max_run_angle) +
		           " rad, final run " + num(r.final_run_angle) + " rad (too short or ambiguous)";
	}
	return r;
}

}  // namespace wb
