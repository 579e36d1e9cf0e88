// wb_view's renderer drawn offscreen (EGL, Mesa): the colours of known places in the image, the
// orbit camera's closed forms and the fitted camera's framing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "view_headless.h"
#include "view_render.h"

namespace wb {
namespace {

// one 4 x 4 x 0.1 m plate, level, its centroid 1 m above the origin, red, for t in [0, 1] s
Replay levelPlate()
{
	Replay r;
	r.source = "level plate";
	ReplayBody b;
	b.name = "plate";
	b.geometry.length = 4;
	b.geometry.width = 4;
	b.geometry.thickness = 0.1;
	b.colour = btVector3(0.85, 0.10, 0.10);
	for (double t : {0.0, 1.0})
	{
		FlightRow row;
		row.t = t;
		row.x_WP = btVector3(0, 1, 0);
		b.rows.push_back(row);
	}
	r.bodies.push_back(b);
	r.t_begin = 0;
	r.t_end = 1;
	return r;
}

Rgb rgb(const btVector3& c)
{
	auto ch = [](double v) { return std::uint8_t(std::lround(255 * v)); };
	return Rgb{ch(c.x()), ch(c.y()), ch(c.z())};
}

void expectNear(const Rgb& got, const Rgb& want, int tol, const char* what)
{
	EXPECT_NEAR(got.r, want.r, tol) << what;
	EXPECT_NEAR(got.g, want.g, tol) << what;
	EXPECT_NEAR(got.b, want.b, tol) << what;
}

Rgb pixelAt(const Canvas& c, const ViewMatrices& m, const btVector3& p_W)
{
	double px, py;
	EXPECT_TRUE(m.project(p_W, px, py));
	return c.get(int(std::lround(px)), int(std::lround(py)));
}

TEST(ViewRender, HeadlessFrameShowsPlateSkyGroundAndTimeBarColours)
{
	unsetenv("DISPLAY");  // offscreen rendering needs no display
	const Replay replay = levelPlate();
	const int W = 320, H = 240;
	HeadlessGl gl(W, H);
	ReplayRenderer renderer(replay);
	const OrbitCamera cam = fitOrbitCamera(replay, double(W) / H, -30, 15);
	renderer.draw(1.0, cam, W, H);
	const Canvas c = gl.read();
	const ViewMatrices& m = renderer.matrices();
	const ViewStyle& s = renderer.style();

	// the plate's top face (normal +Y): flat shade 0.55 + 0.45 |n . l|, l = (0.4, 1, 0.3) / |.|
	const double shade = 0.55 + 0.45 / btVector3(0.4, 1.0, 0.3).length();
	expectNear(pixelAt(c, m, btVector3(1, 1.05, 1)), rgb(replay.bodies[0].colour * shade), 2, "plate top face");
	// the sky in the top-left corner (the horizon lies below it at pitch 15 deg, fov 40 deg)
	expectNear(c.get(1, 1), rgb(s.sky), 1, "sky corner");
	// the ground in the middle of a 5 m grid cell
	expectNear(pixelAt(c, m, btVector3(2.5, 0, 2.5)), rgb(s.ground), 1, "ground");
	// the time bar is full at the last time
	const TimeBar bar = timeBar(W, H);
	expectNear(c.get((bar.x0 + bar.x1) / 2, (bar.y0 + bar.y1) / 2), rgb(s.timeFill), 1, "time bar");
	// Bullet's wireframe (debugDrawWorld) runs along the plate's top edge x = +2, z = 0
	double px, py;
	ASSERT_TRUE(m.project(btVector3(2, 1.05, 0), px, py));
	int dark = 0;
	for (int dy = -2; dy <= 2; ++dy)
		for (int dx = -2; dx <= 2; ++dx)
		{
			const Rgb p = c.get(int(std::lround(px)) + dx, int(std::lround(py)) + dy);
			if (p.r < 70 && p.g < 70 && p.b < 80) ++dark;
		}
	EXPECT_GE(dark, 2) << "wireframe pixels near the plate's edge";
}

TEST(ViewRender, HeadlessFrameAtStartHasEmptyTimeBar)
{
	const Replay replay = levelPlate();
	HeadlessGl gl(200, 150);
	ReplayRenderer renderer(replay);
	renderer.draw(0.0, fitOrbitCamera(replay, 200.0 / 150), 200, 150);
	const Canvas c = gl.read();
	const TimeBar bar = timeBar(200, 150);
	expectNear(c.get((bar.x0 + bar.x1) / 2, (bar.y0 + bar.y1) / 2), rgb(renderer.style().timeBar), 1, "empty time bar");
}

TEST(ViewRender, OrbitCameraEyeIsAtDistanceAndPitchFromTarget)
{
	OrbitCamera c;
	c.target = btVector3(1, 2, 3);
	c.yaw_deg = 90;
	c.pitch_deg = 30;
	c.distance = 10;
	const btVector3 d = c.eye() - c.target;
	EXPECT_NEAR(d.length(), 10, 1e-12);
	EXPECT_NEAR(d.y(), 10 * std::sin(SIMD_PI / 6), 1e-12);
	EXPECT_NEAR(d.x(), 10 * std::cos(SIMD_PI / 6), 1e-12);  // yaw 90 deg: the eye on the +X side
	EXPECT_NEAR(d.z(), 0, 1e-12);
	c.orbit(0, 100);
	EXPECT_DOUBLE_EQ(c.pitch_deg, 89);  // the pitch stops short of the pole
	c.zoom(0.5);
	EXPECT_DOUBLE_EQ(c.distance, 5);
}

TEST(ViewRender, PanMovesTargetPerpendicularToView)
{
	OrbitCamera c;
	const btVector3 view = (c.target - c.eye()).normalized();
	const btVector3 before = c.target;
	c.pan(0.25, -0.1);
	const btVector3 moved = c.target - before;
	EXPECT_NEAR(moved.dot(view), 0, 1e-12);
	// a quarter of the view height (2 d tan(fov / 2)) to the right, a tenth down
	const double h = 2 * c.distance * std::tan(0.5 * c.fov_y_deg * SIMD_PI / 180);
	EXPECT_NEAR(moved.length(), h * std::sqrt(0.25 * 0.25 + 0.1 * 0.1), 1e-9);
}

TEST(ViewRender, FittedCameraKeepsEveryRecordedPositionInTheImage)
{
	Replay r = levelPlate();
	r.bodies[0].rows[1].x_WP = btVector3(80, 20, -15);
	for (double aspect : {0.5, 1.0, 16.0 / 9})
	{
		const int H = 400, W = int(H * aspect);
		const OrbitCamera cam = fitOrbitCamera(r, aspect, -30, 15);
		const ViewMatrices m = viewMatrices(cam, W, H, 100);
		for (const FlightRow& row : r.bodies[0].rows)
		{
			double px, py;
			ASSERT_TRUE(m.project(row.x_WP, px, py));
			EXPECT_GE(px, 0);
			EXPECT_LE(px, W - 1);
			EXPECT_GE(py, 0);
			EXPECT_LE(py, H - 1);
		}
	}
}

TEST(ViewRender, TimeAtBarMapsEndsToFirstAndLastTime)
{
	Replay r = levelPlate();
	r.t_begin = -0.5;
	r.t_end = 3.5;
	const TimeBar bar = timeBar(640, 480);
	EXPECT_DOUBLE_EQ(timeAtBar(bar, r, bar.x0), -0.5);
	EXPECT_DOUBLE_EQ(timeAtBar(bar, r, bar.x1), 3.5);
	EXPECT_DOUBLE_EQ(timeAtBar(bar, r, 0.5 * (bar.x0 + bar.x1)), 1.5);
	EXPECT_DOUBLE_EQ(timeAtBar(bar, r, bar.x1 + 50), 3.5);  // beyond the bar: its end
}

}  // namespace
}  // namespace wb
