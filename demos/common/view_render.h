// windborne demos: wb_view's OpenGL renderer (legacy fixed-function GL 2.1, the same code for a
// GLFW window and for an offscreen EGL context). It draws a Replay at time t: sky, ground with a
// 5 m grid, world axes, filled buildings and plates (flat-shaded boxes in each body's
// orientation), Bullet's btIDebugDraw wireframes of every collision object (btCollisionWorld::
// debugDrawWorld through GlDebugDraw), the paths flown up to t, first-impact markers and a time
// bar. World axes X along-wind, Y up (ground y = 0), Z crosswind; lengths in metres.
// A GL context must be current for every call that draws.
#ifndef WINDBORNE_DEMOS_VIEW_RENDER_H
#define WINDBORNE_DEMOS_VIEW_RENDER_H

#include <memory>
#include <vector>

#include <LinearMath/btIDebugDraw.h>
#include <LinearMath/btVector3.h>

#include "view_replay.h"

class btCollisionWorld;

namespace wb {

// A camera orbiting `target`: the eye is at target + distance (cos p sin y, sin p, cos p cos y)
// with y = yaw, p = pitch (yaw 0 looks from +Z towards -Z, X to the right).
struct OrbitCamera
{
	btVector3 target{0, 0, 0};  // [m]
	double yaw_deg = -30;       // azimuth of the eye about +Y [deg]
	double pitch_deg = 15;      // elevation of the eye above the horizontal [deg], in [-89, 89]
	double distance = 40;       // eye to target [m], > 0
	double fov_y_deg = 40;      // vertical field of view [deg], in (0, 180)

	btVector3 eye() const;
	// mouse gestures: turn by degrees, move the target by a fraction of the view height, scale distance
	void orbit(double dyaw_deg, double dpitch_deg);
	void pan(double right_fraction, double up_fraction);
	void zoom(double factor);
};

// A camera from the direction (yaw, pitch) [deg] whose image of width / height = aspect holds the
// box of the buildings and every recorded position (ground below included), filling 90 % of it.
OrbitCamera fitOrbitCamera(const Replay& replay, double aspect, double yaw_deg = -30, double pitch_deg = 15);

// The camera's matrices for a w x h pixel image (column-major, as glLoadMatrixd takes them).
struct ViewMatrices
{
	double view[16], proj[16];
	int width = 1, height = 1;
	// pixel coordinates of a world point in the image (Canvas convention: (0, 0) the centre of the
	// top-left pixel, y downwards); false if the point is behind the eye
	bool project(const btVector3& p_W, double& px, double& py) const;
};
ViewMatrices viewMatrices(const OrbitCamera& camera, int width, int height, double sceneSize);

// Colours (components in [0, 1]).
struct ViewStyle
{
	btVector3 sky{0.72, 0.82, 0.93};
	btVector3 ground{0.56, 0.64, 0.50};
	btVector3 grid{0.47, 0.54, 0.42};
	btVector3 building{0.72, 0.70, 0.66};
	btVector3 wireframe{0.15, 0.15, 0.18};  // Bullet's debug lines of buildings and plates
	btVector3 timeBar{0.20, 0.20, 0.22};
	btVector3 timeFill{0.95, 0.60, 0.10};
	float lineWidth = 1.5f;  // [px]
};

// btIDebugDraw into the current GL context (immediate-mode GL_LINES).
class GlDebugDraw : public btIDebugDraw
{
public:
	void drawLine(const btVector3& from, const btVector3& to, const btVector3& color) override;
	void drawContactPoint(const btVector3& pointOnB, const btVector3& normalOnB, btScalar distance, int lifeTime,
	                      const btVector3& color) override;
	void reportErrorWarning(const char* warningString) override;
	void draw3dText(const btVector3& location, const char* textString) override {}
	void setDebugMode(int debugMode) override { m_debugMode = debugMode; }
	int getDebugMode() const override { return m_debugMode; }
	// every debug colour is replaced by this one when set (Bullet picks its own per state)
	void setOverrideColour(const btVector3* colour) { m_override = colour ? *colour : btVector3(-1, -1, -1); }

private:
	int m_debugMode = DBG_DrawWireframe;
	btVector3 m_override{-1, -1, -1};
};

// The pixel rectangle of the time bar at the bottom of a w x h image: x0, x1 its ends, y0, y1 its
// top and bottom rows (Canvas convention). timeAtBar() maps an x pixel on the bar to a time.
struct TimeBar
{
	int x0, x1, y0, y1;
};
TimeBar timeBar(int width, int height);
double timeAtBar(const TimeBar& bar, const Replay& replay, double x);

// Draws a Replay: owns a btCollisionWorld of the buildings and plates (boxes) whose plate poses
// follow the recorded trajectories.
class ReplayRenderer
{
public:
	explicit ReplayRenderer(const Replay& replay, ViewStyle style = ViewStyle());  // non-owning
	~ReplayRenderer();
	ReplayRenderer(const ReplayRenderer&) = delete;
	ReplayRenderer& operator=(const ReplayRenderer&) = delete;

	// the whole picture at time t [s] into the current context's w x h viewport
	void draw(double t, const OrbitCamera& camera, int width, int height);
	// recomputes the content bounds (ground, grid, clip planes) from the replay's rows, for a
	// replay whose rows grow (a live scene)
	void refit();
	// the matrices draw() used last
	const ViewMatrices& matrices() const { return m_matrices; }
	// a length that bounds the content [m] (camera fitting, clip planes)
	double sceneSize() const { return m_size; }
	const ViewStyle& style() const { return m_style; }

private:
	struct Objects;
	void posePlates(double t);
	void drawSolids();
	void drawPaths(double t);
	void drawTimeBar(double t, int width, int height);

	const Replay& m_replay;
	ViewStyle m_style;
	std::unique_ptr<Objects> m_objects;
	GlDebugDraw m_debugDraw;
	ViewMatrices m_matrices;
	btVector3 m_lo, m_hi;  // bounds of the content [m], rounded out to the 5 m grid
	double m_size = 1;
};

}  // namespace wb

#endif
