// windborne demos: line plots on a Canvas (axes, ticks, tick labels, axis labels, title,
// several series with colours and a legend, dashed lines for fits, shaded +-sigma bands).
#ifndef WINDBORNE_DEMOS_PLOT_H
#define WINDBORNE_DEMOS_PLOT_H

#include <limits>
#include <string>
#include <vector>

#include "canvas.h"

namespace wb {

// A symbol drawn at every point of a series.
enum class Marker { None, Circle, FilledCircle, Square, FilledSquare, Cross };

// One polyline in data coordinates. Non-finite points break the line.
struct PlotSeries {
	std::vector<double> x, y;
	Rgb color{0, 0, 0};
	int thickness = 1;             // [px]; 0: no line (markers only, or a legend entry without a sample)
	bool dashed = false;           // dashed line (fits, references)
	std::string label;             // legend text; empty: not in the legend
	std::vector<double> band;      // optional half-width of a shaded band about y (same size as y)
	Marker marker = Marker::None;  // symbol at each finite point inside the plot area
	int markerSize = 4;            // its radius or half-width [px]
};

enum class LegendCorner { TopLeft, TopRight, BottomLeft, BottomRight, None };

// A map of nx x ny cells covering [x0, x1] x [y0, y1] in data coordinates, drawn under the
// series; cells[ix + nx iy] is the colour of the cell whose lower-left corner is
// (x0 + ix (x1 - x0) / nx, y0 + iy (y1 - y0) / ny). nx = 0: no map.
struct PlotImage {
	double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
	int nx = 0, ny = 0;
	std::vector<Rgb> cells;
};

// One panel. Axis limits that are NaN are taken from the data (with a small margin).
struct Plot {
	std::string title, xLabel, yLabel;
	double xMin = std::numeric_limits<double>::quiet_NaN();
	double xMax = std::numeric_limits<double>::quiet_NaN();
	double yMin = std::numeric_limits<double>::quiet_NaN();
	double yMax = std::numeric_limits<double>::quiet_NaN();
	std::vector<PlotSeries> series;
	LegendCorner legend = LegendCorner::TopLeft;
	int fontScale = 1;             // text scale of tick labels; titles and axis labels use +1
	bool grid = true;              // light grid lines at the major ticks
	PlotImage image;               // a map under the series (none by default)
};

// Draws marker m of half-size r [px] centred on (x, y).
void drawMarker(Canvas& canvas, double x, double y, Marker m, int r, Rgb c);

// The legend sample of a series (band, marker, solid or dashed line, 26 px long) starting at x,
// centred on the row y = cy; th is the text height of the row [px].
void drawLegendSample(Canvas& canvas, int x, int cy, const PlotSeries& item, int th);
// A legend laid out in rows across the rectangle starting at (x, y), w wide: each labelled
// item's sample and label, wrapping to a new row when the next would pass x + w. Returns the
// height used [px].
int drawLegendRows(Canvas& canvas, int x, int y, int w, const std::vector<PlotSeries>& items, int fontScale = 1);

// "Nice" tick positions (1, 2, 5 x 10^k steps) covering [lo, hi], about `target` of them.
std::vector<double> niceTicks(double lo, double hi, int target = 6);
// Short tick-label text for value v when ticks are `step` apart.
std::string tickLabel(double v, double step);

// Draws `plot` into the canvas rectangle with top-left (x, y) and size w x h [px].
void drawPlot(Canvas& canvas, int x, int y, int w, int h, const Plot& plot);

// A lighter tint of c (t = 0: c, t = 1: white), for bands.
Rgb tint(Rgb c, double t);

// A palette of n colours sweeping the hue from blue (i = 0) to red (i = n - 1), for many thin series.
std::vector<Rgb> palette(int n);

}  // namespace wb

#endif
