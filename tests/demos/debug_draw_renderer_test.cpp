// tests for demos/common/debug_draw_renderer.cpp: pinhole and orthographic projection against
// closed forms, near-plane clipping, Bullet's default drawBox through drawLine.
#include <gtest/gtest.h>

#include <cmath>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>

#include "debug_draw_renderer.h"
#include "windborne/errors.h"

namespace {

using wb::Canvas;
using wb::CameraDef;
using wb::DebugDrawRenderer;
using wb::Rgb;

const Rgb kWhite{255, 255, 255};

int countInk(const Canvas& c)
{
	int n = 0;
	for (int y = 0; y < c.height(); ++y)
		for (int x = 0; x < c.width(); ++x) n += c.get(x, y) != kWhite;
	return n;
}

CameraDef lookDownMinusZ()
{
	// eye on +Z looking at the origin: camera right = +X, camera up = +Y
	CameraDef cam;
	cam.eye = btVector3(0, 0, 20);
	cam.target = btVector3(0, 0, 0);
	cam.up = btVector3(0, 1, 0);
	cam.fov_y_deg = 60;
	return cam;
}

TEST(DebugDrawRenderer, PinholeProjectionMatchesTheClosedForm)
{
	Canvas c(201, 101);
	DebugDrawRenderer r(c, lookDownMinusZ());
	double px, py;
	ASSERT_TRUE(r.project(btVector3(0, 0, 0), px, py));
	EXPECT_NEAR(px, 100.0, 1e-9);
	EXPECT_NEAR(py, 50.0, 1e-9);
	// focal length f = (H/2) / tan(fov/2); a point (x, y) at depth D lands at cx + f x/D, cy - f y/D
	const double f = 50.5 / std::tan(30.0 * M_PI / 180.0);
	ASSERT_TRUE(r.project(btVector3(3, 2, -10), px, py));  // depth 30 m
	EXPECT_NEAR(px, 100.0 + f * 3 / 30, 1e-9);
	EXPECT_NEAR(py, 50.0 - f * 2 / 30, 1e-9);
	// the top of the field of view at the target distance maps to the top edge (y = -0.5 + ...)
	ASSERT_TRUE(r.project(btVector3(0, 20 * std::tan(30.0 * M_PI / 180.0), 0), px, py));
	EXPECT_NEAR(py, 50.0 - 50.5, 1e-9);
	// behind the eye: not projected
	EXPECT_FALSE(r.project(btVector3(0, 0, 25), px, py));
	EXPECT_NEAR(r.depth(btVector3(1, 2, 5)), 15.0, 1e-12);
}

TEST(DebugDrawRenderer, OrthographicScaleIsIndependentOfDepth)
{
	Canvas c(100, 80);
	CameraDef cam = lookDownMinusZ();
	cam.orthographic = true;
	cam.ortho_height = 40;  // 2 px per metre
	DebugDrawRenderer r(c, cam);
	double ax, ay, bx, by;
	ASSERT_TRUE(r.project(btVector3(5, -3, 0), ax, ay));
	ASSERT_TRUE(r.project(btVector3(5, -3, -100), bx, by));
	EXPECT_NEAR(ax, 49.5 + 10, 1e-9);
	EXPECT_NEAR(ay, 39.5 + 6, 1e-9);
	EXPECT_NEAR(bx, ax, 1e-9);
	EXPECT_NEAR(by, ay, 1e-9);
}

TEST(DebugDrawRenderer, WorldYIsUpAndXIsRightForAnObliqueCamera)
{
	Canvas c(300, 200);
	CameraDef cam;
	cam.eye = btVector3(20, 15, 40);
	cam.target = btVector3(0, 0, 0);
	DebugDrawRenderer r(c, cam);
	double x0, y0, x1, y1, x2, y2;
	r.project(btVector3(0, 0, 0), x0, y0);
	r.project(btVector3(0, 5, 0), x1, y1);
	r.project(btVector3(5, 0, 0), x2, y2);
	EXPECT_LT(y1, y0 - 10);  // up is up
	EXPECT_GT(x2, x0 + 10);  // +X appears to the right when looking from +Z
}

TEST(DebugDrawRenderer, LinesThroughTheNearPlaneAreClipped)
{
	Canvas c(101, 101);
	CameraDef cam = lookDownMinusZ();
	DebugDrawRenderer r(c, cam);
	// a line from behind the eye to the target: only the part in front is drawn, and it ends on
	// the target pixel (the image centre)
	r.drawLine(btVector3(0, -1, 40), btVector3(0, -1, 0), btVector3(0, 0, 0));
	EXPECT_EQ(r.linesDrawn(), 1u);
	double px, py;
	r.project(btVector3(0, -1, 0), px, py);
	EXPECT_NE(c.get(int(std::lround(px)), int(std::lround(py))), kWhite);
	// everything is on the lower half (y = -1 is below the eye) and on the centre column
	for (int y = 0; y < 101; ++y)
		for (int x = 0; x < 101; ++x)
			if (c.get(x, y) != kWhite)
			{
				EXPECT_GT(y, 50);
				EXPECT_EQ(x, 50);
			}
	// wholly behind the eye: nothing
	Canvas d(50, 50);
	DebugDrawRenderer rd(d, cam);
	rd.drawLine(btVector3(-5, 0, 30), btVector3(5, 0, 25), btVector3(0, 0, 0));
	EXPECT_EQ(countInk(d), 0);
	EXPECT_EQ(rd.linesDrawn(), 0u);
}

TEST(DebugDrawRenderer, BulletDefaultBoxGoesThroughDrawLine)
{
	// btIDebugDraw::drawBox is built on drawLine: 12 edges, an orthographic front view of a
	// cube shows its outline square, whose corners are at the closed-form pixels
	Canvas c(100, 100);
	CameraDef cam = lookDownMinusZ();
	cam.orthographic = true;
	cam.ortho_height = 20;  // 5 px per metre
	DebugDrawRenderer r(c, cam);
	r.drawBox(btVector3(-2, -2, -2), btVector3(2, 2, 2), btVector3(1, 0, 0));
	EXPECT_EQ(r.linesDrawn(), 12u);
	EXPECT_EQ(c.get(int(std::lround(49.5 - 10)), int(std::lround(49.5 - 10))), (Rgb{255, 0, 0}));
	EXPECT_EQ(c.get(50, 50), kWhite);  // the inside stays empty (wireframe)
	// the outline: 4 edges of 21 px each seen edge-on (front and back coincide), corners shared
	EXPECT_EQ(countInk(c), 4 * 20);
}

TEST(DebugDrawRenderer, ColourTextModeAndWarnings)
{
	EXPECT_EQ(DebugDrawRenderer::toRgb(btVector3(1, 0.5, 0)), (Rgb{255, 128, 0}));
	EXPECT_EQ(DebugDrawRenderer::toRgb(btVector3(2, -1, std::nan(""))), (Rgb{255, 0, 0}));
	Canvas c(100, 100);
	DebugDrawRenderer r(c, lookDownMinusZ());
	r.setDebugMode(btIDebugDraw::DBG_DrawWireframe | btIDebugDraw::DBG_DrawContactPoints);
	EXPECT_EQ(r.getDebugMode(), btIDebugDraw::DBG_DrawWireframe | btIDebugDraw::DBG_DrawContactPoints);
	r.draw3dText(btVector3(0, 0, 0), "Hi");
	EXPECT_GT(countInk(c), 0);
	EXPECT_EQ(c.get(49, 50), kWhite);  // the text starts at the projected point (49.5 rounds to 50)
	r.reportErrorWarning("test warning");
	ASSERT_EQ(r.warnings().size(), 1u);
	EXPECT_EQ(r.warnings()[0], "test warning");
}

TEST(DebugDrawRenderer, BadCamerasAreRejected)
{
	Canvas c(10, 10);
	CameraDef cam;
	cam.target = cam.eye;
	EXPECT_THROW(DebugDrawRenderer(c, cam), wb::InputError);
	cam = CameraDef();
	cam.up = cam.target - cam.eye;
	EXPECT_THROW(DebugDrawRenderer(c, cam), wb::InputError);
	cam = CameraDef();
	cam.fov_y_deg = 180;
	EXPECT_THROW(DebugDrawRenderer(c, cam), wb::InputError);
	cam = CameraDef();
	cam.orthographic = true;
	cam.ortho_height = 0;
	EXPECT_THROW(DebugDrawRenderer(c, cam), wb::InputError);
	cam = CameraDef();
	cam.eye.setX(std::nan(""));
	EXPECT_THROW(DebugDrawRenderer(c, cam), wb::InputError);
}

}  // namespace

namespace {

TEST(DebugDrawRenderer, BulletWorldDebugDrawGoesThroughTheRenderer)
{
	// a world with one static box drawn by Bullet itself (btCollisionWorld::debugDrawWorld ->
	// debugDrawObject -> drawBox -> drawLine): 12 wireframe edges, plus 12 AABB edges in Aabb mode
	btDefaultCollisionConfiguration config;
	btCollisionDispatcher dispatcher(&config);
	btDbvtBroadphase broadphase;
	btSequentialImpulseConstraintSolver solver;
	btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
	btBoxShape shape(btVector3(2, 2, 2));
	btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, &shape);
	btRigidBody box(info);
	world.addRigidBody(&box);

	wb::Canvas c(100, 100);
	wb::CameraDef cam = lookDownMinusZ();
	cam.orthographic = true;
	cam.ortho_height = 20;
	wb::DebugDrawRenderer r(c, cam);
	world.setDebugDrawer(&r);
	r.setDebugMode(btIDebugDraw::DBG_DrawWireframe);
	world.debugDrawWorld();
	EXPECT_EQ(r.linesDrawn(), 12u);
	EXPECT_NE(c.get(40, 40), kWhite);  // the corner (-2, 2) at 5 px per metre
	r.setDebugMode(btIDebugDraw::DBG_DrawWireframe | btIDebugDraw::DBG_DrawAabb);
	world.debugDrawWorld();
	EXPECT_EQ(r.linesDrawn(), 12u + 24u);
	world.removeRigidBody(&box);
}

}  // namespace
