#include "phase_average.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "windborne/errors.h"

namespace wb {

namespace {

const double kPi = 3.14159265358979323846;

// x - 2 pi k into (-pi, pi]
double wrapPi(double x)
{
	x = std::remainder(x, 2 * kPi);
	return x <= -kPi ? x + 2 * kPi : x;
}

// a crossing of the level k pi by alpha_u between rows i and i + 1
struct Crossing {
	long level = 0;
	double t = 0;
	std::size_t pair = 0;
	int sense = 0;
};

// the time at which alpha_u = k pi between (t0, a0) and (t1, a1)
double crossingTime(double t0, double a0, double t1, double a1, long k)
{
	const double level = static_cast<double>(k) * kPi;
	return a1 == a0 ? t1 : t0 + (level - a0) / (a1 - a0) * (t1 - t0);
}

// the last crossing of level k at a time before `before`, scanning the pairs from `fromPair` down
bool lastCrossingBefore(const std::vector<double>& t, const std::vector<double>& a, long k, double before,
                        std::size_t fromPair, Crossing& out)
{
	const double level = static_cast<double>(k) * kPi;
	for (std::size_t p = fromPair + 1; p-- > 0;) {
		const double lo = std::min(a[p], a[p + 1]), hi = std::max(a[p], a[p + 1]);
		if (!(lo < level && level <= hi)) continue;
		const double tc = crossingTime(t[p], a[p], t[p + 1], a[p + 1], k);
		if (!(tc < before)) continue;
		out.level = k;
		out.t = tc;
		out.pair = p;
		out.sense = a[p + 1] > a[p] ? 1 : -1;
		return true;
	}
	return false;
}

}  // namespace

double chordAngle(const btQuaternion& q)
{
	const double qw = q.w(), qx = q.x(), qy = q.y(), qz = q.z();
	const double cx = 1 - 2 * (qy * qy + qz * qz), cy = 2 * (qx * qy + qw * qz);
	return std::atan2(cy, cx);
}

RowCoefficients rowCoefficients(const FlightRow& r, const FlightConfig& c)
{
	RowCoefficients out;
	const double Wx = c.wind - r.v_WP.x(), Wy = -r.v_WP.y(), Wz = -r.v_WP.z();
	out.V = std::max(std::sqrt(Wx * Wx + Wy * Wy + Wz * Wz), 1e-6);
	const double wx = Wx / out.V, wy = Wy / out.V, wz = Wz / out.V;
	const double A = c.geometry.length * c.geometry.width, L = c.geometry.length;
	const double qA = 0.5 * c.air_density * out.V * out.V * A;
	// drag along w, lift along e_z x w = (-w_y, w_x, 0), moment about +Z (docs/models/static-coefficients.md)
	out.C_D = (r.F_W.x() * wx + r.F_W.y() * wy + r.F_W.z() * wz) / qA;
	out.C_L = (-r.F_W.x() * wy + r.F_W.y() * wx) / qA;
	out.C_M = r.M_W.z() / (qA * L);
	out.beta = std::atan2(Wy, Wx);
	out.theta = chordAngle(r.q_WP);
	double a = std::fmod(wrapPi(out.beta - out.theta), kPi);
	if (a < 0) a += kPi;
	out.alpha_deg = std::min(a * 180.0 / kPi, std::nextafter(180.0, 0.0));
	return out;
}

PhaseAverage phaseAverage(const std::vector<const FlightRow*>& allRows, const FlightConfig& c, int bins, int cycles)
{
	if (bins < 1) throw InputError("phase average: bins = " + std::to_string(bins) + " is out of range: must be >= 1");
	if (cycles < 1) throw InputError("phase average: cycles = " + std::to_string(cycles) + " is out of range: must be >= 1");
	PhaseAverage pa;
	pa.bins = bins;
	pa.cyclesWanted = cycles;
	const double nan = std::numeric_limits<double>::quiet_NaN();
	const double h = 180.0 / bins;
	for (int k = 0; k < bins; ++k) pa.centre_deg.push_back((k + 0.5) * h);
	pa.weight.assign(std::size_t(bins), 0.0);
	pa.C_D.assign(std::size_t(bins), nan);
	pa.C_L = pa.C_D;
	pa.C_M = pa.C_D;

	std::vector<const FlightRow*> rows;
	for (const FlightRow* r : allRows)
		if (r->t >= 0) rows.push_back(r);
	if (rows.size() < 2) {
		pa.reason = "fewer than two rows after the release";
		return pa;
	}
	// coefficients and the unwrapped alpha_u = beta_u - theta_u
	std::vector<RowCoefficients> co;
	std::vector<double> t, au;
	double betaU = 0, thetaU = 0;
	for (std::size_t i = 0; i < rows.size(); ++i) {
		co.push_back(rowCoefficients(*rows[i], c));
		if (i == 0) {
			betaU = co[0].beta;
			thetaU = co[0].theta;
		} else {
			betaU += wrapPi(co[i].beta - co[i - 1].beta);
			thetaU += wrapPi(co[i].theta - co[i - 1].theta);
		}
		t.push_back(rows[i]->t);
		au.push_back(betaU - thetaU);
	}

	// the last crossing of a multiple of pi before the impact ends the last complete cycle
	const std::size_t lastPair = rows.size() - 2;
	Crossing end;
	bool found = false;
	for (std::size_t p = lastPair + 1; p-- > 0 && !found;) {
		const double a0 = au[p], a1 = au[p + 1];
		const long f0 = static_cast<long>(std::floor(a0 / kPi)), f1 = static_cast<long>(std::floor(a1 / kPi));
		if (f0 == f1) continue;
		// increasing: the highest level crossed is the last; decreasing: the lowest
		const long k = a1 > a0 ? f1 : f1 + 1;
		found = lastCrossingBefore(t, au, k, std::numeric_limits<double>::infinity(), p, end);
	}
	if (!found) {
		pa.reason = "no half turn relative to the wind after the release";
		return pa;
	}
	// walk back cycle by cycle: the level before is (L - s) pi, crossed last before this boundary
	std::vector<Crossing> bounds{end};
	const int s = end.sense;
	while (static_cast<int>(bounds.size()) <= cycles) {
		Crossing prev;
		const Crossing& b = bounds.back();
		if (!lastCrossingBefore(t, au, b.level - s, b.t, b.pair, prev)) break;
		bounds.push_back(prev);
	}
	pa.cyclesFound = static_cast<int>(bounds.size()) - 1;
	pa.sense = s;
	if (pa.cyclesFound < cycles) {
		pa.reason = std::to_string(pa.cyclesFound) + " complete half-turn cycle" + (pa.cyclesFound == 1 ? "" : "s") +
		            " before the impact, " + std::to_string(cycles) + " needed";
		return pa;
	}
	pa.autorotates = true;
	pa.tStart = bounds.back().t;
	pa.tEnd = bounds.front().t;

	// time-weighted bins: row i's load acts over [t_i, t_(i+1)]
	std::vector<double> sD(std::size_t(bins), 0.0), sL = sD, sM = sD;
	double wSum = 0, mD = 0, mL = 0, mM = 0;
	for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
		const double w = std::min(t[i + 1], pa.tEnd) - std::max(t[i], pa.tStart);
		if (!(w > 0)) continue;
		const std::size_t k = std::min(static_cast<std::size_t>(co[i].alpha_deg / h), std::size_t(bins - 1));
		pa.weight[k] += w;
		sD[k] += w * co[i].C_D;
		sL[k] += w * co[i].C_L;
		sM[k] += w * co[i].C_M;
		wSum += w;
		mD += w * co[i].C_D;
		mL += w * co[i].C_L;
		mM += w * co[i].C_M;
	}
	for (std::size_t k = 0; k < std::size_t(bins); ++k)
		if (pa.weight[k] > 0) {
			pa.C_D[k] = sD[k] / pa.weight[k];
			pa.C_L[k] = sL[k] / pa.weight[k];
			pa.C_M[k] = sM[k] / pa.weight[k];
		}
	if (wSum > 0) {
		pa.meanC_D = mD / wSum;
		pa.meanC_L = mL / wSum;
		pa.meanC_M = mM / wSum;
	}
	return pa;
}

}  // namespace wb
