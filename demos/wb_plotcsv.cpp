// wb_plotcsv: line plot PNG from columns of CSV files, with the demos' canvas and plot helpers.
//
//   wb_plotcsv --out FILE.png [--title T] [--xlabel X] [--ylabel Y] [--width 900] [--height 600]
//              [--xmin A] [--xmax B] [--ymin C] [--ymax D] [--legend tl|tr|bl|br|none]
//              --series CSV:XCOL:YCOL[:LABEL[:STYLE]]  (repeatable)
//
// CSV files as csv_table.h reads them: a header row of column names and numeric rows; lines
// starting with '#' are skipped. XCOL and YCOL are column names. STYLE: "line" (default), "thick",
// "dashed" or "points" (a "+" marker per point, drawn as short line segments; reference data).
// Colours follow the order of the series. Options are parsed by CLI11 (cli11_app.h); errors name
// the option and value (wb::InputError) and exit with status 2. The PNG is written atomically.
#include "canvas.h"
#include "cli.h"
#include "cli11_app.h"
#include "csv_table.h"
#include "plot.h"
#include "provenance.h"
#include "windborne/errors.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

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

// an axis limit: a finite number, or absent (NaN: from the data)
void axisLimit(wb::Cli11Options& o, const std::string& name, const std::string& what, double& value)
{
	o.custom({name, "", "V", "", what + " (default: from the data)"},
	         [name](const std::string& s) { wb::parseNumber(name, s); },
	         [name, &value](const std::string& s) { value = wb::parseNumber(name, s); });
}

int run(int argc, char** argv)
{
	CLI::App app("wb_plotcsv: a line plot PNG of columns of CSV files.", "wb_plotcsv");
	wb::setupToolApp(app, std::string("wb_plotcsv ") + wb::windborneVersion());
	wb::Plot plot;
	std::string out, legend = "tl";
	long width = 900, height = 600;
	std::vector<std::string> specs;
	wb::Cli11Options o(app);
	o.custom({"out", "", "FILE.png", "", "the PNG written (required)"}, [](const std::string&) {},
	         [&out](const std::string& s) { out = s; });
	o.repeatedText({"series", "", "CSV:XCOL:YCOL[:LABEL[:STYLE]]", "",
	                "a series: file, x and y column names, legend label (default YCOL), style line, thick, dashed "
	                "or points (default line); at least one"},
	               specs);
	o.text({"title", "", "T", "", "title"}, plot.title);
	o.text({"xlabel", "", "X", "", "x-axis label"}, plot.xLabel);
	o.text({"ylabel", "", "Y", "", "y-axis label"}, plot.yLabel);
	o.integer({"width", "", "W", "px", "image width"}, width, 200, 4000);
	o.integer({"height", "", "H", "px", "image height"}, height, 150, 4000);
	axisLimit(o, "xmin", "lower x limit", plot.xMin);
	axisLimit(o, "xmax", "upper x limit", plot.xMax);
	axisLimit(o, "ymin", "lower y limit", plot.yMin);
	axisLimit(o, "ymax", "upper y limit", plot.yMax);
	o.choice({"legend", "", "CORNER", "", "legend corner"}, legend, {"tl", "tr", "bl", "br", "none"});
	if (!wb::parseToolCommandLine(app, argc, argv, std::cout))
		return 0;
	if (out.empty())
		throw wb::InputError("--out FILE.png is required");
	if (specs.empty())
		throw wb::InputError("at least one --series is required");
	const std::map<std::string, wb::LegendCorner> corners = {{"tl", wb::LegendCorner::TopLeft},
		{"tr", wb::LegendCorner::TopRight}, {"bl", wb::LegendCorner::BottomLeft},
		{"br", wb::LegendCorner::BottomRight}, {"none", wb::LegendCorner::None}};
	plot.legend = corners.at(legend);
	std::vector<bool> asPoints;
	const std::vector<wb::Rgb> colours = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {0, 0, 0},
		{148, 103, 189}, {255, 127, 14}, {140, 86, 75}, {127, 127, 127}};
	for (std::size_t s = 0; s < specs.size(); ++s)
	{
		const auto parts = split(specs[s], ':');
		if (parts.size() < 3 || parts.size() > 5)
			throw wb::InputError("--series = '" + specs[s] + "' must be CSV:XCOL:YCOL[:LABEL[:STYLE]]");
		const wb::CsvTable t = wb::readCsvTable(parts[0]);
		wb::PlotSeries ser;
		ser.x = t.column(parts[1], parts[0]);
		ser.y = t.column(parts[2], parts[0]);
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

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_plotcsv", run, argc, argv);
}
