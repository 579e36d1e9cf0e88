#include "ensemble_outputs.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "cli.h"
#include "flight_options.h"
#include "plot.h"
#include "windborne/errors.h"

namespace wb {

namespace {

const Rgb kBlue{31, 90, 180}, kGrey{110, 110, 110};

std::vector<double> landedValues(const std::vector<EnsembleOutcome>& flights, double EnsembleOutcome::*field)
{
	std::vector<double> v;
	for (const EnsembleOutcome& o : flights)
		if (o.landed) v.push_back(o.*field);
	std::sort(v.begin(), v.end());
	return v;
}

Json statistics(const std::vector<double>& sorted)
{
	Json j = Json::object();
	const std::size_t n = sorted.size();
	j.set("n", Json(static_cast<long>(n)));
	if (n == 0) return j;
	double s = 0;
	for (double x : sorted) s += x;
	const double mean = s / double(n);
	double ss = 0;
	for (double x : sorted) ss += (x - mean) * (x - mean);
	j.set("mean", mean);
	j.set("sd", n > 1 ? std::sqrt(ss / double(n - 1)) : 0.0);
	j.set("min", sorted.front());
	for (const auto& q : {std::make_pair("q05", 0.05), std::make_pair("q25", 0.25), std::make_pair("q50", 0.5),
	                      std::make_pair("q75", 0.75), std::make_pair("q95", 0.95), std::make_pair("q99", 0.99)})
		j.set(q.first, quantile(sorted, q.second));
	j.set("max", sorted.back());
	return j;
}

std::vector<double> exceedanceDistances(const std::vector<EnsembleOutcome>& flights, const EnsembleOutputOptions& opt)
{
	if (!opt.distances.empty()) return opt.distances;
	const std::vector<double> d = landedValues(flights, &EnsembleOutcome::distance);
	// 0, the median and the 90 % quantile, rounded down to a whole metre
	std::vector<double> v{0.0};
	for (double p : {0.5, 0.9}) {
		const double q = std::floor(quantile(d, p));
		if (q > v.back()) v.push_back(q);
	}
	return v;
}

// a colour ramp from pale yellow (t = 0) over orange to dark red (t = 1)
Rgb heat(double t)
{
	t = std::min(1.0, std::max(0.0, t));
	const double r = 255 - 95 * t * t, g = 245 - 225 * t, b = 200 - 190 * std::sqrt(t);
	return {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
}

Plot histogram(const std::vector<double>& sorted, const std::string& title, const std::string& xLabel, Rgb color)
{
	Plot p;
	p.title = title;
	p.xLabel = xLabel;
	p.yLabel = "flights per bin";
	p.yMin = 0;
	p.legend = LegendCorner::TopRight;
	if (sorted.empty()) return p;
	const int bins = std::max(10, std::min(60, int(std::sqrt(double(sorted.size())))));
	double lo = sorted.front(), hi = sorted.back();
	if (hi <= lo) hi = lo + 1;
	std::vector<double> count(std::size_t(bins), 0.0);
	for (double x : sorted) count[std::size_t(std::min(bins - 1, int((x - lo) / (hi - lo) * bins)))] += 1;
	// the outline of the bars
	std::vector<double> x{lo}, y{0};
	for (int b = 0; b < bins; ++b) {
		const double a = lo + (hi - lo) * b / bins, c = lo + (hi - lo) * (b + 1) / bins;
		x.insert(x.end(), {a, c});
		y.insert(y.end(), {count[std::size_t(b)], count[std::size_t(b)]});
	}
	x.push_back(hi);
	y.push_back(0);
	char label[120];
	std::snprintf(label, sizeof label, "%zu landed flights, median %.4g", sorted.size(), quantile(sorted, 0.5));
	p.series.push_back({x, y, color, 2, false, label, {}});
	return p;
}

}  // namespace

double quantile(const std::vector<double>& sorted, double p)
{
	if (sorted.empty()) return 0;
	const double h = (double(sorted.size()) - 1) * p;
	const std::size_t k = std::size_t(std::floor(h));
	if (k + 1 >= sorted.size()) return sorted.back();
	return sorted[k] + (h - double(k)) * (sorted[k + 1] - sorted[k]);
}

ImpactGrid impactGrid(const std::vector<EnsembleOutcome>& flights, const EnsembleOutputOptions& opt)
{
	ImpactGrid g;
	g.cell = opt.cell;
	long x0 = 0, x1 = -1, z0 = 0, z1 = -1;
	bool any = false;
	for (const EnsembleOutcome& o : flights) {
		if (!o.landed) continue;
		const long ix = long(std::floor(o.x / opt.cell)), iz = long(std::floor(o.z / opt.cell));
		if (!any) {
			x0 = x1 = ix;
			z0 = z1 = iz;
			any = true;
		}
		x0 = std::min(x0, ix);
		x1 = std::max(x1, ix);
		z0 = std::min(z0, iz);
		z1 = std::max(z1, iz);
	}
	if (!any) return g;
	g.ix0 = x0;
	g.iz0 = z0;
	g.nx = x1 - x0 + 1;
	g.nz = z1 - z0 + 1;
	if (double(g.nx) * double(g.nz) > 4e6)
		throw InputError("--cell = " + formatNumber(opt.cell) + " m is out of range: the landings span " + std::to_string(g.nx) + " x " +
		                 std::to_string(g.nz) + " cells, more than 4e6; use a larger cell");
	g.landings.assign(std::size_t(g.nx * g.nz), 0);
	g.above.assign(std::size_t(g.nx * g.nz), 0);
	for (const EnsembleOutcome& o : flights) {
		if (!o.landed) continue;
		const std::size_t k = std::size_t((long(std::floor(o.x / opt.cell)) - x0) + g.nx * (long(std::floor(o.z / opt.cell)) - z0));
		++g.landings[k];
		if (o.kinetic_energy > opt.energy_threshold) ++g.above[k];
	}
	return g;
}

std::string impactGridCsv(const ImpactGrid& g, long flights)
{
	std::string s = "x_min,x_max,z_min,z_max,landings,landings_per_m2,landings_above,landings_above_per_m2,probability_per_m2,"
	                "probability_above_per_m2\n";
	const double area = g.cell * g.cell;
	for (long iz = 0; iz < g.nz; ++iz)
		for (long ix = 0; ix < g.nx; ++ix) {
			const long n = g.landings[std::size_t(ix + g.nx * iz)], a = g.above[std::size_t(ix + g.nx * iz)];
			s += formatNumber(double(g.ix0 + ix) * g.cell) + "," + formatNumber(double(g.ix0 + ix + 1) * g.cell) + "," +
			     formatNumber(double(g.iz0 + iz) * g.cell) + "," + formatNumber(double(g.iz0 + iz + 1) * g.cell) + "," +
			     std::to_string(n) + "," + formatNumber(double(n) / area) + "," + std::to_string(a) + "," +
			     formatNumber(double(a) / area) + "," + formatNumber(double(n) / area / double(flights)) + "," +
			     formatNumber(double(a) / area / double(flights)) + "\n";
		}
	return s;
}

Json ensembleSummary(const EnsembleConfig& e, const std::vector<EnsembleOutcome>& flights, const EnsembleOutputOptions& opt,
                     const ImpactGrid& grid)
{
	Json j = Json::object();
	long landed = 0;
	std::map<std::string, long> modes;
	for (const EnsembleOutcome& o : flights) {
		landed += o.landed ? 1 : 0;
		++modes[o.flight_mode];
	}
	j.set("flights", Json(long(flights.size())));
	j.set("landed", Json(landed));
	j.set("not_landed", Json(long(flights.size()) - landed));
	Json m = Json::object();
	for (const auto& kv : modes) m.set(kv.first, Json(kv.second));
	j.set("flight_modes", m);
	j.set("seed", Json(static_cast<unsigned long long>(e.seed)));
	j.set("fingerprint", Json(e.fingerprint()));
	Json given = Json::object();
	for (const EnsembleVariable& v : e.inputs) given.set(v.key, Json(v.dist.describe()));
	j.set("config", given);
	j.set("inputs", fixedFlightInputs(e));
	Json st = Json::object();
	for (const auto& f : {std::make_pair("flight_time", &EnsembleOutcome::flight_time), std::make_pair("distance", &EnsembleOutcome::distance),
	                      std::make_pair("x", &EnsembleOutcome::x), std::make_pair("z", &EnsembleOutcome::z),
	                      std::make_pair("impact_speed", &EnsembleOutcome::speed),
	                      std::make_pair("kinetic_energy", &EnsembleOutcome::kinetic_energy),
	                      std::make_pair("momentum", &EnsembleOutcome::momentum)})
		st.set(f.first, statistics(landedValues(flights, f.second)));
	j.set("statistics", st);

	// P_d(e) at 41 energies from 0 to the largest impact energy
	const std::vector<double> ke = landedValues(flights, &EnsembleOutcome::kinetic_energy);
	const double eMax = ke.empty() ? 1.0 : std::max(ke.back(), 1e-9);
	Json ex = Json::array();
	for (double d : exceedanceDistances(flights, opt)) {
		std::vector<double> beyond;
		for (const EnsembleOutcome& o : flights)
			if (o.landed && o.distance >= d) beyond.push_back(o.kinetic_energy);
		std::sort(beyond.begin(), beyond.end());
		Json c = Json::object(), es = Json::array(), ps = Json::array();
		c.set("distance", d);
		for (int k = 0; k <= 40; ++k) {
			const double en = eMax * k / 40.0;
			const long above = long(beyond.end() - std::upper_bound(beyond.begin(), beyond.end(), en));
			es.push(Json(en));
			ps.push(Json(flights.empty() ? 0.0 : double(above) / double(flights.size())));
		}
		c.set("energy", es);
		c.set("probability", ps);
		ex.push(c);
	}
	j.set("exceedance", ex);

	Json g = Json::object();
	g.set("cell", grid.cell);
	g.set("energy_threshold", opt.energy_threshold);
	g.set("cells_x", Json(grid.nx));
	g.set("cells_z", Json(grid.nz));
	long peak = 0, peakAbove = 0, above = 0;
	for (std::size_t k = 0; k < grid.landings.size(); ++k) {
		peak = std::max(peak, grid.landings[k]);
		peakAbove = std::max(peakAbove, grid.above[k]);
		above += grid.above[k];
	}
	g.set("landings_above", Json(above));
	g.set("peak_landings_per_m2", double(peak) / (grid.cell * grid.cell));
	g.set("peak_landings_above_per_m2", double(peakAbove) / (grid.cell * grid.cell));
	j.set("impact_density", g);
	return j;
}

std::string flightsCsv(const EnsembleConfig& e, const std::vector<EnsembleOutcome>& flights)
{
	std::vector<const EnsembleOutcome*> sorted;
	for (const EnsembleOutcome& o : flights) sorted.push_back(&o);
	std::sort(sorted.begin(), sorted.end(), [](const EnsembleOutcome* a, const EnsembleOutcome* b) { return a->index < b->index; });
	std::string s = outcomeHeader(e) + "\n";
	for (const EnsembleOutcome* o : sorted) s += outcomeRow(*o) + "\n";
	return s;
}

Canvas footprintPicture(const std::vector<EnsembleOutcome>& flights)
{
	Canvas cv(1000, 800);
	// five classes of impact energy, by its quintiles
	const std::vector<double> ke = landedValues(flights, &EnsembleOutcome::kinetic_energy);
	std::vector<double> edges;
	for (int k = 0; k <= 5; ++k) edges.push_back(quantile(ke, k / 5.0));
	const std::vector<Rgb> colors = palette(5);
	Plot p;
	p.title = "landing footprint (plan view of the ground)";
	p.xLabel = "x (along-wind) [m]";
	p.yLabel = "z (crosswind) [m]";
	p.legend = LegendCorner::TopLeft;
	for (int c = 0; c < 5; ++c) {
		PlotSeries s;
		s.color = colors[std::size_t(c)];
		s.thickness = 0;
		s.marker = Marker::FilledCircle;
		s.markerSize = 2;
		char label[96];
		std::snprintf(label, sizeof label, "KE in [%.3g, %.3g] J", edges[std::size_t(c)], edges[std::size_t(c) + 1]);
		s.label = label;
		for (const EnsembleOutcome& o : flights) {
			if (!o.landed) continue;
			const int cls = std::min(4, int(std::upper_bound(edges.begin() + 1, edges.end() - 1, o.kinetic_energy) - (edges.begin() + 1)));
			if (cls != c) continue;
			s.x.push_back(o.x);
			s.y.push_back(o.z);
		}
		p.series.push_back(s);
	}
	drawPlot(cv, 0, 0, cv.width(), cv.height(), p);
	return cv;
}

Canvas distributionsPicture(const std::vector<EnsembleOutcome>& flights)
{
	Canvas cv(1400, 560);
	drawPlot(cv, 0, 0, 700, 560,
	         histogram(landedValues(flights, &EnsembleOutcome::distance), "landing distance from the release", "distance [m]", kBlue));
	drawPlot(cv, 700, 0, 700, 560,
	         histogram(landedValues(flights, &EnsembleOutcome::kinetic_energy), "impact kinetic energy", "KE [J]", Rgb{200, 40, 40}));
	return cv;
}

Canvas exceedancePicture(const std::vector<EnsembleOutcome>& flights, const Json& summary)
{
	Canvas cv(1000, 700);
	Plot p;
	char title[160];
	std::snprintf(title, sizeof title, "exceedance of the impact energy, %zu flights", flights.size());
	p.title = title;
	p.xLabel = "impact kinetic energy e [J]";
	p.yLabel = "P(distance >= d and KE > e)";
	p.yMin = 0;
	p.yMax = 1;
	p.xMin = 0;
	p.legend = LegendCorner::TopRight;
	const Json& ex = summary["exceedance"];
	const std::vector<Rgb> colors = palette(int(std::max<std::size_t>(ex.size(), 2)));
	for (std::size_t c = 0; c < ex.size(); ++c) {
		PlotSeries s;
		s.color = colors[c];
		s.thickness = 2;
		for (std::size_t k = 0; k < ex[c]["energy"].size(); ++k) {
			s.x.push_back(ex[c]["energy"][k].asNumber());
			s.y.push_back(ex[c]["probability"][k].asNumber());
		}
		s.label = "d = " + formatNumber(ex[c]["distance"].asNumber()) + " m";
		p.series.push_back(s);
	}
	drawPlot(cv, 0, 0, cv.width(), cv.height(), p);
	return cv;
}

Canvas impactDensityPicture(const ImpactGrid& g, const EnsembleOutputOptions& opt)
{
	Canvas cv(1400, 640);
	const double area = g.cell * g.cell;
	for (int panel = 0; panel < 2; ++panel) {
		const std::vector<long>& n = panel == 0 ? g.landings : g.above;
		long peak = 0;
		for (long v : n) peak = std::max(peak, v);
		Plot p;
		p.title = panel == 0 ? "landings per m^2" : "landings per m^2 with KE > " + formatNumber(opt.energy_threshold) + " J";
		p.xLabel = "x (along-wind) [m]";
		p.yLabel = "z (crosswind) [m]";
		p.legend = LegendCorner::TopLeft;
		p.grid = false;
		if (g.nx > 0) {
			p.xMin = double(g.ix0) * g.cell;
			p.xMax = double(g.ix0 + g.nx) * g.cell;
			p.yMin = double(g.iz0) * g.cell;
			p.yMax = double(g.iz0 + g.nz) * g.cell;
			p.image.x0 = p.xMin;
			p.image.x1 = p.xMax;
			p.image.y0 = p.yMin;
			p.image.y1 = p.yMax;
			p.image.nx = int(g.nx);
			p.image.ny = int(g.nz);
			for (long v : n) p.image.cells.push_back(v == 0 ? Rgb{255, 255, 255} : heat(peak > 0 ? double(v) / double(peak) : 0.0));
		}
		// the colour scale as legend entries
		for (double t : {0.2, 0.5, 1.0}) {
			PlotSeries s;
			s.color = heat(t);
			s.thickness = 0;
			s.marker = Marker::FilledSquare;
			s.markerSize = 6;
			s.label = formatNumber(std::round(t * double(peak) / area * 1e4) / 1e4) + " per m^2";
			p.series.push_back(s);
		}
		PlotSeries none;
		none.color = kGrey;
		none.thickness = 0;
		none.marker = Marker::Square;
		none.markerSize = 6;
		none.label = "white: none (cell " + formatNumber(g.cell) + " m)";
		p.series.push_back(none);
		drawPlot(cv, panel * 700, 0, 700, 640, p);
	}
	return cv;
}

}  // namespace wb
