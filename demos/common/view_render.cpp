#include "view_render.h"

#include <algorithm>
#include <cmath>
#include <iostream>

#include <GL/gl.h>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>

#include "windborne/errors.h"

namespace wb {

namespace {

const double kDeg = SIMD_PI / 180.0;

// bounds of the buildings and every recorded position, ground included, rounded out to 5 m
void contentBounds(const Replay& r, btVector3& lo, btVector3& hi)
{
	lo = btVector3(1e300, 0, 1e300);
	hi = btVector3(-1e300, 1, -1e300);
	for (const BuildingDef& b : r.buildings)
	{
		lo.setMin(b.center_W - 0.5 * b.size);
		hi.setMax(b.center_W + 0.5 * b.size);
	}
	for (const ReplayBody& body : r.bodies)
		for (const FlightRow& row : body.rows)
		{
			lo.setMin(row.x_WP);
			hi.setMax(row.x_WP);
		}
	lo.setY(0);
	lo -= btVector3(3, 0, 3);
	hi += btVector3(3, 1, 3);
	lo.setX(5 * std::floor(lo.x() / 5));
	lo.setZ(5 * std::floor(lo.z() / 5));
	hi.setX(5 * std::ceil(hi.x() / 5));
	hi.setZ(5 * std::ceil(hi.z() / 5));
}

void colour(const btVector3& c) { glColor3d(c.x(), c.y(), c.z()); }

// a flat-shaded box: half extents h about the origin of transform T
void solidBox(const btTransform& T, const btVector3& h, const btVector3& c)
{
	static const btVector3 light = btVector3(0.4, 1.0, 0.3).normalized();
	static const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3}, {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
	static const double normals[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
	btVector3 corner[8];
	for (int k = 0; k < 8; ++k)
		corner[k] = T(btVector3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
	glBegin(GL_QUADS);
	for (int f = 0; f < 6; ++f)
	{
		const btVector3 n = T.getBasis() * btVector3(normals[f][0], normals[f][1], normals[f][2]);
		// a thin plate is seen from both sides: shade by |n . l|
		colour(c * (0.55 + 0.45 * std::fabs(n.dot(light))));
		for (int v = 0; v < 4; ++v)
		{
			const btVector3& p = corner[faces[f][v]];
			glVertex3d(p.x(), p.y(), p.z());
		}
	}
	glEnd();
}

void lookAt(const btVector3& eye, const btVector3& target, const btVector3& up, double* m)
{
	const btVector3 f = (target - eye).normalized(), s = f.cross(up).normalized(), u = s.cross(f);
	const double v[16] = {s.x(), u.x(), -f.x(), 0, s.y(), u.y(), -f.y(), 0, s.z(), u.z(), -f.z(), 0,
	                      -s.dot(eye), -u.dot(eye), f.dot(eye), 1};
	std::copy(v, v + 16, m);
}

}  // namespace

// camera

btVector3 OrbitCamera::eye() const
{
	const double y = yaw_deg * kDeg, p = pitch_deg * kDeg;
	return target + distance * btVector3(std::cos(p) * std::sin(y), std::sin(p), std::cos(p) * std::cos(y));
}

void OrbitCamera::orbit(double dyaw_deg, double dpitch_deg)
{
	yaw_deg = std::remainder(yaw_deg + dyaw_deg, 360.0);
	pitch_deg = std::max(-89.0, std::min(89.0, pitch_deg + dpitch_deg));
}

void OrbitCamera::pan(double right_fraction, double up_fraction)
{
	const btVector3 f = (target - eye()).normalized();
	const btVector3 s = f.cross(btVector3(0, 1, 0)).normalized(), u = s.cross(f);
	const double viewHeight = 2 * distance * std::tan(0.5 * fov_y_deg * kDeg);
	target += (s * right_fraction + u * up_fraction) * viewHeight;
}

void OrbitCamera::zoom(double factor)
{
	if (factor > 0 && std::isfinite(factor)) distance = std::max(0.05, distance * factor);
}

OrbitCamera fitOrbitCamera(const Replay& replay, double aspect, double yaw_deg, double pitch_deg)
{
	btVector3 lo, hi;
	contentBounds(replay, lo, hi);
	std::vector<btVector3> points;
	for (int k = 0; k < 8; ++k) points.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
	// the tips of the world axes drawn at the grid's near corner
	points.emplace_back(lo.x(), 5, hi.z());
	points.emplace_back(lo.x(), 0, hi.z() + 5);
	OrbitCamera c;
	c.yaw_deg = yaw_deg;
	c.pitch_deg = pitch_deg;
	c.target = 0.5 * (lo + hi);
	const double size = (hi - lo).length();
	c.distance = size / std::tan(0.5 * c.fov_y_deg * kDeg);
	// fixed-point passes: centre the projected box of the content, then scale the distance so the
	// box fills 90 % of the image above the time bar (a 1000 px high probe image of the given aspect)
	const int H = 1000, W = std::max(1, int(std::lround(H * aspect)));
	const double above = timeBar(W, H).y0 - 4;  // the rows above the time bar
	for (int pass = 0; pass < 30; ++pass)
	{
		const ViewMatrices m = viewMatrices(c, W, H, size);
		double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
		for (const btVector3& p : points)
		{
			double px, py;
			if (!m.project(p, px, py)) continue;
			x0 = std::min(x0, px);
			x1 = std::max(x1, px);
			y0 = std::min(y0, py);
			y1 = std::max(y1, py);
		}
		if (x0 > x1) break;
		const btVector3 f = (c.target - c.eye()).normalized();
		const btVector3 s = f.cross(btVector3(0, 1, 0)).normalized(), u = s.cross(f);
		const double pxPerM = 0.5 * H / std::tan(0.5 * c.fov_y_deg * kDeg) / c.distance;
		c.target += (s * (0.5 * (x0 + x1) - 0.5 * W) - u * (0.5 * (y0 + y1) - 0.5 * above)) / pxPerM;
		const double scale = std::max((x1 - x0) / (0.9 * W), (y1 - y0) / (0.9 * above));
		c.distance *= std::max(0.5, std::min(2.0, std::sqrt(scale)));
	}
	return c;
}

bool ViewMatrices::project(const btVector3& p_W, double& px, double& py) const
{
	double e[4], c[4];
	const double p[4] = {p_W.x(), p_W.y(), p_W.z(), 1};
	for (int i = 0; i < 4; ++i) e[i] = view[i] * p[0] + view[4 + i] * p[1] + view[8 + i] * p[2] + view[12 + i] * p[3];
	for (int i = 0; i < 4; ++i) c[i] = proj[i] * e[0] + proj[4 + i] * e[1] + proj[8 + i] * e[2] + proj[12 + i] * e[3];
	if (c[3] <= 0) return false;
	// window coordinates (origin bottom-left, pixel i covers [i, i + 1]) to pixel centres from the top
	const double wx = 0.5 * (c[0] / c[3] + 1) * width, wy = 0.5 * (c[1] / c[3] + 1) * height;
	px = wx - 0.5;
	py = height - wy - 0.5;
	return true;
}

ViewMatrices viewMatrices(const OrbitCamera& camera, int width, int height, double sceneSize)
{
	ViewMatrices m;
	m.width = width;
	m.height = height;
	lookAt(camera.eye(), camera.target, btVector3(0, 1, 0), m.view);
	const double f = 1.0 / std::tan(0.5 * camera.fov_y_deg * kDeg), aspect = double(width) / height;
	const double zFar = camera.distance + 40 * sceneSize, zNear = std::max(0.01, zFar * 1e-4);
	const double p[16] = {f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (zFar + zNear) / (zNear - zFar), -1,
	                      0, 0, 2 * zFar * zNear / (zNear - zFar), 0};
	std::copy(p, p + 16, m.proj);
	return m;
}

// debug drawer

void GlDebugDraw::drawLine(const btVector3& from, const btVector3& to, const btVector3& color)
{
	colour(m_override.x() >= 0 ? m_override : color);
	glBegin(GL_LINES);
	glVertex3d(from.x(), from.y(), from.z());
	glVertex3d(to.x(), to.y(), to.z());
	glEnd();
}

void GlDebugDraw::drawContactPoint(const btVector3& pointOnB, const btVector3& normalOnB, btScalar distance,
                                   int lifeTime, const btVector3& color)
{
	drawLine(pointOnB, pointOnB + normalOnB * 0.3, color);
}

void GlDebugDraw::reportErrorWarning(const char* warningString)
{
	std::cerr << "bullet: " << (warningString ? warningString : "") << "\n";
}

// time bar

TimeBar timeBar(int width, int height)
{
	const int margin = std::max(8, width / 40), thick = std::max(6, height / 60);
	return TimeBar{margin, width - 1 - margin, height - 1 - margin - thick, height - 1 - margin};
}

double timeAtBar(const TimeBar& bar, const Replay& replay, double x)
{
	const double s = std::max(0.0, std::min(1.0, (x - bar.x0) / std::max(1, bar.x1 - bar.x0)));
	return replay.t_begin + s * (replay.t_end - replay.t_begin);
}

// renderer

struct ReplayRenderer::Objects
{
	btDefaultCollisionConfiguration config;
	btCollisionDispatcher dispatcher{&config};
	btDbvtBroadphase broadphase;
	btCollisionWorld world{&dispatcher, &broadphase, &config};
	std::vector<std::unique_ptr<btBoxShape>> shapes;
	std::vector<std::unique_ptr<btCollisionObject>> buildings, plates;

	btCollisionObject* add(const btVector3& half, const btTransform& T, std::vector<std::unique_ptr<btCollisionObject>>& list)
	{
		shapes.push_back(std::make_unique<btBoxShape>(half));
		shapes.back()->setMargin(0);
		auto o = std::make_unique<btCollisionObject>();
		o->setCollisionShape(shapes.back().get());
		o->setWorldTransform(T);
		world.addCollisionObject(o.get());
		list.push_back(std::move(o));
		return list.back().get();
	}
	~Objects()
	{
		for (auto& o : plates) world.removeCollisionObject(o.get());
		for (auto& o : buildings) world.removeCollisionObject(o.get());
	}
};

ReplayRenderer::ReplayRenderer(const Replay& replay, ViewStyle style)
    : m_replay(replay), m_style(style), m_objects(std::make_unique<Objects>())
{
	refit();
	for (const BuildingDef& b : replay.buildings)
		m_objects->add(0.5 * b.size, btTransform(btQuaternion::getIdentity(), b.center_W), m_objects->buildings);
	for (const ReplayBody& body : replay.bodies)
	{
		const btVector3 half(0.5 * body.geometry.length, 0.5 * body.geometry.thickness, 0.5 * body.geometry.width);
		m_objects->add(half, btTransform::getIdentity(), m_objects->plates);
	}
	m_objects->world.setDebugDrawer(&m_debugDraw);
	posePlates(replay.t_begin);
}

ReplayRenderer::~ReplayRenderer() = default;

void ReplayRenderer::refit()
{
	contentBounds(m_replay, m_lo, m_hi);
	m_size = (m_hi - m_lo).length();
}

void ReplayRenderer::posePlates(double t)
{
	for (std::size_t i = 0; i < m_replay.bodies.size(); ++i)
	{
		const BodyPose p = poseAt(m_replay.bodies[i], t);
		m_objects->plates[i]->setWorldTransform(btTransform(p.q_WP, p.x_WP));
	}
	m_objects->world.updateAabbs();
}

void ReplayRenderer::drawSolids()
{
	// ground: one quad well beyond the grid, pushed back in depth so grid lines stay on top
	const ViewStyle& s = m_style;
	const double pad = 20 * m_size;
	glEnable(GL_POLYGON_OFFSET_FILL);
	glPolygonOffset(1.0f, 1.0f);
	colour(s.ground);
	glBegin(GL_QUADS);
	glVertex3d(m_lo.x() - pad, 0, m_lo.z() - pad);
	glVertex3d(m_lo.x() - pad, 0, m_hi.z() + pad);
	glVertex3d(m_hi.x() + pad, 0, m_hi.z() + pad);
	glVertex3d(m_hi.x() + pad, 0, m_lo.z() - pad);
	glEnd();
	for (const BuildingDef& b : m_replay.buildings)
		solidBox(btTransform(btQuaternion::getIdentity(), b.center_W), 0.5 * b.size, s.building);
	for (std::size_t i = 0; i < m_replay.bodies.size(); ++i)
	{
		const ReplayBody& body = m_replay.bodies[i];
		const btVector3 half(0.5 * body.geometry.length, 0.5 * body.geometry.thickness, 0.5 * body.geometry.width);
		solidBox(m_objects->plates[i]->getWorldTransform(), half, body.colour);
	}
	glDisable(GL_POLYGON_OFFSET_FILL);

	// grid every 5 m and the world axes (5 m: X red, Y green, Z blue) at the grid's near corner
	for (double x = m_lo.x(); x <= m_hi.x() + 1e-9; x += 5) m_debugDraw.drawLine({x, 0, m_lo.z()}, {x, 0, m_hi.z()}, s.grid);
	for (double z = m_lo.z(); z <= m_hi.z() + 1e-9; z += 5) m_debugDraw.drawLine({m_lo.x(), 0, z}, {m_hi.x(), 0, z}, s.grid);
	const btVector3 o(m_lo.x(), 0.02, m_hi.z());
	glLineWidth(2 * s.lineWidth);
	m_debugDraw.drawLine(o, o + btVector3(5, 0, 0), {0.8, 0, 0});
	m_debugDraw.drawLine(o, o + btVector3(0, 5, 0), {0, 0.6, 0});
	m_debugDraw.drawLine(o, o + btVector3(0, 0, 5), {0, 0, 0.8});
	glLineWidth(s.lineWidth);

	// Bullet's wireframes of every collision object
	m_debugDraw.setOverrideColour(&s.wireframe);
	m_objects->world.debugDrawWorld();
	m_debugDraw.setOverrideColour(nullptr);
}

void ReplayRenderer::drawPaths(double t)
{
	for (const ReplayBody& body : m_replay.bodies)
	{
		// the path flown so far and its shadow on the ground, then a marker at the first impact
		// once it has happened
		const std::size_t last = rowAt(body, t);
		const std::size_t stride = std::max<std::size_t>(1, body.rows.size() / 4000);
		const BodyPose p = poseAt(body, t);
		for (int shadow = 1; shadow >= 0; --shadow)
		{
			colour(shadow ? 0.6 * m_style.ground : 0.5 * body.colour + btVector3(0.25, 0.25, 0.25));
			glBegin(GL_LINE_STRIP);
			for (std::size_t k = 0; k <= last; k += stride)
				glVertex3d(body.rows[k].x_WP.x(), shadow ? 0.01 : body.rows[k].x_WP.y(), body.rows[k].x_WP.z());
			glVertex3d(p.x_WP.x(), shadow ? 0.01 : p.x_WP.y(), p.x_WP.z());
			glEnd();
		}
		if (body.impact && t >= body.t_impact)
			m_debugDraw.drawSphere(body.x_impact, 0.4, btVector3(0.05, 0.05, 0.05));
	}
}

void ReplayRenderer::drawTimeBar(double t, int width, int height)
{
	const TimeBar bar = timeBar(width, height);
	const double span = m_replay.t_end - m_replay.t_begin;
	const double s = span > 0 ? std::max(0.0, std::min(1.0, (t - m_replay.t_begin) / span)) : 1.0;
	const double xs = bar.x0 + s * (bar.x1 + 1 - bar.x0);
	// pixel rectangles in window coordinates (origin bottom-left)
	glMatrixMode(GL_PROJECTION);
	glLoadIdentity();
	glOrtho(0, width, 0, height, -1, 1);
	glMatrixMode(GL_MODELVIEW);
	glLoadIdentity();
	glDisable(GL_DEPTH_TEST);
	auto rect = [height](double x0, double x1, int y0, int y1, const btVector3& c) {
		colour(c);
		glBegin(GL_QUADS);
		glVertex2d(x0, height - 1 - y1);
		glVertex2d(x1, height - 1 - y1);
		glVertex2d(x1, height - y0);
		glVertex2d(x0, height - y0);
		glEnd();
	};
	rect(bar.x0, bar.x1 + 1, bar.y0, bar.y1, m_style.timeBar);
	rect(bar.x0, xs, bar.y0, bar.y1, m_style.timeFill);
}

void ReplayRenderer::draw(double t, const OrbitCamera& camera, int width, int height)
{
	m_matrices = viewMatrices(camera, width, height, m_size);
	posePlates(t);
	glViewport(0, 0, width, height);
	glClearColor(float(m_style.sky.x()), float(m_style.sky.y()), float(m_style.sky.z()), 1.0f);
	glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
	glMatrixMode(GL_PROJECTION);
	glLoadMatrixd(m_matrices.proj);
	glMatrixMode(GL_MODELVIEW);
	glLoadMatrixd(m_matrices.view);
	glEnable(GL_DEPTH_TEST);
	glDepthFunc(GL_LEQUAL);
	glDisable(GL_LIGHTING);
	glShadeModel(GL_FLAT);
	glLineWidth(m_style.lineWidth);
	drawSolids();
	drawPaths(t);
	drawTimeBar(t, width, height);
}

}  // namespace wb
