// windborne demos: a software btIDebugDraw that projects Bullet's 3-D debug lines onto a Canvas
// (pinhole or orthographic camera), for headless pictures (third_party_notes/bullet.md).
// World axes: X along-wind, Y up, Z crosswind; lengths in metres.
#ifndef WINDBORNE_DEMOS_DEBUG_DRAW_RENDERER_H
#define WINDBORNE_DEMOS_DEBUG_DRAW_RENDERER_H

#include <string>
#include <vector>

#include <LinearMath/btIDebugDraw.h>
#include <LinearMath/btVector3.h>

#include "canvas.h"

namespace wb {

// A camera looking from `eye` at `target` with `up` roughly vertical on the image.
struct CameraDef
{
	btVector3 eye{30, 20, 40};      // [m]
	btVector3 target{0, 0, 0};      // [m]
	btVector3 up{0, 1, 0};          // world direction that appears upwards (need not be unit)
	bool orthographic = false;      // false: pinhole perspective
	double fov_y_deg = 45.0;        // pinhole: vertical full field of view [deg], in (0, 180)
	double ortho_height = 40.0;     // orthographic: world height visible on the image [m], > 0
	double near_distance = 0.05;    // pinhole: lines are clipped at this depth in front of the eye [m], > 0
};

// Throws wb::InputError naming the first bad field (eye == target, up parallel to the view
// direction, field of view outside (0, 180) deg, non-positive ortho_height or near_distance,
// non-finite vectors).
void validate(const CameraDef& def);

// btIDebugDraw onto a Canvas. Lines are rasterised with a constant pixel thickness whatever their
// depth; there is no hidden-line removal (a wireframe picture). Colours are Bullet's btVector3
// with components in [0, 1] (values outside are saturated to 0 or 1 for display).
class DebugDrawRenderer : public btIDebugDraw
{
public:
	DebugDrawRenderer(Canvas& canvas, const CameraDef& camera);  // non-owning; validates camera

	void setCamera(const CameraDef& camera);
	const CameraDef& camera() const { return m_camera; }
	// projects a world point to pixel coordinates; false if it lies behind the near plane
	bool project(const btVector3& p_W, double& px, double& py) const;
	// depth of a world point along the viewing direction [m]
	double depth(const btVector3& p_W) const;

	void setLineThickness(int pixels) { m_thickness = pixels < 1 ? 1 : pixels; }
	int lineThickness() const { return m_thickness; }
	// a screen-space filled disc of radius_px pixels at a world point (impact markers)
	void drawMarker(const btVector3& p_W, const btVector3& color, double radius_px);
	// a polyline through world points
	void drawPolyline(const std::vector<btVector3>& points_W, const btVector3& color);

	// btIDebugDraw
	void drawLine(const btVector3& from, const btVector3& to, const btVector3& color) override;
	// a short segment along the contact normal (length 0.3 m) and a small cross at the point
	void drawContactPoint(const btVector3& pointOnB, const btVector3& normalOnB, btScalar distance, int lifeTime,
	                      const btVector3& color) override;
	// keeps the message (warnings()) and prints it to stderr with a "bullet:" prefix
	void reportErrorWarning(const char* warningString) override;
	// text in the canvas font, top-left corner at the projected point; colour = setTextColor()
	void draw3dText(const btVector3& location, const char* textString) override;
	void setDebugMode(int debugMode) override { m_debugMode = debugMode; }
	int getDebugMode() const override { return m_debugMode; }

	void setTextColor(const btVector3& color) { m_textColor = color; }
	const std::vector<std::string>& warnings() const { return m_warnings; }
	std::size_t linesDrawn() const { return m_lines; }  // lines with a visible part

	static Rgb toRgb(const btVector3& color);

private:
	// world -> camera frame: right, up, forward (depth)
	btVector3 toCamera(const btVector3& p_W) const;
	void projectCamera(const btVector3& p_C, double& px, double& py) const;

	Canvas& m_canvas;
	CameraDef m_camera;
	btVector3 m_right, m_up, m_forward;
	double m_pixelsPerUnit = 1;  // focal length [px] (pinhole) or px per metre (orthographic)
	int m_thickness = 1;
	int m_debugMode = DBG_DrawWireframe;
	btVector3 m_textColor{0, 0, 0};
	std::vector<std::string> m_warnings;
	std::size_t m_lines = 0;
};

}  // namespace wb

#endif
