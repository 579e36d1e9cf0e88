#include "debug_draw_renderer.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "windborne/errors.h"

namespace wb {

namespace {

bool finite(const btVector3& v)
{
	return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

std::string str(const btVector3& v)
{
	std::ostringstream s;
	s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
	return s.str();
}

}  // namespace

void validate(const CameraDef& def)
{
	if (!finite(def.eye)) throw InputError("camera eye = " + str(def.eye) + " m is out of range: must be finite");
	if (!finite(def.target)) throw InputError("camera target = " + str(def.target) + " m is out of range: must be finite");
	if (!finite(def.up)) throw InputError("camera up = " + str(def.up) + " is out of range: must be finite");
	const btVector3 view = def.target - def.eye;
	if (view.length() < 1e-9)
		throw InputError("camera target = " + str(def.target) + " m equals the eye: must differ from eye by > 1e-9 m");
	if (def.up.length() < 1e-12 || view.normalized().cross(def.up.normalized()).length() < 1e-6)
		throw InputError("camera up = " + str(def.up) + " is out of range: must be non-zero and not parallel to target - eye");
	if (!def.orthographic)
	{
		requireOpen("camera fov_y_deg", def.fov_y_deg, 0, 180, "deg");
		requirePositive("camera near_distance", def.near_distance, "m");
	}
	else
		requirePositive("camera ortho_height", def.ortho_height, "m");
}

DebugDrawRenderer::DebugDrawRenderer(Canvas& canvas, const CameraDef& camera) : m_canvas(canvas)
{
	setCamera(camera);
}

void DebugDrawRenderer::setCamera(const CameraDef& camera)
{
	validate(camera);
	m_camera = camera;
	m_forward = (camera.target - camera.eye).normalized();
	m_right = m_forward.cross(camera.up).normalized();
	m_up = m_right.cross(m_forward);
	const double halfH = 0.5 * m_canvas.height();
	if (camera.orthographic)
		m_pixelsPerUnit = m_canvas.height() / camera.ortho_height;
	else
		m_pixelsPerUnit = halfH / std::tan(0.5 * camera.fov_y_deg * SIMD_PI / 180.0);
}

btVector3 DebugDrawRenderer::toCamera(const btVector3& p_W) const
{
	const btVector3 d = p_W - m_camera.eye;
	return btVector3(d.dot(m_right), d.dot(m_up), d.dot(m_forward));
}

double DebugDrawRenderer::depth(const btVector3& p_W) const
{
	return (p_W - m_camera.eye).dot(m_forward);
}

void DebugDrawRenderer::projectCamera(const btVector3& p_C, double& px, double& py) const
{
	// the optical axis meets the image at its centre; pixel rows grow downwards
	const double cx = 0.5 * (m_canvas.width() - 1), cy = 0.5 * (m_canvas.height() - 1);
	const double s = m_camera.orthographic ? m_pixelsPerUnit : m_pixelsPerUnit / p_C.z();
	px = cx + s * p_C.x();
	py = cy - s * p_C.y();
}

bool DebugDrawRenderer::project(const btVector3& p_W, double& px, double& py) const
{
	const btVector3 p_C = toCamera(p_W);
	if (!m_camera.orthographic && p_C.z() < m_camera.near_distance) return false;
	projectCamera(p_C, px, py);
	return true;
}

void DebugDrawRenderer::drawLine(const btVector3& from, const btVector3& to, const btVector3& color)
{
	if (!finite(from) || !finite(to)) return;
	btVector3 a = toCamera(from), b = toCamera(to);
	if (!m_camera.orthographic)
	{
		// clip at the near plane before the perspective divide
		const double n = m_camera.near_distance;
		if (a.z() < n && b.z() < n) return;
		if (a.z() < n || b.z() < n)
		{
			const double t = (n - a.z()) / (b.z() - a.z());
			btVector3 c = a + (b - a) * t;
			c.setZ(n);
			if (a.z() < n)
				a = c;
			else
				b = c;
		}
	}
	double x0, y0, x1, y1;
	projectCamera(a, x0, y0);
	projectCamera(b, x1, y1);
	const double w = m_canvas.width(), h = m_canvas.height();
	if (std::max(x0, x1) >= -m_thickness && std::min(x0, x1) <= w + m_thickness && std::max(y0, y1) >= -m_thickness &&
	    std::min(y0, y1) <= h + m_thickness)
		++m_lines;
	m_canvas.line(x0, y0, x1, y1, toRgb(color), m_thickness);
}

void DebugDrawRenderer::drawContactPoint(const btVector3& pointOnB, const btVector3& normalOnB, btScalar distance,
                                         int lifeTime, const btVector3& color)
{
	drawLine(pointOnB, pointOnB + normalOnB * 0.3, color);
	double px, py;
	if (!project(pointOnB, px, py)) return;
	const Rgb c = toRgb(color);
	m_canvas.line(px - 2, py - 2, px + 2, py + 2, c);
	m_canvas.line(px - 2, py + 2, px + 2, py - 2, c);
}

void DebugDrawRenderer::reportErrorWarning(const char* warningString)
{
	const std::string msg = warningString ? warningString : "";
	m_warnings.push_back(msg);
	std::cerr << "bullet: " << msg << "\n";
}

void DebugDrawRenderer::draw3dText(const btVector3& location, const char* textString)
{
	double px, py;
	if (!textString || !project(location, px, py)) return;
	if (!std::isfinite(px) || !std::isfinite(py) || std::fabs(px) > 1e6 || std::fabs(py) > 1e6) return;
	m_canvas.text(static_cast<int>(std::lround(px)), static_cast<int>(std::lround(py)), textString, toRgb(m_textColor));
}

void DebugDrawRenderer::drawMarker(const btVector3& p_W, const btVector3& color, double radius_px)
{
	double px, py;
	if (!project(p_W, px, py)) return;
	m_canvas.circle(px, py, radius_px, toRgb(color), true);
}

void DebugDrawRenderer::drawPolyline(const std::vector<btVector3>& points_W, const btVector3& color)
{
	for (std::size_t i = 1; i < points_W.size(); ++i) drawLine(points_W[i - 1], points_W[i], color);
}

Rgb DebugDrawRenderer::toRgb(const btVector3& color)
{
	auto ch = [](double v) {
		if (!(v > 0)) return std::uint8_t(0);
		if (v >= 1) return std::uint8_t(255);
		return static_cast<std::uint8_t>(std::lround(v * 255.0));
	};
	return Rgb{ch(color.x()), ch(color.y()), ch(color.z())};
}

}  // namespace wb
