#include "windborne/coefficients.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "windborne/errors.h"
#include "static_load3d.h"

namespace wb {
namespace {

constexpr double kPi = 3.14159265358979323846;
const char* const kEstimateSource = "ESTIMATE (docs/models/static-coefficients.md defaults)";

// the integrand of Cbar_Ds / C_N90 over a quarter turn: C_N(a)/C_N90 * sin a
double quarterDrag(double a)
{
	const double s = std::sin(a);
	return normalForceCoefficientAbsSin(s, 1.0) * s;
}

// (2/pi) int_0^{pi/2} C_N(a)/C_N90 sin a da by composite Simpson (smooth integrand)
double meanStaticDragPerCn90()
{
	const int n = 4096;
	const double h = 0.5 * kPi / n;
	double sum = quarterDrag(0.0) + quarterDrag(0.5 * kPi);
	for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * quarterDrag(i * h);
	return (2.0 / kPi) * sum * h / 3.0;
}

std::string trim(const std::string& s)
{
	const auto b = s.find_first_not_of(" \t\r\n");
	if (b == std::string::npos) return "";
	const auto e = s.find_last_not_of(" \t\r\n");
	return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsv(const std::string& line)
{
	std::vector<std::string> out;
	std::string cell;
	std::istringstream in(line);
	while (std::getline(in, cell, ',')) out.push_back(trim(cell));
	if (!line.empty() && line.back() == ',') out.push_back("");
	return out;
}

[[noreturn]] void tableError(const std::string& source, int line, const std::string& what)
{
	std::ostringstream m;
	m << "coefficient_file = \"" << source << "\"";
	if (line > 0) m << ", line " << line;
	if (line < 0) m << ", row " << -line;
	m << ": " << what;
	throw InputError(m.str());
}

std::string fmt(double v)
{
	std::ostringstream s;
	s.precision(10);
	s << v;
	return s.str();
}

// checks one row; line < 0 means row -line of an in-memory table
void checkRow(const std::string& source, int line, const RotatingRow& r, const RotatingRow* prev)
{
	const double vals[7] = {r.omega_star, r.v.cd_mean, r.v.cl_mean, r.v.cm_mean, r.v.cd_rms, r.v.cl_rms, r.v.cm_rms};
	const char* names[7] = {"omega_star", "CD_mean", "CL_mean", "CM_mean", "CD_rms", "CL_rms", "CM_rms"};
	for (int k = 0; k < 7; ++k)
		if (!std::isfinite(vals[k])) tableError(source, line, std::string(names[k]) + " = " + fmt(vals[k]) + " is not a finite number");
	if (r.omega_star < 0) tableError(source, line, "omega_star = " + fmt(r.omega_star) + " is out of range: must be >= 0");
	for (int k = 4; k < 7; ++k)
		if (vals[k] < 0) tableError(source, line, std::string(names[k]) + " = " + fmt(vals[k]) + " is out of range: must be >= 0");
	if (prev && !(r.omega_star > prev->omega_star))
		tableError(source, line, "omega_star = " + fmt(r.omega_star) + " is not strictly increasing (previous row has " + fmt(prev->omega_star) + ")");
}

}  // namespace

double wrapAngle(double a)
{
	if (!std::isfinite(a)) return std::numeric_limits<double>::quiet_NaN();
	double r = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
	if (r <= -kPi) r += 2.0 * kPi;
	if (r > kPi) r -= 2.0 * kPi;
	return r;
}

double normalForceCoefficient(double alpha, double cn90)
{
	return normalForceCoefficientAbsSin(std::fabs(std::sin(alpha)), cn90);
}

double centreOfPressureRatio(double alpha)
{
	return centreOfPressureRatioAbs(std::fabs(std::sin(alpha)), std::fabs(std::cos(alpha)));
}

PlateCoefficients staticCoefficients(double alpha, double cn90)
{
	const double a = wrapAngle(alpha);
	return staticCoefficientsSinCos(std::sin(a), std::cos(a), cn90);
}

PlateCoefficients staticCoefficientsSinCos(double sinA, double cosA, double cn90)
{
	// static projections: C_Ds = C_N |sin a|, C_Ls = C_N cos a sgn(sin a), C_Ms = -C_N (e/L) sgn(sin 2a)
	const double as = std::fabs(sinA), ac = std::fabs(cosA);
	const double cn = normalForceCoefficientAbsSin(as, cn90);
	PlateCoefficients c;
	c.cd = cn * as;
	c.cl = cn * cosA * sgn(sinA);
	// |cos a| <= 1e-12 is broadside: no centre-of-pressure offset (the same tie rule as the vector
	// form, so 2D and 3D models agree where rounding decides the sign)
	const double sc = (ac > kBroadsideCos) ? sgn(cosA) : 0.0;
	c.cm = -cn * centreOfPressureRatioAbs(as, ac) * sgn(sinA) * sc;
	return c;
}

double meanStaticDrag(double cn90)
{
	static const double perCn90 = meanStaticDragPerCn90();
	return cn90 * perCn90;
}

double planformChord(const PlateGeometry& g, double ux, double uz)
{
	// the line through the centroid leaves the rectangle through the nearer pair of edges
	const double ax = std::fabs(ux), az = std::fabs(uz);
	const double norm = std::sqrt(ax * ax + az * az);
	if (ax * g.width >= az * g.length) return g.length * norm / ax;
	return g.width * norm / az;
}

StaticPlateLoad staticPlateLoad(const btVector3& Wv_W, const btMatrix3x3& R_WP, const PlateGeometry& g,
                                double rho, double cn90)
{
	StaticPlateLoad out;
	const double V = Wv_W.length();
	if (V < kMinRelativeSpeed) return out;  // no direction: zero load (NaN passes through)
	detail::StaticLoad3d st;
	detail::staticLoad3d(Wv_W, V, R_WP, g, 0.5 * rho * V * V * g.area(), cn90, st);
	out.F_W = st.F_W;
	out.M_W = st.M_W;
	out.r_cp_W = st.r_cp_W;
	out.sinA = st.sinA;
	out.cosA = st.cosA;
	return out;
}

RotatingCoefficients::RotatingCoefficients() : m_source(kEstimateSource) {}

RotatingCoefficients RotatingCoefficients::fromRows(std::vector<RotatingRow> rows, const std::string& source)
{
	if (rows.empty()) tableError(source, 0, "the table has no data rows (need at least one)");
	for (std::size_t i = 0; i < rows.size(); ++i)
		checkRow(source, -int(i + 1), rows[i], i ? &rows[i - 1] : nullptr);
	RotatingCoefficients c;
	c.m_rows = std::move(rows);
	c.m_source = source;
	return c;
}

RotatingCoefficients RotatingCoefficients::fromCsv(const std::string& path)
{
	std::ifstream in(path);
	if (!in) tableError(path, 0, "cannot open the file for reading");
	const char* names[7] = {"omega_star", "CD_mean", "CL_mean", "CM_mean", "CD_rms", "CL_rms", "CM_rms"};
	int col[7] = {-1, -1, -1, -1, -1, -1, -1};
	std::size_t nCols = 0;
	bool haveHeader = false;
	std::vector<RotatingRow> rows;
	std::string raw;
	int lineNo = 0;
	while (std::getline(in, raw))
	{
		++lineNo;
		const std::string line = trim(raw);
		if (line.empty() || line[0] == '#') continue;
		const std::vector<std::string> cells = splitCsv(line);
		if (!haveHeader)
		{
			// header: map the required columns by name
			for (std::size_t j = 0; j < cells.size(); ++j)
				for (int k = 0; k < 7; ++k)
					if (cells[j] == names[k])
					{
						if (col[k] >= 0) tableError(path, lineNo, "column " + std::string(names[k]) + " appears twice in the header");
						col[k] = int(j);
					}
			for (int k = 0; k < 7; ++k)
				if (col[k] < 0)
					tableError(path, lineNo, "missing column " + std::string(names[k]) +
					           " in the header (need omega_star, CD_mean, CL_mean, CM_mean, CD_rms, CL_rms, CM_rms)");
			nCols = cells.size();
			haveHeader = true;
			continue;
		}
		if (cells.size() != nCols)
			tableError(path, lineNo, "has " + std::to_string(cells.size()) + " fields, the header has " + std::to_string(nCols));
		double v[7];
		for (int k = 0; k < 7; ++k)
		{
			const std::string& s = cells[std::size_t(col[k])];
			char* end = nullptr;
			errno = 0;
			v[k] = s.empty() ? 0.0 : std::strtod(s.c_str(), &end);
			if (s.empty() || end != s.c_str() + s.size())
				tableError(path, lineNo, std::string(names[k]) + " = \"" + s + "\" is not a number");
		}
		RotatingRow r;
		r.omega_star = v[0];
		r.v.cd_mean = v[1];
		r.v.cl_mean = v[2];
		r.v.cm_mean = v[3];
		r.v.cd_rms = v[4];
		r.v.cl_rms = v[5];
		r.v.cm_rms = v[6];
		checkRow(path, lineNo, r, rows.empty() ? nullptr : &rows.back());
		rows.push_back(r);
	}
	if (in.bad()) tableError(path, lineNo, "read error");
	if (!haveHeader) tableError(path, 0, "the file is empty (a header line is required)");
	if (rows.empty()) tableError(path, lineNo, "the table has no data rows (need at least one)");
	RotatingCoefficients c;
	c.m_rows = std::move(rows);
	c.m_source = path;
	return c;
}

RotatingValues RotatingCoefficients::at(double omegaStar) const
{
	const double w = std::fabs(omegaStar);
	if (m_rows.empty())
	{
		// ESTIMATE fits: the means, then Crms^2 = Cbar^2 + the constant variance
		RotatingValues r = meansAt(omegaStar);
		r.cd_rms = std::sqrt(r.cd_mean * r.cd_mean + 0.41 * 0.41);
		r.cl_rms = std::sqrt(r.cl_mean * r.cl_mean + 0.49 * 0.49);
		r.cm_rms = std::sqrt(r.cm_mean * r.cm_mean + 0.0625 * 0.0625);
		return r;
	}
	// a NaN rate stays NaN (never a silent end value)
	if (std::isnan(w))
	{
		const double nan = std::numeric_limits<double>::quiet_NaN();
		RotatingValues r;
		r.cd_mean = r.cl_mean = r.cm_mean = r.cd_rms = r.cl_rms = r.cm_rms = nan;
		return r;
	}
	// linear interpolation, constant beyond the ends
	if (!(w > m_rows.front().omega_star)) return m_rows.front().v;
	if (w >= m_rows.back().omega_star) return m_rows.back().v;
	const auto hi = std::upper_bound(m_rows.begin(), m_rows.end(), w,
	                                 [](double x, const RotatingRow& r) { return x < r.omega_star; });
	const RotatingRow& b = *hi;
	const RotatingRow& a = *(hi - 1);
	const double f = (w - a.omega_star) / (b.omega_star - a.omega_star);
	auto lerp = [f](double p, double q) { return p + f * (q - p); };
	RotatingValues r;
	r.cd_mean = lerp(a.v.cd_mean, b.v.cd_mean);
	r.cl_mean = lerp(a.v.cl_mean, b.v.cl_mean);
	r.cm_mean = lerp(a.v.cm_mean, b.v.cm_mean);
	r.cd_rms = lerp(a.v.cd_rms, b.v.cd_rms);
	r.cl_rms = lerp(a.v.cl_rms, b.v.cl_rms);
	r.cm_rms = lerp(a.v.cm_rms, b.v.cm_rms);
	return r;
}

RotatingValues RotatingCoefficients::meansAt(double omegaStar) const
{
	if (!m_rows.empty()) return at(omegaStar);
	// ESTIMATE means only
	const double w = std::fabs(omegaStar), wm = w / 0.75;
	RotatingValues r;
	r.cd_mean = 0.63 + 0.60 * (1.0 - std::exp(-w / 0.6));
	r.cl_mean = 0.90 * (1.0 - std::exp(-w / 0.4));
	r.cm_mean = 0.04 * (1.0 - wm * wm);
	return r;
}

RotatingSinusoid RotatingCoefficients::sinusoidAt(double omegaStar) const
{
	RotatingSinusoid out;
	if (m_rows.empty())
	{
		// ESTIMATE: Crms^2 - Cbar^2 is the constant variance of the ESTIMATE fits
		const RotatingValues m = meansAt(omegaStar);
		out.cd_mean = m.cd_mean;
		out.cl_mean = m.cl_mean;
		out.cm_mean = m.cm_mean;
		out.cd_amp = 1.4142135623730951 * 0.41;
		out.cl_amp = 1.4142135623730951 * 0.49;
		out.cm_amp = 1.4142135623730951 * 0.0625;
		return out;
	}
	const RotatingValues r = at(omegaStar);
	out.cd_mean = r.cd_mean;
	out.cl_mean = r.cl_mean;
	out.cm_mean = r.cm_mean;
	out.cd_amp = amplitude(r.cd_rms, r.cd_mean);
	out.cl_amp = amplitude(r.cl_rms, r.cl_mean);
	out.cm_amp = amplitude(r.cm_rms, r.cm_mean);
	return out;
}

double RotatingCoefficients::amplitude(double rms, double mean)
{
	return std::sqrt(std::max(0.0, 2.0 * (rms * rms - mean * mean)));
}

}  // namespace wb
