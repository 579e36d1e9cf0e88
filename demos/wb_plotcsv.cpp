// wb_plotcsv: line plot PNG from columns of CSV files, with the demos' canvas and plot helpers.
//
//   wb_plotcsv --version
//   wb_plotcsv --out FILE.png [--title T] [--xlabel X] [--ylabel Y] [--width 900] [--height 600]
//              [--xmin A] [--xmax B] [--ymin C] [--ymax D] [--legend tl|tr|bl|br|none]
//              --series CSV:XCOL:YCOL[:LABEL[:STYLE]]  (repeatable)
//
// CSV files have a header row of column names (comma separated) and numeric rows; lines starting
// with '#' are skipped. XCOL and YCOL are column names. STYLE: "line" (default), "thick",
// "dashed" or "points" (a "+" marker per point, drawn as short line segments; reference data). Colours follow the order of the series. Errors name the option and value
// (wb::InputError) and exit with 1. The PNG is written atomically.
#include "canvas.h"
#include "plot.h"
#include "provenance.h"
#include "windborne/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Table
{
	std::vector<std::string> names;
	std::vector<std::vector<double>> cols;
};

std::vector<std::string> split(const std::string& s, char sep)
{
	std::vector<std::string> out;
	std::string cur;
	std::istringstream in(s);
	while (std::getline(in, cur, sep))
		out.push_back(cur);
	if (!s.empty() && s.back() == sep)
		out.push_back("");
	return out;
}

std::string trim(const std::string& s)
{
	const auto a = s.find_first_not_of(" \t\r\n"), b = s.find_last_not_of(" \t\r\n");
	return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

double number(const std::string& option, const std::string& text)
{
	char* end = nullptr;
	const double v = std::strtod(text.c_str(), &end);
	if (text.empty() || *end != '\0')
		throw wb::InputError(option + " = '" + text + "' is not a number");
	return v;
}

Table readCsv(const std::string& path)
{
	std::ifstream f(path);
	if (!f)
		throw wb::InputError("--series file '" + path + "' cannot be read");
	Table t;
	std::string line;
	bool header = false;
	long row = 0;
	while (std::getline(f, line))
	{
		line = trim(line);
		if (line.empty() || line[0] == '#')
			continue;
		const auto cells = split(line, ',');
		if (!header)
		{
			for (const auto& c : cells)
				t.names.push_back(trim(c));
			t.cols.assign(t.names.size(), {});
			header = true;
			continue;
		}
		++row;
		if (cells.size() != t.names.size())
			throw wb::InputError(path + " row " + std::to_string(row) + " has " + std::to_string(cells.size())
				+ " cells, the header has " + std::to_string(t.names.size()));
		for (std::size_t c = 0; c < cells.size(); ++c)
		{
			const std::string v = trim(cells[c]);
			// empty, "nan" or "null" cells break the line
			if (v.empty() || v == "nan" || v == "null" || v == "NaN")
				t.cols[c].push_back(std::nan(""));
			else
				t.cols[c].push_back(number(path + " row " + std::to_string(row), v));
		}
	}
	if (!header)
		throw wb::InputError("--series file '" + path + "' has no header row");
	return t;
}

const std::vector<double>& column(const Table& t, const std::string& path, const std::string& name)
{
	for (std::size_t c = 0; c < t.names.size(); ++c)
		if (t.names[c] == name)
			return t.cols[c];
	std::string known;
	for (const auto& n : t.names)
		known += (known.empty() ? "" : ", ") + n;
	throw wb::InputError("--series column '" + name + "' is not in " + path + " (columns: " + known + ")");
}

}  // namespace

int main(int argc, char** argv)
{
	try
	{
		wb::Plot plot;
		std::string out;
		int width = 900, height = 600;
		std::vector<std::string> specs;
		for (int a = 1; a < argc; ++a)
		{
			const std::string arg = argv[a];
			if (arg == "--help" || arg == "-h")
			{
				std::printf("usage: wb_plotcsv --version\n"
				            "       wb_plotcsv --out FILE.png [--title T] [--xlabel X] [--ylabel Y] [--width W] [--height H]\n"
				            "       [--xmin A] [--xmax B] [--ymin C] [--ymax D] [--legend tl|tr|bl|br|none]\n"
				            "       --series CSV:XCOL:YCOL[:LABEL[:line|thick|dashed|points]] (repeatable)\n");
				return 0;
			}
			if (arg == "--version")
			{
				std::printf("wb_plotcsv %s\n", wb::windborneVersion());
				return 0;
			}
			if (a + 1 >= argc)
				throw wb::InputError(arg + " needs a value");
			const std::string val = argv[++a];
			if (arg == "--out")
				out = val;
			else if (arg == "--title")
				plot.title = val;
			else if (arg == "--xlabel")
				plot.xLabel = val;
			else if (arg == "--ylabel")
				plot.yLabel = val;
			else if (arg == "--width")
				width = int(number(arg, val));
			else if (arg == "--height")
				height = int(number(arg, val));
			else if (arg == "--xmin")
				plot.xMin = number(arg, val);
			else if (arg == "--xmax")
				plot.xMax = number(arg, val);
			else if (arg == "--ymin")
				plot.yMin = number(arg, val);
			else if (arg == "--ymax")
				plot.yMax = number(arg, val);
			else if (arg == "--legend")
			{
				const std::map<std::string, wb::LegendCorner> m = {{"tl", wb::LegendCorner::TopLeft},
					{"tr", wb::LegendCorner::TopRight}, {"bl", wb::LegendCorner::BottomLeft},
					{"br", wb::LegendCorner::BottomRight}, {"none", wb::LegendCorner::None}};
				if (!m.count(val))
					throw wb::InputError("--legend = '" + val + "' must be one of tl, tr, bl, br, none");
				plot.legend = m.at(val);
			}
			else if (arg == "--series")
				specs.push_back(val);
			else
				throw wb::InputError("unknown option " + arg + " (see --help)");
		}
		if (out.empty())
			throw wb::InputError("--out is required");
		if (specs.empty())
			throw wb::InputError("at least one --series is required");
		if (width < 200 || width > 4000 || height < 150 || height > 4000)
			throw wb::InputError("--width x --height = " + std::to_string(width) + " x " + std::to_string(height)
				+ " px is out of range: must be in [200, 4000] x [150, 4000]");
		std::vector<bool> asPoints;
		const std::vector<wb::Rgb> colours = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {0, 0, 0},
			{148, 103, 189}, {255, 127, 14}, {140, 86, 75}, {127, 127, 127}};
		for (std::size_t s = 0; s < specs.size(); ++s)
		{
			const auto parts = split(specs[s], ':');
			if (parts.size() < 3 || parts.size() > 5)
				throw wb::InputError("--series = '" + specs[s] + "' must be CSV:XCOL:YCOL[:LABEL[:STYLE]]");
			const Table t = readCsv(parts[0]);
			wb::PlotSeries ser;
			ser.x = column(t, parts[0], parts[1]);
			ser.y = column(t, parts[0], parts[2]);
			ser.label = parts.size() >= 4 ? parts[3] : parts[2];
			const std::string style = parts.size() == 5 ? parts[4] : "line";
			if (style == "dashed")
				ser.dashed = true;
			else if (style == "thick")
				ser.thickness = 2;
			else if (style != "line" && style != "points")
				throw wb::InputError("--series style = '" + style + "' must be one of line, thick, dashed, points");
			asPoints.push_back(style == "points");
			ser.color = colours[s % colours.size()];
			plot.series.push_back(ser);
		}
		// markers: a "+" of 1 % of the axis ranges around every point of a "points" series
		double x0 = plot.xMin, x1 = plot.xMax, y0 = plot.yMin, y1 = plot.yMax;
		for (const auto& ser : plot.series)
			for (std::size_t q = 0; q < ser.x.size(); ++q)
				if (std::isfinite(ser.x[q]) && std::isfinite(ser.y[q]))
				{
					if (std::isnan(plot.xMin))
						x0 = std::isnan(x0) ? ser.x[q] : std::min(x0, ser.x[q]);
					if (std::isnan(plot.xMax))
						x1 = std::isnan(x1) ? ser.x[q] : std::max(x1, ser.x[q]);
					if (std::isnan(plot.yMin))
						y0 = std::isnan(y0) ? ser.y[q] : std::min(y0, ser.y[q]);
					if (std::isnan(plot.yMax))
						y1 = std::isnan(y1) ? ser.y[q] : std::max(y1, ser.y[q]);
				}
		const double hx = 0.01 * (x1 - x0), hy = 0.01 * (y1 - y0) * width / height;
		for (std::size_t s = 0; s < plot.series.size(); ++s)
		{
			if (!asPoints[s])
				continue;
			wb::PlotSeries& ser = plot.series[s];
			std::vector<double> mx, my;
			const double nan = std::nan("");
			for (std::size_t q = 0; q < ser.x.size(); ++q)
			{
				if (!std::isfinite(ser.x[q]) || !std::isfinite(ser.y[q]))
					continue;
				const double x = ser.x[q], y = ser.y[q];
				mx.insert(mx.end(), {x - hx, x + hx, nan, x, x, nan});
				my.insert(my.end(), {y, y, nan, y - hy, y + hy, nan});
			}
			ser.x = mx;
			ser.y = my;
			ser.thickness = 2;
		}
		wb::Canvas canvas(width, height);
		wb::drawPlot(canvas, 0, 0, width, height, plot);
		canvas.writePng(out);
		return 0;
	}
	catch (const std::exception& e)
	{
		std::fprintf(stderr, "wb_plotcsv: %s\n", e.what());
		return 1;
	}
}
