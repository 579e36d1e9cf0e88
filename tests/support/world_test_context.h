// windborne tests: a double-precision Bullet world with ground, plates and the aerodynamics
// plugin in one or two lines (after Jolt's UnitTests/PhysicsTestContext):
//
//   wb::test::WorldTestContext ctx(&model, &wind);   // gravity (0, -9.81, 0), ground at y = 0
//   wb::Plate& plate = ctx.addPlate(def);            // in the world and registered with the plugin
//   ctx.run(1.0 / 240, 240);                          // 240 x stepSimulation(1/240, 0)
//
// Header-only; tests/plugin is compiled with tests/support on the include path.
#ifndef WINDBORNE_TESTS_WORLD_TEST_CONTEXT_H
#define WINDBORNE_TESTS_WORLD_TEST_CONTEXT_H

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

#include <btBulletDynamicsCommon.h>

#include "windborne/aero_plugin.h"
#include "windborne/force_model.h"
#include "windborne/plate.h"
#include "windborne/wind_field.h"

namespace wb {
namespace test {

// The same wind everywhere, defined here so that mechanics tests need no wind_field.cpp.
class ConstantWind : public WindField {
public:
	explicit ConstantWind(const btVector3& u_air_W = btVector3(0, 0, 0)) : m_u(u_air_W) {}
	void velocity(double, const btVector3*, btVector3* u_air_W, std::size_t n) const override
	{
		for (std::size_t i = 0; i < n; ++i) u_air_W[i] = m_u;
	}
	btVector3 m_u;
};

// A constant aerodynamic force and moment on every body, world frame [N], [N m].
class ConstantLoadModel : public ForceModel {
public:
	ConstantLoadModel(const btVector3& F_W, const btVector3& M_W = btVector3(0, 0, 0)) : m_F(F_W), m_M(M_W) {}
	std::string name() const override { return "test-constant"; }
	void computeLoads(const AeroContext&, const AeroBody*, AeroLoad* loads, std::size_t n) override
	{
		for (std::size_t i = 0; i < n; ++i) loads[i] = AeroLoad{m_F, m_M};
		++calls;
	}
	btVector3 m_F, m_M;
	int calls = 0;
};

// Linear drag on the relative air velocity: F_W = c (u_air_W - v_WP) [N], c [kg/s]; optional
// rotational drag M_W = -c_rot w_WP [N m], c_rot [kg m^2/s].
class LinearDragModel : public ForceModel {
public:
	explicit LinearDragModel(double c, double c_rot = 0) : m_c(c), m_cRot(c_rot) {}
	std::string name() const override { return "test-linear-drag"; }
	void computeLoads(const AeroContext& ctx, const AeroBody* bodies, AeroLoad* loads, std::size_t n) override
	{
		for (std::size_t i = 0; i < n; ++i)
		{
			btVector3 u(0, 0, 0);
			ctx.wind->velocity(ctx.t, &bodies[i].state.x_WP, &u, 1);
			loads[i].F_W = m_c * (u - bodies[i].state.v_WP);
			loads[i].M_W = -m_cRot * bodies[i].state.w_WP;
		}
		++calls;
	}
	double m_c, m_cRot;
	int calls = 0;
};

// No load at all (the context's default model).
class ZeroLoadModel : public ForceModel {
public:
	std::string name() const override { return "test-zero"; }
	void computeLoads(const AeroContext&, const AeroBody*, AeroLoad* loads, std::size_t n) override
	{
		for (std::size_t i = 0; i < n; ++i) loads[i] = AeroLoad{};
	}
};

struct WorldTestOptions {
	bool ground = true;                       // static plane y = 0
	btVector3 gravity{0, -9.81, 0};           // set explicitly (Bullet's default is (0, -10, 0))
	Gyroscopic gyroscopic = Gyroscopic::TorqueFreeRk4;
	double air_density = 1.225;               // [kg/m^3]
	bool install = true;                      // install() the plugin (pre-tick slot + action)
};

// the options of a world without the ground plane
inline WorldTestOptions noGround()
{
	WorldTestOptions o;
	o.ground = false;
	return o;
}

// the default plate (the seed's reference plate) with its centroid at x_WP [m]
inline PlateDef plateAt(const btVector3& x_WP)
{
	PlateDef def;
	def.x_WP = x_WP;
	return def;
}

class WorldTestContext {
public:
	// model == nullptr: no aerodynamic load; wind == nullptr: still air.
	explicit WorldTestContext(ForceModel* model = nullptr, const WindField* wind = nullptr,
	                          const WorldTestOptions& opt = WorldTestOptions())
	    : m_dispatcher(&m_config),
	      m_world(&m_dispatcher, &m_broadphase, &m_solver, &m_config)
	{
		m_world.setGravity(opt.gravity);
		if (opt.ground)
		{
			m_groundShape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0);
			btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, m_groundShape.get());
			info.m_friction = 0.5;
			m_ground = std::make_unique<btRigidBody>(info);
			m_world.addRigidBody(m_ground.get());
		}
		AeroPluginDef def;
		def.air_density = opt.air_density;
		def.wind = wind ? wind : &m_stillAir;
		def.model = model ? model : &m_zeroModel;
		def.gyroscopic = opt.gyroscopic;
		m_plugin = std::make_unique<AeroPlugin>(def);
		if (opt.install) m_plugin->install(&m_world);
	}

	~WorldTestContext()
	{
		m_plugin->uninstall();
		for (auto& p : m_plates) m_world.removeRigidBody(p->body());
		for (auto& b : m_statics) m_world.removeRigidBody(b.get());
		if (m_ground) m_world.removeRigidBody(m_ground.get());
		m_plugin.reset();
	}

	WorldTestContext(const WorldTestContext&) = delete;
	WorldTestContext& operator=(const WorldTestContext&) = delete;

	// Creates a plate, adds it to the world and registers it with the plugin (model == nullptr:
	// the plugin's default model).
	Plate& addPlate(const PlateDef& def, ForceModel* model = nullptr)
	{
		m_plates.push_back(std::make_unique<Plate>(def));
		Plate& p = *m_plates.back();
		m_world.addRigidBody(p.body());
		m_plugin->addPlate(p, model);
		return p;
	}

	// A static box obstacle with half extents [m] centred at x_W [m].
	btRigidBody* addStaticBox(const btVector3& halfExtents, const btVector3& x_W)
	{
		m_shapes.push_back(std::make_unique<btBoxShape>(halfExtents));
		btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, m_shapes.back().get());
		info.m_startWorldTransform.setOrigin(x_W);
		m_statics.push_back(std::make_unique<btRigidBody>(info));
		m_world.addRigidBody(m_statics.back().get());
		return m_statics.back().get();
	}

	// One substep of exactly dt [s] (stepSimulation(dt, 0)).
	void step(double dt) { m_world.stepSimulation(dt, 0); }
	// n such steps.
	void run(double dt, int n)
	{
		for (int i = 0; i < n; ++i) step(dt);
	}
	// Bullet's fixed-substep form; throws if Bullet would drop simulated time (third_party_notes/bullet.md).
	int stepFixed(double timeStep, int maxSubSteps, double fixedTimeStep)
	{
		const int k = m_world.stepSimulation(timeStep, maxSubSteps, fixedTimeStep);
		if (k > maxSubSteps) throw std::runtime_error("stepSimulation dropped simulated time");
		return k;
	}

	btDiscreteDynamicsWorld& world() { return m_world; }
	AeroPlugin& plugin() { return *m_plugin; }
	Plate& plate(std::size_t i = 0) { return *m_plates.at(i); }
	btRigidBody* ground() { return m_ground.get(); }
	double time() const { return m_plugin->time(); }

private:
	btDefaultCollisionConfiguration m_config;
	btCollisionDispatcher m_dispatcher;
	btDbvtBroadphase m_broadphase;
	btSequentialImpulseConstraintSolver m_solver;
	btDiscreteDynamicsWorld m_world;
	ConstantWind m_stillAir;
	ZeroLoadModel m_zeroModel;
	std::unique_ptr<btStaticPlaneShape> m_groundShape;
	std::unique_ptr<btRigidBody> m_ground;
	std::vector<std::unique_ptr<btBoxShape>> m_shapes;
	std::vector<std::unique_ptr<btRigidBody>> m_statics;
	std::vector<std::unique_ptr<Plate>> m_plates;
	std::unique_ptr<AeroPlugin> m_plugin;
};

}  // namespace test
}  // namespace wb

#endif
