// wb_scene: plates released from the roofs of box buildings in an atmospheric boundary-layer
// wind; they fly, hit buildings, the ground and each other. Writes one trajectory CSV per plate,
// an impact table and a picture rendered through Bullet's btIDebugDraw (demos/common/scene.h,
// debug_draw_renderer.h).
//
// wb_scene --version prints the version and exits.
// Exit codes: 0 success (also --help, --version), 2 bad input or a simulation guard broken (one line on stderr naming the
// option, its value and the accepted range), 1 anything unexpected. Every file is written to a
// temporary and renamed; the files are written only after the whole run succeeded.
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
#include "debug_draw_renderer.h"
#include "provenance.h"
#include "scene.h"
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

// the picture, stacked: a perspective view on top, then orthographic plan and elevation views
// at full width (wind-borne paths are long along X), title, legend and scale notes
Canvas picture(Scene& scene, const std::string& title)
{
	const Rgb paper{250, 250, 247}, frame{150, 150, 150}, ink{20, 20, 20}, note{90, 90, 90};
	const Content content = sceneContent(scene);
	const Bounds& b = content.box;
	const double extentX = b.hi.x() - b.lo.x(), extentZ = b.hi.z() - b.lo.z(), extentY = b.hi.y() - b.lo.y();
	const int W = 1500, top = 32, vw = W - 10, legendW = 340, pw = vw - legendW - 6;
	// the perspective view gets the height its content needs (and the legend's), at most 640 px
	const int legendH = (scene.plateCount() + 3) * 13 + 24;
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
	cv.text(10, 8, title, Rgb{0, 0, 0}, 2);
	const int rowH = 13, lx = 5 + pw + 6 + 10;
	int ly = top + 15;
	const int legendRows = std::min(scene.plateCount(), (perspH - 60) / rowH);
	cv.text(lx, ly, "o start  * first impact  box: at end", note);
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
		cv.text(lx, ly, "(" + std::to_string(scene.plateCount() - legendRows) + " more in scene_impacts.csv)", note);
	// the scene in words, as far as there is room
	ly += rowH + 8;
	const auto& buildings = scene.def().buildings;
	for (std::size_t k = 0; k < buildings.size() && ly < top + perspH - rowH; ++k, ly += rowH)
	{
		const BuildingDef& bd = buildings[k];
		std::snprintf(buf, sizeof buf, "building %zu: %gx%gx%g m at x=%g z=%g", k, bd.size.x(), bd.size.y(), bd.size.z(),
		              bd.center_W.x(), bd.center_W.z());
		cv.text(lx, ly, buf, note);
	}
	if (scene.plateCount() > 0 && ly < top + perspH - 2 * rowH)
	{
		const Plate& p0 = scene.plate(0);
		std::snprintf(buf, sizeof buf, "plates %gx%gx%g m, %g kg, at rest 1 m", p0.geometry().length, p0.geometry().width,
		              p0.geometry().thickness, p0.mass());
		cv.text(lx, ly, buf, note);
		ly += rowH;
		std::snprintf(buf, sizeof buf, "above roofs 0 and 1; dt = %g s", scene.def().dt);
		cv.text(lx, ly, buf, note);
	}
	return cv;
}

bool isDirectory(const std::string& path)
{
	struct stat st;
	return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

int run(int argc, char** argv)
{
	CommandLine cli("wb_scene", "plates from building roofs in a power-law wind: trajectories, impacts, picture");
	cli.option("model", "M", "force model: none, qs1, qs2, qs3d (default qs3d)");
	cli.option("wind", "U", "mean wind speed at 10 m height [m/s], power law exponent 0.14 (default 35)");
	cli.option("plates", "N", "number of plates, 1..100 (default 12)");
	cli.option("duration", "S", "simulated time [s], (0, 600] (default 8)");
	cli.option("dt", "DT", "Bullet step [s], (0, 0.005] (default 0.001)");
	cli.option("out", "DIR", "existing output directory (default .)");
	for (int i = 1; i < argc; ++i)
		if (std::string(argv[i]) == "--version")
		{
			std::cout << "wb_scene " << windborneVersion() << "\n";
			return 0;
		}
	if (!cli.parse(argc, argv))
	{
		std::cout << cli.usage() << "  --version                 print the version and exit\n";
		return 0;
	}
	const std::string model = cli.choice("model", "qs3d", forceModelNames());
	const double wind = cli.number("wind", 35.0, Range{0, 100, false, true}, "m/s");
	const long nPlates = cli.integer("plates", 12, 1, 100);
	const double duration = cli.number("duration", 8.0, Range{0, 600, false, true}, "s");
	// |omega| dt < pi/4 with omega <= 4 U / L (omega* <= 4) at U up to 100 m/s needs dt < 2 ms; the
	// bound is stated as 5 ms and the plugin's guard stops a run that breaks it
	const double dt = cli.number("dt", 1e-3, Range{0, 0.005, false, true}, "s");
	const std::string out = cli.text("out", ".");
	if (!isDirectory(out)) throw InputError("--out = '" + out + "' is not an existing directory");

	SceneDef def;
	def.buildings = town();
	def.model = model;
	const bool planar = makeForceModel(model)->planar();
	def.plates = roofPlates(def.buildings, int(nPlates), planar);
	def.wind.kind = SceneWind::Kind::PowerLaw;
	def.wind.power_law.u_ref = wind;
	def.wind.power_law.y_ref = 10.0;
	def.wind.power_law.exponent = 0.14;
	def.dt = dt;
	def.record_every = std::max(1L, long(std::lround(0.005 / dt)));  // rows every ~5 ms
	Scene scene(def);
	scene.runUntil(duration);

	// everything is computed before any file appears; each file is atomic
	std::vector<std::pair<std::string, std::string>> files;
	for (int i = 0; i < scene.plateCount(); ++i)
	{
		char name[64];
		std::snprintf(name, sizeof name, "/scene_plate_%02d.csv", i);
		files.emplace_back(out + name, sceneTrajectoryCsv(scene.trajectory(i)));
	}
	files.emplace_back(out + "/scene_impacts.csv", impactTableCsv(scene));
	char title[200];
	std::snprintf(title, sizeof title, "wb_scene: %d plates, model %s, power-law wind %g m/s at 10 m (a = 0.14), t = %g s",
	              scene.plateCount(), model.c_str(), wind, scene.time());
	files.emplace_back(out + "/scene.png", picture(scene, title).encodePng());
	for (const auto& f : files) writeFileAtomically(f.first, f.second);

	int hits[4] = {0, 0, 0, 0};
	for (int i = 0; i < scene.plateCount(); ++i) ++hits[int(scene.hitKind(i))];
	std::cout << "wb_scene: " << scene.plateCount() << " plates, " << scene.steps() << " steps of " << dt
	          << " s; first impacts: ground " << hits[1] << ", building " << hits[2] << ", plate " << hits[3]
	          << ", none " << hits[0] << "; wrote " << files.size() << " files to " << out << "\n";
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_scene", run, argc, argv);
}
