#include "fig5_plot.h"

#include <algorithm>
#include <cmath>

#include "windborne/errors.h"

namespace wb {

namespace {

const Rgb kOrange{230, 120, 0}, kBlack{0, 0, 0}, kGreen{0, 130, 60};

}  // namespace

Fig5Plot::Fig5Plot()
{
	a.title = "(a) Kx* against Kt*";
	a.xLabel = "Kt* = K g t / U";
	a.yLabel = "Kx* = K g x / U^2";
	a.legend = LegendCorner::TopLeft;
	b.title = "(b) u/U against Kx*";
	b.xLabel = "Kx* = K g x / U^2";
	b.yLabel = "u / U";
	b.legend = LegendCorner::BottomRight;
}

void Fig5Plot::addFlight(const SweepFlight& f, Rgb colour, const std::string& labelA, const std::string& labelB)
{
	PlotSeries sa, sb;
	for (const FlightRow* row : flightRows(f)) {
		sa.x.push_back(ktStar(row->t, f.K(), f.config));
		sa.y.push_back(kxStar(row->x_WP.x(), f.K(), f.config));
		sb.x.push_back(sa.y.back());
		sb.y.push_back(row->v_WP.x() / f.wind());
	}
	if (!sa.x.empty()) m_ktMax = std::max(m_ktMax, sa.x.back());
	for (double v : sa.y) m_kxMax = std::max(m_kxMax, v);
	for (double v : sb.y) m_uMax = std::max(m_uMax, v + 0.05);
	sa.color = sb.color = colour;
	sa.label = labelA;
	sb.label = labelB;
	a.series.push_back(sa);
	b.series.push_back(sb);
}

void Fig5Plot::addNoteB(const std::string& label, Rgb colour)
{
	PlotSeries s;
	s.label = label;
	s.color = colour;
	s.thickness = 0;  // a legend line without a sample
	m_notesB.push_back(s);
}

Plot Fig5Plot::panelA() const
{
	const double ktMax = std::max(m_ktMax, 1.0);
	PlotSeries lin, eq24;
	for (int i = 0; i <= 300; ++i) {
		const double T = ktMax * i / 300.0;
		eq24.x.push_back(T);
		eq24.y.push_back(eq24KxStar(T));
		if (T <= 8.0) {
			lin.x.push_back(T);
			lin.y.push_back(linKxStar(T));
			lin.band.push_back(kLinSigmaKx);
		}
	}
	lin.color = kOrange;
	lin.thickness = 3;
	lin.label = "Lin et al. (2006) +- 0.134, Kt* <= 8";
	eq24.color = kBlack;
	eq24.thickness = 2;
	eq24.dashed = true;
	eq24.label = "seed Eq 24 (CFD fit)";
	// the fit under the flights for the band, the fit lines drawn again on top
	Plot p = a;
	p.series.insert(p.series.begin(), lin);
	PlotSeries linTop = lin;
	linTop.band.clear();
	linTop.label.clear();
	p.series.push_back(linTop);
	p.series.push_back(eq24);
	p.xMin = 0;
	p.xMax = ktMax;
	p.yMin = 0;
	return p;
}

Plot Fig5Plot::panelB() const
{
	const double kxMax = std::max(m_kxMax, 1.0);
	PlotSeries uf;
	for (int i = 0; i <= 300; ++i) {
		const double X = kxMax * i / 300.0;
		uf.x.push_back(X);
		uf.y.push_back(linUOverU(X));
		uf.band.push_back(kLinSigmaU);
	}
	uf.color = kGreen;
	uf.thickness = 3;
	uf.dashed = true;
	uf.label = "1 - exp(-sqrt(1.8 Kx*)) +- 0.0814";
	Plot p = b;
	p.series.insert(p.series.begin(), uf);
	p.series.insert(p.series.begin() + 1, m_notesB.begin(), m_notesB.end());
	PlotSeries ufTop = uf;
	ufTop.band.clear();
	ufTop.label.clear();
	p.series.push_back(ufTop);
	p.xMin = 0;
	p.xMax = kxMax;
	p.yMin = 0;
	p.yMax = m_uMax;
	return p;
}

void Fig5Plot::setColourBar(const std::string& title, std::vector<double> values, std::vector<Rgb> colours)
{
	if (values.size() < 2 || values.size() != colours.size())
		throw InputError("colour bar: " + std::to_string(values.size()) + " values for " + std::to_string(colours.size()) +
		                 " colours: must be the same count, at least 2");
	if (!std::is_sorted(values.begin(), values.end()) || !(values.back() > values.front()))
		throw InputError("colour bar: the values must be ascending");
	m_barTitle = title;
	m_barValues = std::move(values);
	m_barColours = std::move(colours);
}

void Fig5Plot::drawColourBar(Canvas& cv, int x, int y, int h) const
{
	// one band per colour, the lowest value at the bottom, each band centred on its value
	const Rgb ink{0, 0, 0};
	const int top = y + 50, bottom = y + h - 60, bx = x + 10, bw = 22;
	const double lo = m_barValues.front(), hi = m_barValues.back();
	auto rowOf = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
	cv.text(x + 4, y + 28, m_barTitle, ink);
	for (std::size_t i = 0; i < m_barValues.size(); ++i)
	{
		const double a = i == 0 ? m_barValues[0] : 0.5 * (m_barValues[i - 1] + m_barValues[i]);
		const double b = i + 1 == m_barValues.size() ? m_barValues[i] : 0.5 * (m_barValues[i] + m_barValues[i + 1]);
		cv.fillRect(bx, int(std::lround(rowOf(b))), bx + bw, int(std::lround(rowOf(a))), m_barColours[i]);
	}
	cv.line(bx, top, bx + bw, top, ink);
	cv.line(bx, bottom, bx + bw, bottom, ink);
	cv.line(bx, top, bx, bottom, ink);
	cv.line(bx + bw, top, bx + bw, bottom, ink);
	const std::vector<double> ticks = niceTicks(lo, hi, 7);
	const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : hi - lo;
	for (double t : ticks)
	{
		if (t < lo - 1e-9 || t > hi + 1e-9) continue;
		const int r = int(std::lround(rowOf(t)));
		cv.line(bx + bw, r, bx + bw + 5, r, ink);
		cv.text(bx + bw + 8, r - 4, tickLabel(t, step), ink);
	}
}

void Fig5Plot::draw(Canvas& cv, int x, int y, int w, int h) const
{
	const int barW = m_barValues.empty() ? 0 : 110;
	const int pw = w - barW;
	drawPlot(cv, x, y, pw / 2, h, panelA());
	drawPlot(cv, x + pw / 2, y, pw - pw / 2, h, panelB());
	if (barW) drawColourBar(cv, x + pw, y, h);
}

}  // namespace wb
