#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wb {

std::vector<double> niceTicks(double lo, double hi, int target)
{
	std::vector<double> ticks;
	if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo || target < 1) return ticks;
	// the 1, 2, 2.5, 5 x 10^k step whose tick count is closest to target (ties: more ticks)
	const double raw = (hi - lo) / target;
	const double mag = std::pow(10.0, std::floor(std::log10(raw)));
	double step = mag;
	int bestMiss = 1 << 30;
	for (double m : {0.5, 1.0, 2.0, 2.5, 5.0, 10.0}) {
		const double st = m * mag;
		const int count = static_cast<int>(std::floor(hi / st + 1e-9) - std::ceil(lo / st - 1e-9)) + 1;
		const int miss = std::abs(count - target);
		if (miss < bestMiss) {
			bestMiss = miss;
			step = st;
		}
	}
	const double first = std::ceil(lo / step - 1e-9) * step;
	for (int k = 0;; ++k) {
		const double v = first + k * step;
		if (v > hi + 1e-9 * step) break;
		ticks.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
		if (k > 100) break;
	}
	return ticks;
}

std::string tickLabel(double v, double step)
{
	// enough decimals to tell neighbouring ticks apart
	int decimals = 0;
	if (step > 0 && step < 1) decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
	if (step > 0 && std::fabs(std::round(step * std::pow(10.0, decimals)) - step * std::pow(10.0, decimals)) > 1e-6)
		++decimals;  // 2.5, 0.25 ...
	char buf[32];
	std::snprintf(buf, sizeof buf, "%.*f", std::min(decimals, 6), v);
	return buf;
}

Rgb tint(Rgb c, double t)
{
	auto mix = [t](std::uint8_t a) { return static_cast<std::uint8_t>(std::lround(a + (255.0 - a) * t)); };
	return {mix(c.r), mix(c.g), mix(c.b)};
}

std::vector<Rgb> palette(int n)
{
	// hue sweep from blue (240 deg) to red (0 deg), saturated, value 0.8 so lines stay visible on white
	std::vector<Rgb> out;
	for (int i = 0; i < n; ++i) {
		const double h = 240.0 * (1.0 - (n > 1 ? static_cast<double>(i) / (n - 1) : 0.0));
		const double v = 0.8, c = v * 0.9, hp = h / 60.0, xx = c * (1 - std::fabs(std::fmod(hp, 2.0) - 1));
		double r = 0, g = 0, b = 0;
		if (hp < 1) { r = c; g = xx; }
		else if (hp < 2) { r = xx; g = c; }
		else if (hp < 3) { g = c; b = xx; }
		else if (hp < 4) { g = xx; b = c; }
		else { r = xx; b = c; }
		const double m = v - c;
		out.push_back({static_cast<std::uint8_t>(std::lround((r + m) * 255)),
		               static_cast<std::uint8_t>(std::lround((g + m) * 255)),
		               static_cast<std::uint8_t>(std::lround((b + m) * 255))});
	}
	return out;
}

void drawMarker(Canvas& cv, double x, double y, Marker m, int r, Rgb c)
{
	const int cx = static_cast<int>(std::lround(x)), cy = static_cast<int>(std::lround(y));
	switch (m) {
	case Marker::None:
		break;
	case Marker::Circle:
		cv.circle(cx, cy, r, c, false);
		cv.circle(cx, cy, r - 1, c, false);
		break;
	case Marker::FilledCircle:
		cv.circle(cx, cy, r, c, true);
		break;
	case Marker::Square:
		cv.line(cx - r, cy - r, cx + r, cy - r, c, 2);
		cv.line(cx + r, cy - r, cx + r, cy + r, c, 2);
		cv.line(cx + r, cy + r, cx - r, cy + r, c, 2);
		cv.line(cx - r, cy + r, cx - r, cy - r, c, 2);
		break;
	case Marker::FilledSquare:
		cv.fillRect(cx - r, cy - r, cx + r, cy + r, c);
		break;
	case Marker::Cross:
		cv.line(cx - r, cy - r, cx + r, cy + r, c, 2);
		cv.line(cx - r, cy + r, cx + r, cy - r, c, 2);
		break;
	}
}

namespace {

struct Frame {
	int left, top, right, bottom;  // plot area in pixels (inclusive)
	double x0, x1, y0, y1;         // data limits
	double px(double x) const { return left + (x - x0) / (x1 - x0) * (right - left); }
	double py(double y) const { return bottom - (y - y0) / (y1 - y0) * (bottom - top); }
};

// Liang-Barsky clip of a segment to the plot area; false if nothing remains.
bool clip(const Frame& f, double& ax, double& ay, double& bx, double& by)
{
	double t0 = 0, t1 = 1;
	const double dx = bx - ax, dy = by - ay;
	const double p[4] = {-dx, dx, -dy, dy};
	const double q[4] = {ax - f.left, f.right - ax, ay - f.top, f.bottom - ay};
	for (int i = 0; i < 4; ++i) {
		if (p[i] == 0) {
			if (q[i] < 0) return false;
			continue;
		}
		const double r = q[i] / p[i];
		if (p[i] < 0) t0 = std::max(t0, r);
		else t1 = std::min(t1, r);
		if (t0 > t1) return false;
	}
	const double nax = ax + t0 * dx, nay = ay + t0 * dy;
	bx = ax + t1 * dx;
	by = ay + t1 * dy;
	ax = nax;
	ay = nay;
	return true;
}

void drawMarkers(Canvas& cv, const Frame& f, const PlotSeries& s)
{
	if (s.marker == Marker::None) return;
	for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
		if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
		const double px = f.px(s.x[i]), py = f.py(s.y[i]);
		if (px < f.left || px > f.right || py < f.top || py > f.bottom) continue;
		drawMarker(cv, px, py, s.marker, s.markerSize, s.color);
	}
}

void drawLine(Canvas& cv, const Frame& f, const PlotSeries& s)
{
	if (s.thickness <= 0) return;
	const double dashOn = 9, dashOff = 6;
	double phase = 0;  // distance along the polyline for the dash pattern [px]
	for (std::size_t i = 0; i + 1 < s.x.size() && i + 1 < s.y.size(); ++i) {
		if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.x[i + 1]) || !std::isfinite(s.y[i + 1]))
			continue;
		double ax = f.px(s.x[i]), ay = f.py(s.y[i]), bx = f.px(s.x[i + 1]), by = f.py(s.y[i + 1]);
		const double segLen = std::hypot(bx - ax, by - ay);
		if (!s.dashed) {
			if (clip(f, ax, ay, bx, by)) cv.line(ax, ay, bx, by, s.color, s.thickness);
			continue;
		}
		// dashed: split the segment at the pattern boundaries
		double done = 0;
		while (done < segLen) {
			const double inPeriod = std::fmod(phase, dashOn + dashOff);
			const bool on = inPeriod < dashOn;
			const double left = on ? dashOn - inPeriod : dashOn + dashOff - inPeriod;
			const double step = std::min(left, segLen - done);
			if (on) {
				double cx = ax + (bx - ax) * done / segLen, cy = ay + (by - ay) * done / segLen;
				double dx = ax + (bx - ax) * (done + step) / segLen, dy = ay + (by - ay) * (done + step) / segLen;
				if (clip(f, cx, cy, dx, dy)) cv.line(cx, cy, dx, dy, s.color, s.thickness);
			}
			done += step;
			phase += step;
		}
	}
}

void drawSeries(Canvas& cv, const Frame& f, const PlotSeries& s)
{
	drawLine(cv, f, s);
	drawMarkers(cv, f, s);
}

void drawBand(Canvas& cv, const Frame& f, const PlotSeries& s)
{
	const Rgb c = tint(s.color, 0.78);
	for (std::size_t i = 0; i + 1 < s.x.size() && i + 1 < s.band.size() && i + 1 < s.y.size(); ++i) {
		const double xa = f.px(s.x[i]), xb = f.px(s.x[i + 1]);
		if (!std::isfinite(xa) || !std::isfinite(xb) || xb == xa) continue;
		const int c0 = static_cast<int>(std::ceil(std::min(xa, xb))), c1 = static_cast<int>(std::floor(std::max(xa, xb)));
		for (int col = std::max(c0, f.left); col <= std::min(c1, f.right); ++col) {
			const double u = (col - xa) / (xb - xa);
			const double yc = s.y[i] + u * (s.y[i + 1] - s.y[i]);
			const double hw = s.band[i] + u * (s.band[i + 1] - s.band[i]);
			if (!std::isfinite(yc) || !std::isfinite(hw)) continue;
			double top = f.py(yc + hw), bot = f.py(yc - hw);
			top = std::max(top, static_cast<double>(f.top));
			bot = std::min(bot, static_cast<double>(f.bottom));
			if (top <= bot) cv.fillRect(col, static_cast<int>(std::lround(top)), col, static_cast<int>(std::lround(bot)), c);
		}
	}
}

void drawImage(Canvas& cv, const Frame& f, const PlotImage& im)
{
	const double dx = (im.x1 - im.x0) / im.nx, dy = (im.y1 - im.y0) / im.ny;
	for (int iy = 0; iy < im.ny; ++iy)
		for (int ix = 0; ix < im.nx; ++ix) {
			// the pixel columns and rows whose centres fall in the cell, clipped to the plot area
			const int c0 = std::max(f.left + 1, int(std::ceil(f.px(im.x0 + ix * dx) - 0.5)));
			const int c1 = std::min(f.right - 1, int(std::ceil(f.px(im.x0 + (ix + 1) * dx) - 0.5)) - 1);
			const int r0 = std::max(f.top + 1, int(std::floor(f.py(im.y0 + (iy + 1) * dy) + 0.5)));
			const int r1 = std::min(f.bottom - 1, int(std::floor(f.py(im.y0 + iy * dy) + 0.5)) - 1);
			if (c0 <= c1 && r0 <= r1) cv.fillRect(c0, r0, c1, r1, im.cells[std::size_t(ix + im.nx * iy)]);
		}
}

void dataRange(const Plot& p, bool xAxis, double& lo, double& hi)
{
	lo = std::numeric_limits<double>::infinity();
	hi = -lo;
	for (const PlotSeries& s : p.series) {
		const std::vector<double>& v = xAxis ? s.x : s.y;
		for (std::size_t i = 0; i < v.size(); ++i) {
			if (!std::isfinite(v[i])) continue;
			const double b = (!xAxis && i < s.band.size() && std::isfinite(s.band[i])) ? s.band[i] : 0.0;
			lo = std::min(lo, v[i] - b);
			hi = std::max(hi, v[i] + b);
		}
	}
	if (!std::isfinite(lo)) {
		lo = 0;
		hi = 1;
	}
	if (hi - lo < 1e-12 * std::max(1.0, std::fabs(lo))) {
		lo -= 0.5;
		hi += 0.5;
	}
	const double m = 0.04 * (hi - lo);
	lo -= m;
	hi += m;
}

}  // namespace

void drawPlot(Canvas& cv, int x, int y, int w, int h, const Plot& p)
{
	const Rgb black{0, 0, 0}, gridColor{225, 225, 225}, frameColor{90, 90, 90};
	const int s = std::max(1, p.fontScale), sBig = s + 1;
	const int th = cv.textHeight(s), thBig = cv.textHeight(sBig);

	double x0 = p.xMin, x1 = p.xMax, y0 = p.yMin, y1 = p.yMax, lo, hi;
	dataRange(p, true, lo, hi);
	if (!std::isfinite(x0)) x0 = lo;
	if (!std::isfinite(x1)) x1 = hi;
	dataRange(p, false, lo, hi);
	if (!std::isfinite(y0)) y0 = lo;
	if (!std::isfinite(y1)) y1 = hi;
	if (x1 <= x0) x1 = x0 + 1;
	if (y1 <= y0) y1 = y0 + 1;

	const std::vector<double> xt = niceTicks(x0, x1, 6), yt = niceTicks(y0, y1, 6);
	const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1, ys = yt.size() > 1 ? yt[1] - yt[0] : 1;
	int yLabelW = 0;
	for (double v : yt) yLabelW = std::max(yLabelW, cv.textWidth(tickLabel(v, ys), s));

	// layout: title on top, y label vertical at the left, tick labels, x label at the bottom
	Frame f;
	f.left = x + 8 + (p.yLabel.empty() ? 0 : thBig + 6) + yLabelW + 6;
	f.top = y + 8 + (p.title.empty() ? 0 : thBig + 8);
	f.right = x + w - 14;
	f.bottom = y + h - 8 - th - 6 - (p.xLabel.empty() ? 0 : thBig + 4);
	f.x0 = x0;
	f.x1 = x1;
	f.y0 = y0;
	f.y1 = y1;
	if (f.right - f.left < 20 || f.bottom - f.top < 20) return;

	if (p.grid) {
		for (double v : xt) cv.line(f.px(v), f.top, f.px(v), f.bottom, gridColor);
		for (double v : yt) cv.line(f.left, f.py(v), f.right, f.py(v), gridColor);
	}
	if (p.image.nx > 0) drawImage(cv, f, p.image);
	for (const PlotSeries& ser : p.series)
		if (!ser.band.empty()) drawBand(cv, f, ser);
	for (const PlotSeries& ser : p.series) drawSeries(cv, f, ser);

	// frame, ticks and labels on top of the data
	cv.line(f.left, f.top, f.right, f.top, frameColor);
	cv.line(f.left, f.bottom, f.right, f.bottom, frameColor);
	cv.line(f.left, f.top, f.left, f.bottom, frameColor);
	cv.line(f.right, f.top, f.right, f.bottom, frameColor);
	for (double v : xt) {
		const double px = f.px(v);
		cv.line(px, f.bottom, px, f.bottom - 5, frameColor);
		const std::string l = tickLabel(v, xs);
		cv.text(static_cast<int>(std::lround(px)) - cv.textWidth(l, s) / 2, f.bottom + 5, l, black, s);
	}
	for (double v : yt) {
		const double py = f.py(v);
		cv.line(f.left, py, f.left + 5, py, frameColor);
		const std::string l = tickLabel(v, ys);
		cv.text(f.left - 5 - cv.textWidth(l, s), static_cast<int>(std::lround(py)) - th / 2 + 1, l, black, s);
	}
	if (!p.title.empty())
		cv.text((f.left + f.right) / 2 - cv.textWidth(p.title, sBig) / 2, y + 8, p.title, black, sBig);
	if (!p.xLabel.empty())
		cv.text((f.left + f.right) / 2 - cv.textWidth(p.xLabel, sBig) / 2, f.bottom + 5 + th + 5, p.xLabel, black, sBig);
	if (!p.yLabel.empty())
		cv.textVertical(x + 8, (f.top + f.bottom) / 2 - cv.textWidth(p.yLabel, sBig) / 2, p.yLabel, black, sBig);

	// legend: one line per labelled series, a short line sample and the label, on a white box
	if (p.legend == LegendCorner::None) return;
	std::vector<const PlotSeries*> items;
	for (const PlotSeries& ser : p.series)
		if (!ser.label.empty()) items.push_back(&ser);
	if (items.empty()) return;
	int textW = 0;
	for (const PlotSeries* it : items) textW = std::max(textW, cv.textWidth(it->label, s));
	const int sample = 26, rowH = th + 4, boxW = 8 + sample + 6 + textW + 8, boxH = 6 + rowH * static_cast<int>(items.size()) + 2;
	const bool right = p.legend == LegendCorner::TopRight || p.legend == LegendCorner::BottomRight;
	const bool bottom = p.legend == LegendCorner::BottomLeft || p.legend == LegendCorner::BottomRight;
	const int bx = right ? f.right - 8 - boxW : f.left + 8;
	const int by = bottom ? f.bottom - 8 - boxH : f.top + 8;
	cv.fillRect(bx, by, bx + boxW, by + boxH, {255, 255, 255});
	cv.line(bx, by, bx + boxW, by, frameColor);
	cv.line(bx, by + boxH, bx + boxW, by + boxH, frameColor);
	cv.line(bx, by, bx, by + boxH, frameColor);
	cv.line(bx + boxW, by, bx + boxW, by + boxH, frameColor);
	for (std::size_t i = 0; i < items.size(); ++i) {
		const int ry = by + 6 + rowH * static_cast<int>(i);
		drawLegendSample(cv, bx + 8, ry + th / 2, *items[i], th);
		cv.text(bx + 8 + sample + 6, ry, items[i]->label, black, s);
	}
}

void drawLegendSample(Canvas& cv, int x, int cy, const PlotSeries& it, int th)
{
	const int sample = 26;
	if (!it.band.empty()) cv.fillRect(x, cy - 4, x + sample, cy + 4, tint(it.color, 0.78));
	if (it.marker != Marker::None) drawMarker(cv, x + sample / 2, cy, it.marker, std::min(it.markerSize, th / 2), it.color);
	if (it.thickness <= 0) return;  // markers only, or no sample at all
	if (it.dashed) {
		cv.line(x, cy, x + 9, cy, it.color, std::max(1, it.thickness));
		cv.line(x + 15, cy, x + sample, cy, it.color, std::max(1, it.thickness));
	} else {
		cv.line(x, cy, x + sample, cy, it.color, std::max(2, it.thickness));
	}
}

int drawLegendRows(Canvas& cv, int x, int y, int w, const std::vector<PlotSeries>& items, int fontScale)
{
	const int s = std::max(1, fontScale), th = cv.textHeight(s), rowH = th + 6, sample = 26, gap = 24;
	int cx = x, cy = y;
	bool any = false;
	for (const PlotSeries& it : items) {
		if (it.label.empty()) continue;
		const int itemW = sample + 6 + cv.textWidth(it.label, s);
		if (cx > x && cx + itemW > x + w) {
			cx = x;
			cy += rowH;
		}
		drawLegendSample(cv, cx, cy + th / 2, it, th);
		cv.text(cx + sample + 6, cy, it.label, {0, 0, 0}, s);
		cx += itemW + gap;
		any = true;
	}
	return any ? cy - y + rowH : 0;
}

}  // namespace wb
