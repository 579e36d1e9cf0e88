// windborne demos: spanwise-vorticity snapshots (see vorticity_snapshot.h).
#include "vorticity_snapshot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "plot.h"
#include "windborne/errors.h"
#include "windborne/fluid/solver.h"

namespace wb {

namespace {

const Rgb kOutside{225, 225, 225};

std::string fmt(const char* f, double x)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, f, x);
	return buf;
}

// --- geometry -----------------------------------------------------------------------------------

struct P2
{
	double x, y;
};

// Liang-Barsky clip of a segment to the rectangle [l, r] x [t, b]; false if nothing remains
bool clipSegment(double l, double t, double r, double b, double& ax, double& ay, double& bx, double& by)
{
	double t0 = 0, t1 = 1;
	const double dx = bx - ax, dy = by - ay;
	const double p[4] = {-dx, dx, -dy, dy};
	const double q[4] = {ax - l, r - ax, ay - t, b - ay};
	for (int i = 0; i < 4; ++i)
	{
		if (p[i] == 0)
		{
			if (q[i] < 0)
				return false;
			continue;
		}
		const double u = q[i] / p[i];
		if (p[i] < 0)
			t0 = std::max(t0, u);
		else
			t1 = std::min(t1, u);
		if (t0 > t1)
			return false;
	}
	const double nax = ax + t0 * dx, nay = ay + t0 * dy;
	bx = ax + t1 * dx;
	by = ay + t1 * dy;
	ax = nax;
	ay = nay;
	return true;
}

// --- drawing ------------------------------------------------------------------------------------

// a polyline in pixel coordinates, clipped to the plot; dashes of 4 and gaps of 3 line widths
// (of the outline's own width, so a halo follows its line's dashes)
void strokePolyline(Canvas& cv, const SnapshotLayout& L, const std::vector<P2>& px, const Outline& o, Rgb colour,
	int thickness)
{
	const std::size_t n = px.size();
	const double on = 4.0 * o.thickness, off = 3.0 * o.thickness;
	double phase = 0.0;
	if (n == 1)
		cv.line(px[0].x, px[0].y, px[0].x, px[0].y, colour, thickness);
	const std::size_t segs = o.closed && n >= 3 ? n : n - 1;
	for (std::size_t q = 0; q < segs; ++q)
	{
		const P2 a = px[q], b = px[(q + 1) % n];
		const double len = std::hypot(b.x - a.x, b.y - a.y);
		double done = 0.0;
		do
		{
			double step = len - done;
			bool ink = true;
			if (o.dashed)
			{
				const double inPeriod = std::fmod(phase, on + off);
				ink = inPeriod < on;
				step = std::min(step, ink ? on - inPeriod : on + off - inPeriod);
			}
			if (ink)
			{
				const double u0 = len > 0 ? done / len : 0.0, u1 = len > 0 ? (done + step) / len : 1.0;
				double ax = a.x + (b.x - a.x) * u0, ay = a.y + (b.y - a.y) * u0;
				double bx = a.x + (b.x - a.x) * u1, by = a.y + (b.y - a.y) * u1;
				if (clipSegment(L.plotLeft, L.plotTop, L.plotRight, L.plotBottom, ax, ay, bx, by))
					cv.line(ax, ay, bx, by, colour, thickness);
			}
			done += step;
			phase += step;
		} while (done < len);
	}
}

void drawOutline(Canvas& cv, const SnapshotLayout& L, const Outline& o)
{
	const std::size_t n = o.x.size();
	if (n == 0)
		return;
	std::vector<P2> px(n);
	for (std::size_t q = 0; q < n; ++q)
		px[q] = {L.px(o.x[q]), L.py(o.y[q])};
	// fill: even-odd rule on pixel-row centres, inside the plot
	if (o.filled && o.closed && n >= 3)
		for (int row = L.plotTop; row <= L.plotBottom; ++row)
		{
			std::vector<double> xs;
			for (std::size_t q = 0; q < n; ++q)
			{
				const P2& a = px[q];
				const P2& b = px[(q + 1) % n];
				if ((a.y <= row) != (b.y <= row))
					xs.push_back(a.x + (row - a.y) / (b.y - a.y) * (b.x - a.x));
			}
			std::sort(xs.begin(), xs.end());
			for (std::size_t q = 0; q + 1 < xs.size(); q += 2)
			{
				const int c0 = std::max(L.plotLeft, int(std::ceil(xs[q])));
				const int c1 = std::min(L.plotRight, int(std::floor(xs[q + 1])));
				if (c0 <= c1)
					cv.fillRect(c0, row, c1, row, o.fillColor);
			}
		}
	if (o.halo)
		strokePolyline(cv, L, px, o, {255, 255, 255}, o.thickness + 2);
	strokePolyline(cv, L, px, o, o.color, o.thickness);
}

void requireRange(const char* name, int v, int lo, int hi)
{
	if (v < lo || v > hi)
		throw InputError(std::string(name) + " = " + std::to_string(v) + " is out of range: must be in [" +
		                 std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void validate(const PlaneField& f, const VorticitySnapshotDef& d)
{
	requireRange("snapshot width", d.width, 200, 8000);
	requireRange("snapshot height", d.height, 200, 8000);
	requireRange("snapshot fontScale", d.fontScale, 0, 4);
	if (!(d.percentile > 0.0 && d.percentile <= 100.0))
		throw InputError("snapshot percentile = " + fmt("%g", d.percentile) + " is out of range: must be in (0, 100]");
	if (!std::isnan(d.limit) && !(std::isfinite(d.limit) && d.limit > 0.0))
		throw InputError("snapshot limit = " + fmt("%g", d.limit) +
		                 " 1/s is out of range: must be finite and > 0 (or NaN for the percentile)");
	if (f.nx < 1 || f.ny < 1 || f.values.size() != std::size_t(f.nx) * std::size_t(f.ny))
		throw InputError("snapshot field: " + std::to_string(f.values.size()) + " values for " + std::to_string(f.nx) +
		                 " x " + std::to_string(f.ny) + " cells");
	if (!(std::isfinite(f.dx) && f.dx > 0.0 && std::isfinite(f.dy) && f.dy > 0.0 && std::isfinite(f.x0) &&
	      std::isfinite(f.y0)))
		throw InputError("snapshot field cell size (dx, dy) = (" + fmt("%g", f.dx) + ", " + fmt("%g", f.dy) +
		                 ") m must be finite and > 0, with a finite corner");
	for (std::size_t q = 0; q < f.values.size(); ++q)
		if (!std::isfinite(f.values[q]))
			throw InputError("snapshot field value at cell (" + std::to_string(q % std::size_t(f.nx)) + ", " +
			                 std::to_string(q / std::size_t(f.nx)) + ") is not finite");
	for (std::size_t k = 0; k < d.outlines.size(); ++k)
	{
		const Outline& o = d.outlines[k];
		if (o.x.size() != o.y.size() || o.thickness < 1)
			throw InputError("snapshot outline " + std::to_string(k) + ": " + std::to_string(o.x.size()) + " x and " +
			                 std::to_string(o.y.size()) + " y values, thickness " + std::to_string(o.thickness) +
			                 " px (must be equal counts and thickness >= 1)");
		for (std::size_t q = 0; q < o.x.size(); ++q)
			if (!std::isfinite(o.x[q]) || !std::isfinite(o.y[q]))
				throw InputError("snapshot outline " + std::to_string(k) + " point " + std::to_string(q) + " is not finite");
	}
}

// bilinear interpolation between cell centres (constant beyond the outermost centres)
double sample(const PlaneField& f, double x, double y)
{
	auto axis = [](double s, int n, int& i0, double& t)
	{
		s = std::min(std::max(s, 0.0), double(n - 1));
		i0 = std::min(int(std::floor(s)), std::max(0, n - 2));
		t = n > 1 ? s - i0 : 0.0;
	};
	int i0, j0;
	double tx, ty;
	axis((x - f.x0) / f.dx - 0.5, f.nx, i0, tx);
	axis((y - f.y0) / f.dy - 0.5, f.ny, j0, ty);
	const int i1 = std::min(i0 + 1, f.nx - 1), j1 = std::min(j0 + 1, f.ny - 1);
	auto v = [&f](int i, int j) { return f.values[std::size_t(i) + std::size_t(f.nx) * std::size_t(j)]; };
	return (1 - ty) * ((1 - tx) * v(i0, j0) + tx * v(i1, j0)) + ty * ((1 - tx) * v(i0, j1) + tx * v(i1, j1));
}

}  // namespace

// --- the field ----------------------------------------------------------------------------------

PlaneField spanwiseVorticity(const fluid::Solver& solver, double z_W)
{
	const fluid::Grid& g = solver.grid();
	const fluid::Vec3 X = solver.framePosition_W();
	PlaneField f;
	f.nx = g.nx;
	f.ny = g.ny;
	f.x0 = X.x() + g.origin_F.x();
	f.y0 = X.y() + g.origin_F.y();
	f.dx = g.dx;
	f.dy = g.dy;
	int k = 0;
	if (g.dim == 3)
	{
		const double zLo = X.z() + g.origin_F.z(), zHi = zLo + g.lz;
		if (std::isnan(z_W))
			k = g.nz / 2;  // the centre layer, or the upper of the two nearest the centre
		else if (!(z_W >= zLo && z_W <= zHi))
			throw InputError("snapshot plane z_W = " + fmt("%g", z_W) + " m is out of range: must be in the box [" +
			                 fmt("%g", zLo) + ", " + fmt("%g", zHi) + "] m");
		else
			k = std::min(std::max(int(std::floor((z_W - zLo) / g.dz)), 0), g.nz - 1);
	}
	f.layer = k;
	f.dim = g.dim;
	f.z_W = X.z() + g.zc(k);
	f.values.resize(std::size_t(g.nx) * std::size_t(g.ny));
	const double idx = 1.0 / g.dx, idy = 1.0 / g.dy;
	const fluid::Field& U = solver.u();
	const fluid::Field& V = solver.v();
	// edge values averaged to the centre, as Solver::cellVorticity
	auto wz = [&](int i, int j) { return (V(i, j, k) - V(i - 1, j, k)) * idx - (U(i, j, k) - U(i, j - 1, k)) * idy; };
	for (int j = 0; j < g.ny; ++j)
		for (int i = 0; i < g.nx; ++i)
			f.values[std::size_t(i) + std::size_t(g.nx) * std::size_t(j)] =
				0.25 * (wz(i, j) + wz(i + 1, j) + wz(i, j + 1) + wz(i + 1, j + 1));
	return f;
}

Rgb divergingColour(double s)
{
	// blue - white - red, piecewise linear between five stops
	static const double kStops[5][3] = {
		{24, 60, 150}, {110, 160, 215}, {255, 255, 255}, {235, 125, 95}, {165, 20, 30}};
	if (std::isnan(s))
		s = 0.0;
	const double u = (std::min(std::max(s, -1.0), 1.0) + 1.0) * 2.0;  // 0..4
	const int k = std::min(int(std::floor(u)), 3);
	const double t = u - k;
	auto c = [&](int ch) { return std::uint8_t(std::lround(kStops[k][ch] + t * (kStops[k + 1][ch] - kStops[k][ch]))); };
	return {c(0), c(1), c(2)};
}

// --- the image ----------------------------------------------------------------------------------

VorticitySnapshot renderVorticitySnapshot(const PlaneField& f, const VorticitySnapshotDef& d)
{
	validate(f, d);
	const Rgb black{0, 0, 0}, frameColor{70, 70, 70};
	VorticitySnapshot out{Canvas(d.width, d.height), 0.0, false, f.z_W, "", {}, SnapshotLayout()};
	Canvas& cv = out.canvas;
	SnapshotLayout& L = out.layout;
	const int fs = d.fontScale > 0 ? d.fontScale
	                               : std::min(4, std::max(1, int(std::lround(std::min(d.width / 500.0, d.height / 320.0)))));
	L.fontScale = fs;
	const int th = cv.textHeight(fs);

	// the window shown
	L.xMin = std::isnan(d.xMin) ? f.x0 : d.xMin;
	L.xMax = std::isnan(d.xMax) ? f.x0 + f.nx * f.dx : d.xMax;
	L.yMin = std::isnan(d.yMin) ? f.y0 : d.yMin;
	L.yMax = std::isnan(d.yMax) ? f.y0 + f.ny * f.dy : d.yMax;
	if (!(std::isfinite(L.xMin) && std::isfinite(L.xMax) && L.xMin < L.xMax))
		throw InputError("snapshot window [xMin, xMax] = [" + fmt("%g", L.xMin) + ", " + fmt("%g", L.xMax) +
		                 "] m is invalid: must be finite with xMin < xMax");
	if (!(std::isfinite(L.yMin) && std::isfinite(L.yMax) && L.yMin < L.yMax))
		throw InputError("snapshot window [yMin, yMax] = [" + fmt("%g", L.yMin) + ", " + fmt("%g", L.yMax) +
		                 "] m is invalid: must be finite with yMin < yMax");

	// colour limit: given, or the percentile of |omega_z| over the cells inside the window
	double limit = d.limit;
	std::string how = "given";
	if (std::isnan(limit))
	{
		std::vector<double> a;
		for (int j = 0; j < f.ny; ++j)
			for (int i = 0; i < f.nx; ++i)
			{
				const double x = f.x0 + (i + 0.5) * f.dx, y = f.y0 + (j + 0.5) * f.dy;
				if (x >= L.xMin && x <= L.xMax && y >= L.yMin && y <= L.yMax)
					a.push_back(std::fabs(f.values[std::size_t(i) + std::size_t(f.nx) * std::size_t(j)]));
			}
		if (a.empty())
			for (double v : f.values)
				a.push_back(std::fabs(v));
		const std::size_t rank = std::min(a.size() - 1, std::size_t(std::max(0.0, std::ceil(d.percentile / 100.0 * a.size()) - 1)));
		std::nth_element(a.begin(), a.begin() + std::ptrdiff_t(rank), a.end());
		limit = a[rank];
		how = fmt("%g", d.percentile) + "th percentile of |omega_z|";
		if (!(limit > 0.0))
		{
			limit = *std::max_element(a.begin(), a.end());
			how = "max |omega_z|";
		}
		if (!(limit > 0.0))
		{
			limit = 1.0;
			how = "omega_z = 0 everywhere";
		}
		out.limitFromPercentile = true;
	}
	out.limit = limit;
	const std::string plane = f.dim == 2 ? std::string("omega_z of the 2D flow")
	                                     : "omega_z on z = " + fmt("%.4g", f.z_W) + " m (cell layer " +
	                                           std::to_string(f.layer) + ")";
	const std::string limits = "colours -" + fmt("%.3g", limit) + " .. +" + fmt("%.3g", limit) + " 1/s (" + how + ")";
	out.info = plane + ", " + limits;

	// layout: title, info line(s), then [y label | y ticks | field | bar | bar ticks | bar label]
	int top = 8;
	if (!d.title.empty())
		top += cv.textHeight(fs + 1) + 6;
	std::vector<std::string> lines{out.info};
	int infoScale = fs;
	if (cv.textWidth(out.info, fs) > d.width - 16)
	{
		lines = {plane + ",", limits};
		while (infoScale > 1 && std::max(cv.textWidth(lines[0], infoScale), cv.textWidth(lines[1], infoScale)) > d.width - 16)
			--infoScale;
	}
	for (const std::string& line : lines)
	{
		out.infoLines.push_back({line, std::max(8, (d.width - cv.textWidth(line, infoScale)) / 2), top, infoScale});
		top += cv.textHeight(infoScale) + 2;
	}
	top += 10;
	const std::vector<double> yt = niceTicks(L.yMin, L.yMax, 6), bt = niceTicks(-limit, limit, 5);
	const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0, bs = bt.size() > 1 ? bt[1] - bt[0] : 1.0;
	int yTickW = 0, barTickW = 0;
	for (double v : yt)
		yTickW = std::max(yTickW, cv.textWidth(tickLabel(v, ys), fs));
	for (double v : bt)
		barTickW = std::max(barTickW, cv.textWidth(tickLabel(v, bs), fs));
	const int leftW = 8 + th + 8 + yTickW + 8;
	const int barW = 10 + 8 * fs;
	const int rightW = 14 * fs + barW + 6 + barTickW + 10 + th + 8;
	const int bottomH = 6 + th + 8 + th + 10;
	const int availW = d.width - leftW - rightW, availH = d.height - top - bottomH;
	if (availW < 20 || availH < 20)
		throw InputError("snapshot width x height = " + std::to_string(d.width) + " x " + std::to_string(d.height) +
		                 " px leaves no room for the field at fontScale " + std::to_string(fs));
	// aspect ratio preserved: one scale [px/m] for both axes
	const double pxPerM = std::min(availW / (L.xMax - L.xMin), availH / (L.yMax - L.yMin));
	const int pw = std::max(1, int(std::floor(pxPerM * (L.xMax - L.xMin) + 1e-9)));
	const int ph = std::max(1, int(std::floor(pxPerM * (L.yMax - L.yMin) + 1e-9)));
	const int groupX = (d.width - (leftW + pw + rightW)) / 2;
	L.plotLeft = groupX + leftW;
	L.plotRight = L.plotLeft + pw - 1;
	L.plotTop = top + (availH - ph) / 2;
	L.plotBottom = L.plotTop + ph - 1;
	L.barLeft = L.plotRight + 1 + 14 * fs;
	L.barRight = L.barLeft + barW - 1;
	L.barTop = L.plotTop;
	L.barBottom = L.plotBottom;

	// the field (grey outside the box)
	const double bx0 = f.x0, bx1 = f.x0 + f.nx * f.dx, by0 = f.y0, by1 = f.y0 + f.ny * f.dy;
	for (int py = L.plotTop; py <= L.plotBottom; ++py)
	{
		const double y = L.yMax - (py - L.plotTop + 0.5) / ph * (L.yMax - L.yMin);
		for (int px = L.plotLeft; px <= L.plotRight; ++px)
		{
			const double x = L.xMin + (px - L.plotLeft + 0.5) / pw * (L.xMax - L.xMin);
			const bool inside = x >= bx0 && x <= bx1 && y >= by0 && y <= by1;
			cv.set(px, py, inside ? divergingColour(sample(f, x, y) / limit) : kOutside);
		}
	}
	for (const Outline& o : d.outlines)
		drawOutline(cv, L, o);

	// frame, ticks and tick labels (world metres)
	auto frame = [&cv, &frameColor](int l, int t, int r, int b)
	{
		cv.line(l - 1, t - 1, r + 1, t - 1, frameColor);
		cv.line(l - 1, b + 1, r + 1, b + 1, frameColor);
		cv.line(l - 1, t - 1, l - 1, b + 1, frameColor);
		cv.line(r + 1, t - 1, r + 1, b + 1, frameColor);
	};
	frame(L.plotLeft, L.plotTop, L.plotRight, L.plotBottom);
	const int tick = 3 + 2 * fs;
	const std::vector<double> xt = niceTicks(L.xMin, L.xMax, std::max(3, std::min(10, pw / (60 * fs))));
	const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
	for (double v : xt)
	{
		const double px = L.px(v);
		cv.line(px, L.plotBottom + 1, px, L.plotBottom + tick, frameColor, std::max(1, fs / 2));
		const std::string s = tickLabel(v, xs);
		cv.text(int(std::lround(px)) - cv.textWidth(s, fs) / 2, L.plotBottom + tick + 4, s, black, fs);
	}
	for (double v : yt)
	{
		const double py = L.py(v);
		cv.line(L.plotLeft - tick, py, L.plotLeft - 1, py, frameColor, std::max(1, fs / 2));
		const std::string s = tickLabel(v, ys);
		cv.text(L.plotLeft - tick - 4 - cv.textWidth(s, fs), int(std::lround(py)) - th / 2 + fs, s, black, fs);
	}
	const std::string xl = "x (m)", yl = "y (m)";
	cv.text((L.plotLeft + L.plotRight) / 2 - cv.textWidth(xl, fs) / 2, L.plotBottom + tick + 4 + th + 6, xl, black, fs);
	cv.textVertical(groupX + 8, (L.plotTop + L.plotBottom) / 2 - cv.textWidth(yl, fs) / 2, yl, black, fs);

	// colour bar: +limit at the top, -limit at the bottom
	for (int py = L.barTop; py <= L.barBottom; ++py)
	{
		const double s = 1.0 - 2.0 * (py - L.barTop + 0.5) / ph;
		cv.fillRect(L.barLeft, py, L.barRight, py, divergingColour(s));
	}
	frame(L.barLeft, L.barTop, L.barRight, L.barBottom);
	for (double v : bt)
	{
		const double py = L.barBottom + 0.5 - (v + limit) / (2.0 * limit) * ph;
		cv.line(L.barRight + 1, py, L.barRight + tick, py, frameColor, std::max(1, fs / 2));
		cv.text(L.barRight + tick + 4, int(std::lround(py)) - th / 2 + fs, tickLabel(v, bs), black, fs);
	}
	const std::string bl = "omega_z (1/s)";
	cv.textVertical(L.barRight + tick + 4 + barTickW + 10, (L.barTop + L.barBottom) / 2 - cv.textWidth(bl, fs) / 2, bl,
	                black, fs);

	// title and the limits line
	if (!d.title.empty())
		cv.text(std::max(8, (d.width - cv.textWidth(d.title, fs + 1)) / 2), 8, d.title, black, fs + 1);
	for (const TextLine& line : out.infoLines)
		cv.text(line.x, line.y, line.text, black, line.scale);
	return out;
}

VorticitySnapshot renderVorticitySnapshot(const fluid::Solver& solver, const VorticitySnapshotDef& def)
{
	return renderVorticitySnapshot(spanwiseVorticity(solver, def.z_W), def);
}

void writeVorticitySnapshot(const std::string& path, const fluid::Solver& solver, const VorticitySnapshotDef& def)
{
	renderVorticitySnapshot(solver, def).canvas.writePng(path);
}

}  // namespace wb
