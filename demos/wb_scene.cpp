// wb_scene: plates and roof sheets among box buildings in an atmospheric boundary-layer wind;
// plates fly from where they are placed, roof sheets stay on their fasteners until the roof
// pressure breaks them (demos/common/roof.h), then fly; they hit buildings, the ground and each
// other. The scene is the built-in town (options --model ... --dt) or a scene file (--config,
// demos/common/scene_config.h, docs/tools/scene.md). Writes one trajectory CSV per plate and
// sheet, the impact and sheet tables, a summary JSON and a picture rendered through Bullet's
// btIDebugDraw (demos/common/scene.h, debug_draw_renderer.h).
//
// Exit codes: 0 success (also --help, --version), 2 bad input or a simulation guard broken (one
// line on stderr naming the option or key, its value and the accepted range), 1 anything
// unexpected. Every file is written to a temporary and renamed; the files are written only after
// the whole run succeeded.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "atomic_file.h"
#include "canvas.h"
#include "cli.h"
#include "cli11_app.h"
#include "debug_draw_renderer.h"
#include "paraview_output.h"
#include "json.h"
#include "option_table.h"
#include "provenance.h"
#include "scene.h"
#include "scene_config.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

// the town: three box buildings; plates start from the roofs of the first two
std::vector<BuildingDef> town()
{
	BuildingDef a, b, c;
	a.center_W = btVector3(0, 4, 0);
	a.size = btVector3(10, 8, 10);   // 10 m along-wind, 8 m high, 10 m crosswind
	b.center_W = btVector3(22, 3, 12);
	b.size = btVector3(12, 6, 8);
	c.center_W = btVector3(42, 5, -2);
	c.size = btVector3(10, 10, 8);
	return {a, b, c};
}

// n plates above the roofs of buildings 0 and 1, 3 x 3 per roof and layer, with a fixed mix of
// orientations (pitch, roll, yaw); planar models get pitch about +Z only
std::vector<PlateDef> roofPlates(const std::vector<BuildingDef>& buildings, int n, bool planar)
{
	const double pitch[] = {0, 20, -15, 35, 10, -30, 50, 5, -45};
	const double roll[] = {0, 0, 25, -10, 40, 0, -20, 15, 0};
	const double yaw[] = {0, 30, -45, 60, 0, 90, 15, -30, 120};
	std::vector<PlateDef> plates;
	for (int k = 0; k < n; ++k)
	{
		const BuildingDef& b = buildings[std::size_t(k % 2)];
		const int slot = (k / 2) % 9, layer = k / 18;
		PlateDef p = defaultPlateDef();
		const double dx = (slot % 3 - 1) * 0.3 * b.size.x(), dz = (slot / 3 - 1) * 0.3 * b.size.z();
		p.x_WP = btVector3(b.center_W.x() + dx, b.roofHeight() + 1.0 + 1.5 * layer, b.center_W.z() + dz);
		const double deg = SIMD_PI / 180.0;
		const int m = k % 9;
		if (planar)
		{
			p.planar = true;
			p.q_WP = btQuaternion(btVector3(0, 0, 1), -pitch[m] * deg);
		}
		else
		{
			const btQuaternion qYaw(btVector3(0, 1, 0), yaw[m] * deg);
			const btQuaternion qRoll(btVector3(1, 0, 0), roll[m] * deg);
			const btQuaternion qPitch(btVector3(0, 0, 1), -pitch[m] * deg);
			p.q_WP = (qYaw * qRoll * qPitch).normalized();
		}
		plates.push_back(p);
	}
	return plates;
}

btVector3 colourOf(int i)
{
	static const btVector3 palette[] = {
		{0.85, 0.10, 0.10}, {0.10, 0.35, 0.85}, {0.05, 0.60, 0.20}, {0.90, 0.50, 0.00}, {0.55, 0.15, 0.70},
		{0.00, 0.65, 0.70}, {0.80, 0.20, 0.55}, {0.45, 0.45, 0.00}, {0.30, 0.20, 0.10}, {0.95, 0.75, 0.00},
		{0.20, 0.80, 0.55}, {0.40, 0.55, 1.00},
	};
	return palette[i % 12];
}

struct Bounds
{
	btVector3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
	void add(const btVector3& p)
	{
		lo.setMin(p);
		hi.setMax(p);
	}
};

// what the pictures show: buildings and every recorded position (thinned)
struct Content
{
	Bounds box;
	std::vector<btVector3> points;
};

// a sheet's path as drawn: its place while attached, from its failure to its first touch of the
// ground (or to now)
std::vector<btVector3> sheetPath(const Scene& scene, int i)
{
	const SheetRecord& rec = scene.sheetRecord(i);
	std::vector<btVector3> path;
	if (rec.failed)
		for (const TrajectoryRow& row : scene.sheetTrajectory(i))
			if (row.t >= rec.t_fail && (!rec.grounded || row.t <= rec.t_ground)) path.push_back(row.x_WP);
	path.push_back(rec.grounded ? rec.x_ground : scene.sheet(i).body()->getCenterOfMassPosition());
	return path;
}

Content sceneContent(const Scene& scene)
{
	Content c;
	for (const BuildingDef& b : scene.def().buildings)
		for (int k = 0; k < 8; ++k)
		{
			const btVector3 p = b.center_W + 0.5 * btVector3(k & 1 ? b.size.x() : -b.size.x(), k & 2 ? b.size.y() : -b.size.y(),
			                                                 k & 4 ? b.size.z() : -b.size.z());
			c.points.push_back(p);
			c.box.add(p);
		}
	for (int i = 0; i < scene.plateCount(); ++i)
	{
		const auto& rows = scene.trajectory(i);
		const std::size_t stride = std::max<std::size_t>(1, rows.size() / 200);
		for (std::size_t k = 0; k < rows.size(); k += stride)
		{
			c.points.push_back(rows[k].x_WP);
			c.box.add(rows[k].x_WP);
		}
		if (!rows.empty()) c.box.add(rows.back().x_WP);
	}
	for (int r = 0; r < int(scene.def().roofs.size()); ++r)
	{
		const RoofGeometry& g = scene.roofGeometryOf(r);
		const btVector3 ridge(g.x_ridge, g.y_ridge, g.z_min);
		c.points.push_back(ridge);
		c.box.add(ridge);
	}
	for (int i = 0; i < scene.sheetCount(); ++i)
	{
		const std::vector<btVector3> path = sheetPath(scene, i);
		const std::size_t stride = std::max<std::size_t>(1, path.size() / 200);
		for (std::size_t k = 0; k < path.size(); k += stride)
		{
			c.points.push_back(path[k]);
			c.box.add(path[k]);
		}
		c.points.push_back(path.back());
		c.box.add(path.back());
	}
	c.box.lo.setY(0);
	// a margin, rounded outwards to the 5 m ground grid
	c.box.lo -= btVector3(3, 0, 3);
	c.box.hi += btVector3(3, 1, 3);
	c.box.lo.setX(5 * std::floor(c.box.lo.x() / 5));
	c.box.lo.setZ(5 * std::floor(c.box.lo.z() / 5));
	c.box.hi.setX(5 * std::ceil(c.box.hi.x() / 5));
	c.box.hi.setZ(5 * std::ceil(c.box.hi.z() / 5));
	// the ground rectangle's corners and the tips of the axes drawn at its near corner
	for (int k = 0; k < 4; ++k)
		c.points.push_back(btVector3(k & 1 ? c.box.hi.x() : c.box.lo.x(), 0, k & 2 ? c.box.hi.z() : c.box.lo.z()));
	c.points.push_back(btVector3(c.box.lo.x() - 1, 6.5, c.box.hi.z() + 1));
	c.points.push_back(btVector3(c.box.lo.x() - 1, 0, c.box.hi.z() + 6.5));
	return c;
}

// a pinhole camera from `direction` (towards the eye) whose picture of the content fills
// `fill` of the canvas: a few fixed-point passes over target offset and distance
CameraDef fitCamera(const Canvas& cv, const Content& c, const btVector3& direction, double fovDeg, double fill)
{
	CameraDef cam;
	cam.fov_y_deg = fovDeg;
	cam.target = 0.5 * (c.box.lo + c.box.hi);
	double dist = (c.box.hi - c.box.lo).length() / std::tan(0.5 * fovDeg * SIMD_PI / 180.0);
	for (int pass = 0; pass < 25; ++pass)
	{
		cam.eye = cam.target + direction.normalized() * dist;
		Canvas probe(cv.width(), cv.height());
		DebugDrawRenderer dd(probe, cam);
		double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
		for (const btVector3& p : c.points)
		{
			double px, py;
			if (!dd.project(p, px, py)) continue;
			x0 = std::min(x0, px);
			x1 = std::max(x1, px);
			y0 = std::min(y0, py);
			y1 = std::max(y1, py);
		}
		// move the target so the content is centred, then scale the distance to the wanted fill
		const btVector3 fwd = (cam.target - cam.eye).normalized();
		const btVector3 right = fwd.cross(cam.up).normalized(), up = right.cross(fwd);
		const double f = 0.5 * cv.height() / std::tan(0.5 * fovDeg * SIMD_PI / 180.0);
		const double dx = 0.5 * (x0 + x1) - 0.5 * (cv.width() - 1), dy = 0.5 * (y0 + y1) - 0.5 * (cv.height() - 1);
		cam.target += (right * dx - up * dy) * (dist / f);
		const double scale = std::max((x1 - x0) / (fill * cv.width()), (y1 - y0) / (fill * cv.height()));
		dist *= std::max(0.5, std::min(2.0, std::sqrt(scale)));
	}
	cam.eye = cam.target + direction.normalized() * dist;
	return cam;
}

// copies `src` into `dst` with its top-left corner at (x, y), with a 1 px frame
void blit(Canvas& dst, const Canvas& src, int x, int y, Rgb frame)
{
	for (int j = 0; j < src.height(); ++j)
		for (int i = 0; i < src.width(); ++i) dst.set(x + i, y + j, src.get(i, j));
	dst.line(x, y, x + src.width() - 1, y, frame);
	dst.line(x, y + src.height() - 1, x + src.width() - 1, y + src.height() - 1, frame);
	dst.line(x, y, x, y + src.height() - 1, frame);
	dst.line(x + src.width() - 1, y, x + src.width() - 1, y + src.height() - 1, frame);
}

// draws the scene into one view: ground grid, axes, buildings, paths, start and impact
// markers, final plate outlines
void drawScene(const Scene& scene, Canvas& cv, DebugDrawRenderer& dd, const Bounds& box, bool labels)
{
	// ground grid every 5 m
	const btVector3 grid(0.82, 0.82, 0.80);
	const double g0x = 5 * std::floor(box.lo.x() / 5), g1x = 5 * std::ceil(box.hi.x() / 5);
	const double g0z = 5 * std::floor(box.lo.z() / 5), g1z = 5 * std::ceil(box.hi.z() / 5);
	dd.setLineThickness(1);
	for (double x = g0x; x <= g1x + 1e-9; x += 5) dd.drawLine(btVector3(x, 0, g0z), btVector3(x, 0, g1z), grid);
	for (double z = g0z; z <= g1z + 1e-9; z += 5) dd.drawLine(btVector3(g0x, 0, z), btVector3(g1x, 0, z), grid);

	// world axes at the near grid corner, 5 m long
	const btVector3 o(g0x, 0, g1z);
	dd.setLineThickness(2);
	dd.drawLine(o, o + btVector3(5, 0, 0), btVector3(0.8, 0, 0));
	dd.drawLine(o, o + btVector3(0, 5, 0), btVector3(0, 0.6, 0));
	dd.drawLine(o, o + btVector3(0, 0, 5), btVector3(0, 0, 0.8));
	if (labels)
	{
		dd.setTextColor(btVector3(0, 0, 0));
		dd.draw3dText(o + btVector3(5.5, 0, 0), "X (wind)");
		dd.draw3dText(o + btVector3(0, 5.8, 0), "Y");
		dd.draw3dText(o + btVector3(0, 0, 5.8), "Z");
	}

	// buildings: Bullet's drawBox through our drawLine
	const btVector3 wall(0.25, 0.25, 0.32);
	for (std::size_t k = 0; k < scene.def().buildings.size(); ++k)
	{
		const BuildingDef& b = scene.def().buildings[k];
		dd.setLineThickness(2);
		dd.drawBox(b.center_W - 0.5 * b.size, b.center_W + 0.5 * b.size, wall);
		if (labels)
		{
			dd.setTextColor(wall);
			dd.draw3dText(b.center_W + btVector3(-0.5 * b.size.x(), 0.5 * b.size.y() + 1.5, 0.5 * b.size.z()),
			              ("building " + std::to_string(k)).c_str());
		}
	}

	// roofs: eaves, ridge and gable ends of the attic prism
	for (int r = 0; r < int(scene.def().roofs.size()); ++r)
	{
		const RoofGeometry& g = scene.roofGeometryOf(r);
		dd.setLineThickness(2);
		for (double z : {g.z_min, g.z_max})
		{
			const btVector3 e0(g.x_eave0, g.y_eave, z), e1(g.x_eave1, g.y_eave, z), top(g.x_ridge, g.y_ridge, z);
			dd.drawLine(e0, top, wall);
			dd.drawLine(top, e1, wall);
		}
		dd.drawLine(btVector3(g.x_ridge, g.y_ridge, g.z_min), btVector3(g.x_ridge, g.y_ridge, g.z_max), wall);
	}
	// roof sheets: attached ones grey; failed ones coloured, with their path from the failure on
	for (int i = 0; i < scene.sheetCount(); ++i)
	{
		const SheetRecord& rec = scene.sheetRecord(i);
		const btVector3 c = rec.failed ? colourOf(scene.plateCount() + i) : btVector3(0.55, 0.55, 0.60);
		const Plate& p = scene.sheet(i);
		if (rec.failed)
		{
			const std::vector<btVector3> path = sheetPath(scene, i);
			dd.setLineThickness(2);
			dd.drawPolyline(path, c);
			if (rec.grounded)
			{
				dd.drawMarker(rec.x_ground, btVector3(0, 0, 0), 5.5);
				dd.drawMarker(rec.x_ground, c, 3.5);
			}
			continue;
		}
		dd.setLineThickness(1);
		const btVector3 half(0.5 * p.geometry().length, 0.5 * p.geometry().thickness, 0.5 * p.geometry().width);
		dd.drawBox(-half, half, p.body()->getCenterOfMassTransform(), c);
	}

	// paths, open circles at the start, discs at the first impact, the plates at the end
	for (int i = 0; i < scene.plateCount(); ++i)
	{
		const btVector3 c = colourOf(i);
		const auto& rows = scene.trajectory(i);
		std::vector<btVector3> path;
		const std::size_t stride = std::max<std::size_t>(1, rows.size() / 3000);
		for (std::size_t k = 0; k < rows.size(); k += stride) path.push_back(rows[k].x_WP);
		if (!rows.empty()) path.push_back(rows.back().x_WP);
		dd.setLineThickness(2);
		dd.drawPolyline(path, c);
		double px, py;
		if (!path.empty() && dd.project(path.front(), px, py))
		{
			cv.circle(px, py, 4.5, DebugDrawRenderer::toRgb(c));
			cv.circle(px, py, 3.5, DebugDrawRenderer::toRgb(c));
		}
		const ImpactRecord& imp = scene.impact(i);
		if (imp.happened)
		{
			dd.drawMarker(imp.x_WP, btVector3(0, 0, 0), 5.5);
			dd.drawMarker(imp.x_WP, c, 3.5);
		}
		dd.setLineThickness(1);
		const Plate& p = scene.plate(i);
		const btVector3 half(0.5 * p.geometry().length, 0.5 * p.geometry().thickness, 0.5 * p.geometry().width);
		dd.drawBox(-half, half, p.body()->getCenterOfMassTransform(), c);
	}
}

// numbered axes of the plan view: x along the grid's far edge (+Z, the bottom of the view), z
// along its upwind edge, every 10 or 20 m (x) and 5 or 10 m (z), on grid lines
void drawPlanAxes(Canvas& cv, DebugDrawRenderer& dd, const Bounds& box)
{
	const Rgb ink{60, 60, 60};
	const double extentX = box.hi.x() - box.lo.x(), extentZ = box.hi.z() - box.lo.z();
	const double stepX = extentX > 100 ? 20 : 10, stepZ = extentZ > 40 ? 10 : 5;
	char buf[32];
	double px, py;
	int labelW = 0;
	for (double x = stepX * std::ceil(box.lo.x() / stepX); x <= box.hi.x() + 1e-9; x += stepX)
	{
		if (!dd.project(btVector3(x, 0, box.hi.z()), px, py)) continue;
		cv.line(px, py, px, py + 4, ink);
		std::snprintf(buf, sizeof buf, "%g", x + 0.0);  // + 0.0: no "-0"
		cv.text(int(px) - cv.textWidth(buf) / 2, int(py) + 6, buf, ink);
	}
	for (double z = stepZ * std::ceil(box.lo.z() / stepZ); z <= box.hi.z() + 1e-9; z += stepZ)
	{
		if (!dd.project(btVector3(box.lo.x(), 0, z), px, py)) continue;
		cv.line(px - 4, py, px, py, ink);
		std::snprintf(buf, sizeof buf, "%g", z + 0.0);
		cv.text(int(px) - 6 - cv.textWidth(buf), int(py) - 4, buf, ink);
		labelW = std::max(labelW, cv.textWidth(buf));
	}
	if (dd.project(btVector3(box.hi.x(), 0, box.hi.z()), px, py)) cv.text(int(px) + 8, int(py) + 6, "x [m]", ink);
	if (dd.project(btVector3(box.lo.x(), 0, 0.5 * (box.lo.z() + box.hi.z())), px, py))
		cv.textVertical(int(px) - 10 - labelW - cv.textHeight(), int(py) - cv.textWidth("z [m]") / 2, "z [m]", ink);
}

// the picture, stacked: a perspective view on top, then orthographic plan and elevation views
// at full width (wind-borne paths are long along X), title, legend and scale notes
Canvas picture(Scene& scene, const std::string& title, const std::vector<std::string>& notes)
{
	const Rgb paper{250, 250, 247}, frame{150, 150, 150}, ink{20, 20, 20}, note{90, 90, 90};
	const Content content = sceneContent(scene);
	const Bounds& b = content.box;
	const double extentX = b.hi.x() - b.lo.x(), extentZ = b.hi.z() - b.lo.z(), extentY = b.hi.y() - b.lo.y();
	const int W = 1500, top = 32, vw = W - 10, legendW = 340, pw = vw - legendW - 6;
	// the perspective view gets the height its content needs (and the legend's), at most 640 px
	const int legendH = (scene.plateCount() + scene.sheetCount() + 6) * 13 + 24;
	int perspH = 640;
	const btVector3 viewDir(-0.35, 0.5, 1.0);
	{
		Canvas probe(pw, perspH);
		DebugDrawRenderer dd(probe, fitCamera(probe, content, viewDir, 36, 0.94));
		double y0 = 1e300, y1 = -1e300;
		for (const btVector3& p : content.points)
		{
			double px, py;
			if (!dd.project(p, px, py)) continue;
			y0 = std::min(y0, py);
			y1 = std::max(y1, py);
		}
		perspH = std::max({360, std::min(legendH, 640), std::min(perspH, int(y1 - y0) + 60)});
	}
	auto heightFor = [&](double extent, int lo, int hi) {
		return std::max(lo, std::min(hi, int(extent / extentX * vw * 1.1) + 40));
	};
	const int ph = heightFor(extentZ, 140, 420), eh = heightFor(extentY, 110, 320);
	const int H = top + 5 + perspH + 8 + ph + 8 + eh + 5;
	Canvas cv(W, H, paper);

	// perspective: from upwind, the +Z side and above
	Canvas persp(pw, perspH, paper);
	const CameraDef cam = fitCamera(persp, content, viewDir, 36, 0.94);
	DebugDrawRenderer dd(persp, cam);
	drawScene(scene, persp, dd, content.box, true);
	blit(cv, persp, 5, top + 5, frame);

	// plan (looking down, X right, +Z down) and elevation (from +Z, X right, Y up), each with its
	// own scale, the content filling 1/1.06 of the view
	const btVector3 centre = 0.5 * (b.lo + b.hi);
	const double mPerPxPlan = 1.06 * std::max(extentX / vw, extentZ / (ph - 36));
	const double mPerPxElev = 1.06 * std::max(extentX / vw, extentY / (eh - 36));
	const double radius = (b.hi - b.lo).length() + 10;
	CameraDef plan;
	plan.orthographic = true;
	plan.ortho_height = mPerPxPlan * ph;
	plan.target = centre;
	plan.eye = centre + btVector3(0, radius, 0);
	plan.up = btVector3(0, 0, -1);
	CameraDef elev = plan;
	elev.ortho_height = mPerPxElev * eh;
	elev.target = btVector3(centre.x(), 0.5 * extentY, centre.z());
	elev.eye = elev.target + btVector3(0, 0, radius);
	elev.up = btVector3(0, 1, 0);
	Canvas planView(vw, ph, paper), elevView(vw, eh, paper);
	DebugDrawRenderer dp(planView, plan), de(elevView, elev);
	drawScene(scene, planView, dp, content.box, false);
	drawPlanAxes(planView, dp, content.box);
	drawScene(scene, elevView, de, content.box, false);
	char buf[160];
	std::snprintf(buf, sizeof buf, "plan (from above): X right, Z down; grid 5 m; 1 px = %.3f m", mPerPxPlan);
	planView.text(6, 5, buf, ink);
	std::snprintf(buf, sizeof buf, "elevation (from +Z): X right, Y up; 1 px = %.3f m", mPerPxElev);
	elevView.text(6, 5, buf, ink);
	blit(cv, planView, 5, top + 5 + perspH + 8, frame);
	blit(cv, elevView, 5, top + 5 + perspH + 8 + ph + 8, frame);

	// title and legend (right of the perspective view)
	cv.fillRect(0, 0, W - 1, top - 2, Rgb{228, 230, 238});
	cv.text(10, title.size() <= 90 ? 8 : 12, title, Rgb{0, 0, 0}, title.size() <= 90 ? 2 : 1);
	const int rowH = 13, lx = 5 + pw + 6 + 10;
	int ly = top + 15;
	const int bottom = top + perspH - rowH;
	if (scene.plateCount() > 0)
	{
		const int legendRows = std::min(scene.plateCount(), std::max(0, (perspH - 60) / rowH - (scene.sheetCount() ? 6 : 0)));
		cv.text(lx, ly, "plates: o start  * first impact  box: at end", note);
		ly += rowH;
		cv.text(lx, ly, "plate  t [s]  speed [m/s]  KE [J]  hit", note);
		ly += rowH + 2;
		for (int i = 0; i < legendRows; ++i, ly += rowH)
		{
			const Rgb c = DebugDrawRenderer::toRgb(colourOf(i));
			cv.fillRect(lx, ly + 1, lx + 16, ly + 6, c);
			const ImpactRecord& imp = scene.impact(i);
			if (imp.happened)
				std::snprintf(buf, sizeof buf, "%2d %6.2f %8.1f %9.0f   %s", i, imp.t, imp.speed, imp.kinetic_energy,
				              hitKindName(scene.hitKind(i)));
			else
				std::snprintf(buf, sizeof buf, "%2d   no impact", i);
			cv.text(lx + 22, ly, buf, ink);
		}
		if (legendRows < scene.plateCount())
		{
			cv.text(lx, ly, "(" + std::to_string(scene.plateCount() - legendRows) + " more in scene_impacts.csv)", note);
			ly += rowH;
		}
		ly += 8;
	}
	if (scene.sheetCount() > 0)
	{
		int failed = 0;
		for (int i = 0; i < scene.sheetCount(); ++i) failed += scene.sheetRecord(i).failed;
		std::snprintf(buf, sizeof buf, "roof sheets: %d, failed %d (grey: attached; * ground)", scene.sheetCount(), failed);
		cv.text(lx, ly, buf, note);
		ly += rowH;
		cv.text(lx, ly, "sheet zone Cp  fails t [s] U [m/s]  ground x [m]", note);
		ly += rowH + 2;
		int shown = 0;
		for (int i = 0; i < scene.sheetCount() && ly < bottom - 3 * rowH; ++i)
		{
			const SheetRecord& r = scene.sheetRecord(i);
			if (!r.failed) continue;
			const Rgb c = DebugDrawRenderer::toRgb(colourOf(scene.plateCount() + i));
			cv.fillRect(lx, ly + 1, lx + 16, ly + 6, c);
			char landed[48] = "   not yet";
			if (r.grounded) std::snprintf(landed, sizeof landed, "%7.1f", r.x_ground.x());
			std::snprintf(buf, sizeof buf, "%3d  %s %5.2f %7.2f %6.1f  %s", i, roofZoneName(r.zone), r.cp_net, r.t_fail, r.u_fail, landed);
			cv.text(lx + 22, ly, buf, ink);
			ly += rowH;
			++shown;
		}
		if (shown < failed)
		{
			cv.text(lx, ly, "(" + std::to_string(failed - shown) + " more in scene_sheets.csv)", note);
			ly += rowH;
		}
		ly += 8;
	}
	// the scene in words, as far as there is room
	const auto& buildings = scene.def().buildings;
	for (std::size_t k = 0; k < buildings.size() && ly < bottom; ++k, ly += rowH)
	{
		const BuildingDef& bd = buildings[k];
		std::snprintf(buf, sizeof buf, "building %zu: %gx%gx%g m at x=%g z=%g", k, bd.size.x(), bd.size.y(), bd.size.z(),
		              bd.center_W.x(), bd.center_W.z());
		cv.text(lx, ly, buf, note);
	}
	for (const std::string& line : notes)
		if (ly < bottom)
		{
			cv.text(lx, ly, line, note);
			ly += rowH;
		}
	return cv;
}

bool isDirectory(const std::string& path)
{
	struct stat st;
	return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// the built-in town's options (without --config) and the output folder
struct SceneOptions
{
	std::string config;
	std::string model = "qs3d";
	double wind = 35.0;
	long plates = 12;
	double duration = 8.0;
	double dt = 1e-3;
	std::string out = ".";
	std::string pvd;
};

void visitSceneOptions(OptionVisitor& v, SceneOptions& o)
{
	v.group("Scene file", "");
	v.inputFile({"config", "config", "FILE", "", "scene file (TOML): buildings, plates, roofs, wind, duration, dt, outputs",
	             "see docs/tools/scene.md; without it the built-in town below"},
	            o.config);
	v.group("Built-in town (without --config; --duration and --dt also replace a file's values)", "");
	v.choice({"model", "model", "M", "", "force model"}, o.model, forceModelNames());
	v.number({"wind", "wind", "U", "m/s", "mean wind speed at 10 m height, power law exponent 0.14"}, o.wind, Range{0, 100, false, true});
	v.integer({"plates", "plates", "N", "", "number of plates above the roofs of buildings 0 and 1"}, o.plates, 1, 100);
	v.number({"duration", "duration", "S", "s", "simulated time"}, o.duration, Range{0, 600, false, true});
	// |omega| dt < pi/4 with omega <= 4 U / L (omega* <= 4) at U up to 100 m/s needs dt < 2 ms; the
	// bound is stated as 5 ms and the plugin's guard stops a run that breaks it
	v.number({"dt", "dt", "DT", "s", "Bullet step"}, o.dt, Range{0, kSceneMaxDt, false, true});
	v.group("Output", "");
	v.text({"out", "", "DIR", "", "existing output directory"}, o.out);
	v.text({"pvd", "", "DIR", "", "ParaView folder (created; its parent must exist)",
	        "bodies.pvd + bodies_NNNNNN.vtp every 0.05 s (plates and roof sheets) and trajectories.vtp; \"\": none"},
	       o.pvd);
}

// the built-in town as a scene configuration
SceneConfig builtInTown(const SceneOptions& o)
{
	SceneConfig c;
	SceneDef& def = c.def;
	def.buildings = town();
	def.model = o.model;
	def.plates = roofPlates(def.buildings, int(o.plates), makeForceModel(o.model)->planar());
	def.wind.kind = SceneWind::Kind::PowerLaw;
	def.wind.power_law.u_ref = o.wind;
	def.wind.power_law.y_ref = 10.0;
	def.wind.power_law.exponent = 0.14;
	def.dt = o.dt;
	def.record_every = std::max(1L, long(std::lround(0.005 / o.dt)));  // rows every ~5 ms
	c.duration = o.duration;
	c.outputs.record_interval = def.record_every * o.dt;
	return c;
}

std::string windText(const SceneWind& w)
{
	char buf[160];
	if (w.kind == SceneWind::Kind::Uniform)
		std::snprintf(buf, sizeof buf, "uniform wind %g m/s", w.uniform_W.length());
	else if (w.kind == SceneWind::Kind::PowerLaw)
		std::snprintf(buf, sizeof buf, "power-law wind %g m/s at %g m (a = %g)", w.power_law.u_ref, w.power_law.y_ref, w.power_law.exponent);
	else
		std::snprintf(buf, sizeof buf, "log-law wind %g m/s at %g m (z0 = %g m)", w.log_law.u_ref, w.log_law.y_ref, w.log_law.z0);
	std::string text = buf;
	if (w.ramp > 0)
	{
		std::snprintf(buf, sizeof buf, ", ramped at %g m/s^2", w.ramp);
		text += buf;
	}
	return text;
}

Json vectorJson(const btVector3& v)
{
	Json a = Json::array();
	a.push(double(v.x()));
	a.push(double(v.y()));
	a.push(double(v.z()));
	return a;
}

// the summary: the run, first impacts of the plates, and every sheet's failure and landing
Json sceneSummary(const Scene& scene, const SceneConfig& c, const std::string& configPath)
{
	Json s = Json::object();
	s.set("config", configPath.empty() ? Json() : Json(configPath));
	s.set("model", c.def.model);
	s.set("wind", windText(c.def.wind));
	s.set("dt", c.def.dt);
	s.set("duration", scene.time());
	s.set("steps", Json(scene.steps()));
	int hits[4] = {0, 0, 0, 0};
	for (int i = 0; i < scene.plateCount(); ++i) ++hits[int(scene.hitKind(i))];
	Json plates = Json::object();
	plates.set("count", scene.plateCount());
	Json first = Json::object();
	for (HitKind k : {HitKind::Ground, HitKind::Building, HitKind::Plate, HitKind::None}) first.set(hitKindName(k), hits[int(k)]);
	plates.set("first_impacts", first);
	s.set("plates", plates);
	Json sheets = Json::array();
	int failed = 0, landed = 0, grounded = 0;
	for (int i = 0; i < scene.sheetCount(); ++i)
	{
		const SheetRecord& r = scene.sheetRecord(i);
		const SheetDef& d = c.def.roofs[std::size_t(r.roof)].sheets[std::size_t(r.index)];
		Json j = Json::object();
		j.set("sheet", i);
		j.set("roof", r.roof);
		j.set("index", r.index);
		j.set("face", d.face == 0 ? "windward" : "leeward");
		j.set("zone", roofZoneName(r.zone));
		j.set("cp_net", r.cp_net);
		j.set("area", r.area);
		j.set("strength", r.strength);
		j.set("fasteners", Json(r.capacities.size()));
		j.set("fasteners_broken", r.fasteners_broken);
		j.set("failed", Json(r.failed));
		j.set("t_fail", r.failed ? Json(r.t_fail) : Json());
		j.set("u_fail", r.failed ? Json(r.u_fail) : Json());
		j.set("x_fail", r.failed ? vectorJson(r.x_fail) : Json());
		const ImpactRecord& imp = scene.sheetImpact(i);
		j.set("landed", Json(imp.happened));
		j.set("t_land", imp.happened ? Json(imp.t) : Json());
		j.set("x_land", imp.happened ? vectorJson(imp.x_WP) : Json());
		j.set("hit", hitKindName(scene.sheetHitKind(i)));
		j.set("impact_speed", imp.happened ? Json(imp.speed) : Json());
		j.set("kinetic_energy", imp.happened ? Json(imp.kinetic_energy) : Json());
		j.set("grounded", Json(r.grounded));
		j.set("t_ground", r.grounded ? Json(r.t_ground) : Json());
		j.set("x_ground", r.grounded ? vectorJson(r.x_ground) : Json());
		failed += r.failed;
		landed += imp.happened;
		grounded += r.grounded;
		sheets.push(j);
	}
	Json roof = Json::object();
	roof.set("count", scene.sheetCount());
	roof.set("failed", failed);
	roof.set("landed", landed);
	roof.set("grounded", grounded);
	roof.set("sheets", sheets);
	s.set("roof_sheets", roof);
	return s;
}

// every output of a run, in memory (name in --out, bytes); the one place that decides what a run writes
std::vector<std::pair<std::string, std::string>> sceneFiles(Scene& scene, const SceneConfig& c, const std::string& configPath,
                                                            const std::string& commandLine)
{
	std::vector<std::pair<std::string, std::string>> files;
	if (c.outputs.trajectories)
	{
		char name[64];
		for (int i = 0; i < scene.plateCount(); ++i)
		{
			std::snprintf(name, sizeof name, "scene_plate_%02d.csv", i);
			files.emplace_back(name, sceneTrajectoryCsv(scene.trajectory(i)));
		}
		for (int i = 0; i < scene.sheetCount(); ++i)
		{
			std::snprintf(name, sizeof name, "scene_sheet_%02d.csv", i);
			files.emplace_back(name, sceneTrajectoryCsv(scene.sheetTrajectory(i)));
		}
		files.emplace_back("scene.json", sceneDescriptionJson(scene));
	}
	files.emplace_back("scene_impacts.csv", impactTableCsv(scene));
	if (scene.sheetCount() > 0) files.emplace_back("scene_sheets.csv", sheetTableCsv(scene));
	Json summary = sceneSummary(scene, c, configPath);
	recordProvenance(summary, commandLine);
	files.emplace_back("scene_summary.json", summary.dump(2));
	if (c.outputs.picture)
	{
		int failed = 0;
		for (int i = 0; i < scene.sheetCount(); ++i) failed += scene.sheetRecord(i).failed;
		char title[240];
		std::string what = std::to_string(scene.plateCount()) + " plates";
		if (scene.sheetCount() > 0)
			what = std::to_string(scene.sheetCount()) + " roof sheets (" + std::to_string(failed) + " failed)" +
			       (scene.plateCount() > 0 ? ", " + what : std::string());
		std::snprintf(title, sizeof title, "wb_scene: %s, model %s, %s, t = %g s", what.c_str(), c.def.model.c_str(),
		              windText(c.def.wind).c_str(), scene.time());
		std::vector<std::string> notes;
		char line[160];
		if (scene.plateCount() > 0 && configPath.empty())
		{
			const Plate& p0 = scene.plate(0);
			std::snprintf(line, sizeof line, "plates %gx%gx%g m, %g kg, at rest 1 m", p0.geometry().length, p0.geometry().width,
			              p0.geometry().thickness, p0.mass());
			notes.push_back(line);
			notes.push_back("above roofs 0 and 1");
		}
		for (const RoofDef& r : c.def.roofs)
		{
			std::snprintf(line, sizeof line, "roof on building %d: pitch %g deg, cpi %+g; EN 1991-1-4 Table 7.4a", r.building, r.pitch_deg, r.cpi);
			notes.push_back(line);
		}
		std::snprintf(line, sizeof line, "dt = %g s", c.def.dt);
		notes.push_back(line);
		files.emplace_back("scene.png", picture(scene, title, notes).encodePng());
	}
	return files;
}

int run(int argc, char** argv)
{
	CLI::App app("Plates and roof sheets among box buildings in an atmospheric boundary-layer wind along +X:\n"
	             "the built-in town (plates above two roofs) or the scene of a file (--config). Writes trajectory\n"
	             "CSVs, the impact and roof-sheet tables, a summary JSON and a picture into --out. SI units, world\n"
	             "axes X along-wind, Y up, Z crosswind. Bad input exits with status 2 and one line on stderr.",
	             "wb_scene");
	setupToolApp(app, std::string("wb_scene ") + windborneVersion());
	SceneOptions o;
	Cli11Options options(app);
	visitSceneOptions(options, o);
	if (!parseToolCommandLine(app, argc, argv, std::cout)) return 0;
	const std::string commandLine = commandLineText(argc, argv);
	if (!o.config.empty())
		for (const char* name : {"--model", "--wind", "--plates"})
			if (app.count(name) > 0)
				throw InputError(std::string(name) + " cannot be combined with --config: the scene file sets it");
	if (o.out.empty() || !isDirectory(o.out)) throw InputError("--out = '" + o.out + "' is not an existing directory");
	if (!o.pvd.empty()) checkParaViewFolder(o.pvd);

	SceneConfig c = o.config.empty() ? builtInTown(o) : readSceneConfig(o.config);
	// --duration and --dt given with --config replace the file's values
	if (!o.config.empty() && app.count("--duration") > 0) c.duration = o.duration;
	if (!o.config.empty() && app.count("--dt") > 0)
	{
		c.def.dt = o.dt;
		c.def.record_every = std::max(1L, long(std::lround(c.outputs.record_interval / o.dt)));
		validate(c.def);
	}
	Scene scene(c.def);
	try
	{
		scene.runUntil(c.duration);
	}
	catch (const SimulationError& e)
	{
		throw InputError("dt = " + formatNumber(c.def.dt) + " s: the simulation stopped: " + e.what() + " (use a smaller dt)");
	}

	// everything is computed before any file appears; each file is atomic
	const auto files = sceneFiles(scene, c, o.config, commandLine);
	for (const auto& f : files) writeFileAtomically(o.out + "/" + f.first, f.second);
	if (!o.pvd.empty()) writeSceneParaView(scene, o.pvd, 0.05);

	int hits[4] = {0, 0, 0, 0};
	for (int i = 0; i < scene.plateCount(); ++i) ++hits[int(scene.hitKind(i))];
	int failed = 0;
	for (int i = 0; i < scene.sheetCount(); ++i) failed += scene.sheetRecord(i).failed;
	std::cout << "wb_scene: " << scene.plateCount() << " plates, " << scene.sheetCount() << " roof sheets (" << failed << " failed), "
	          << scene.steps() << " steps of " << c.def.dt << " s; first impacts of the plates: ground " << hits[1] << ", building "
	          << hits[2] << ", plate " << hits[3] << ", none " << hits[0] << "; wrote " << files.size() << " files to " << o.out << "\n";
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_scene", run, argc, argv);
}
