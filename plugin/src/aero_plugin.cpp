// windborne: the aerodynamics plugin (see the substep contract in aero_plugin.h).
#include "windborne/aero_plugin.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <LinearMath/btIDebugDraw.h>

#include "windborne/errors.h"
#include "windborne/rigid_motion.h"

namespace wb {

// Bullet's rigid-body flags (btRigidBody.h): the three gyroscopic treatments.
constexpr int kGyroFlags = BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                           BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY;
// ANGULAR_MOTION_THRESHOLD of btTransformUtil.h: beyond it the orientation update is distorted
constexpr double kRotationLimit = 0.25 * SIMD_PI;
// the guard compares |w|^2 dt^2 with its square (no square root per body)
constexpr double kRotationLimit2 = kRotationLimit * kRotationLimit;

struct AeroPlugin::Entry {
	btRigidBody* body = nullptr;
	BodyShape shape;
	ForceModel* model = nullptr;
	int id = 0;
	mutable AeroLoad load;               // copy of *applied made by lastLoad() (a stable reference)
	const AeroLoad* applied = nullptr;   // load of the last substep, in its group's loads
	ImpactRecord impact;
	const BodyState* start = nullptr;    // state at the start of the current substep, in its group
	bool haveStart = false;
	// what the body had before the plugin took it over (restored by removeBody)
	int savedFlags = 0;
	int savedActivation = 0;
	btVector3 savedLinearFactor{1, 1, 1};
	btVector3 savedAngularFactor{1, 1, 1};
};

namespace {

bool finite(const btVector3& v)
{
	return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

bool finite(const btMatrix3x3& m)
{
	return finite(m.getRow(0)) && finite(m.getRow(1)) && finite(m.getRow(2));
}

std::string vec(const btVector3& v)
{
	std::ostringstream s;
	s.precision(10);
	s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
	return s.str();
}

[[noreturn]] void simulationFail(int index, double t, const std::string& what)
{
	std::ostringstream s;
	s.precision(10);
	s << "body " << index << " at t = " << t << " s: " << what;
	throw SimulationError(s.str());
}

// principal inertia from Bullet's inverse diagonal; an infinite component (inverse 0) stays 0
// here and is flagged by the caller
btVector3 inertiaFromInverse(const btVector3& invI)
{
	btVector3 I(0, 0, 0);
	for (int i = 0; i < 3; ++i)
		I[i] = invI[i] > 0 ? 1.0 / invI[i] : 0.0;
	return I;
}

// the guard's test |w| dt < pi/4, squared (no square root; the same test on every path)
bool rotationOk(const btVector3& w_W, double dt2)
{
	return w_W.length2() * dt2 < kRotationLimit2;
}

void checkRotation(int index, double t, const btVector3& w_W, double dt, const char* when)
{
	if (!rotationOk(w_W, dt * dt))
	{
		const double wn = w_W.length();
		std::ostringstream s;
		s.precision(10);
		s << "rotation guard (" << when << "): |w_WP| = " << wn << " rad/s with dt = " << dt
		  << " s gives |w| dt = " << wn * dt << " rad, which must be < pi/4 = " << kRotationLimit
		  << " rad (Bullet's ANGULAR_MOTION_THRESHOLD distorts larger rotations); reduce dt";
		simulationFail(index, t, s.str());
	}
}

// one cheap finiteness test: the sum of finite numbers is finite unless it overflows, so a
// non-finite sum sends the caller to the exact per-component checks (which then name the culprit
// or find none)
double sum(const btVector3& v)
{
	return v.x() + v.y() + v.z();
}

double sum(const btMatrix3x3& m)
{
	return sum(m.getRow(0)) + sum(m.getRow(1)) + sum(m.getRow(2));
}

// The bodies are scattered on the heap: fetch the cache lines of the body `ahead` iterations
// away, so that its fields are in cache when the loop reaches it (a hint: no effect on results).
constexpr std::size_t kPrefetchAhead = 8;

// GCC/Clang's prefetch builtin; nothing on other compilers
inline void prefetch(const void* p)
{
#if defined(__GNUC__) || defined(__clang__)
	__builtin_prefetch(p);
#else
	(void)p;
#endif
}

void prefetchRange(const void* begin, const void* end)
{
	for (const char* p = static_cast<const char*>(begin); p < static_cast<const char*>(end); p += 64)
		prefetch(p);
	prefetch(static_cast<const char*>(end) - 1);
}

// what the state gather reads: the transform and the velocities
void prefetchState(const btRigidBody* b)
{
	const btTransform& X = b->getCenterOfMassTransform();
	prefetchRange(&X, &X + 1);
	prefetchRange(&b->getLinearVelocity(), &b->getAngularVelocity() + 1);
}

// what the impulse loop reads and writes: inertia, velocities, factors, inverse mass
void prefetchImpulse(const btRigidBody* b)
{
	prefetchRange(&b->getInvInertiaTensorWorld(), &b->getInvInertiaDiagLocal() + 1);
	prefetch(&b->getAngularFactor());
}

// +0 (not -0)
bool plusZero(double x)
{
	return x == 0 && !std::signbit(x);
}

// True when the RK4 torque-free update followed by the angular-factor filter would give back
// exactly (bit for bit) the angular velocity the body has: either w_WP = (+0, +0, +0), or
// w_WP = (+0, +0, w_z) with the body's z axis exactly the world Z axis (the planar bodies of the
// 3DOF models). Then w_P has zero x and y, w x I w is exactly zero, every RK4 stage is zero, and
// w_W + (w_W' - w_W) * factor rounds back to w_W (a -0 in w_z would turn into +0: not skipped).
bool rk4IsIdentity(const BodyState& s)
{
	const btVector3& w = s.w_WP;
	if (!plusZero(w.x()) || !plusZero(w.y())) return false;
	if (w.z() == 0) return !std::signbit(w.z());
	const btMatrix3x3& R = s.R_WP;
	return R[0][2] == 0 && R[1][2] == 0 && R[2][0] == 0 && R[2][1] == 0 && R[2][2] == 1;
}

// installed plugins by world: the pre-tick callback does not trust the shared user-info pointer
std::mutex& registryMutex()
{
	static std::mutex m;
	return m;
}

std::map<const btDynamicsWorld*, AeroPlugin*>& registry()
{
	static std::map<const btDynamicsWorld*, AeroPlugin*> r;
	return r;
}

}  // namespace

AeroPlugin::AeroPlugin(const AeroPluginDef& def) : m_def(def)
{
	requirePositive("air_density", def.air_density, "kg/m^3");
	if (def.wind == nullptr)
		throw InputError("wind = null is out of range: AeroPluginDef.wind must point to a WindField");
	requireClosed("contact_distance", def.contact_distance, 0, std::numeric_limits<double>::max(), "m");
	if (def.gyroscopic != Gyroscopic::TorqueFreeRk4 && def.gyroscopic != Gyroscopic::BulletImplicit)
		throw InputError("gyroscopic = " + std::to_string(int(def.gyroscopic)) +
		                 " is out of range: must be TorqueFreeRk4 or BulletImplicit");
}

AeroPlugin::~AeroPlugin()
{
	uninstall();
	// the bodies are not ours and may already be destroyed: the models forget them, the bodies
	// are not touched
	for (Entry* e : m_entries)
	{
		e->model->removeBody(e->id);
		delete e;
	}
}

int AeroPlugin::addBody(btRigidBody* body, const PlateGeometry& geometry, ForceModel* model)
{
	requirePositive("geometry.length", geometry.length, "m");
	requirePositive("geometry.width", geometry.width, "m");
	requirePositive("geometry.thickness", geometry.thickness, "m");
	return addBody(body, BodyShape::plate(geometry), model);
}

int AeroPlugin::addBody(btRigidBody* body, const BodyShape& shape, ForceModel* model)
{
	if (body == nullptr)
		throw InputError("body = null is out of range: addBody needs a btRigidBody");
	for (std::size_t i = 0; i < m_entries.size(); ++i)
		if (m_entries[i]->body == body)
			throw InputError("body is already registered with this AeroPlugin (index " + std::to_string(i) + ")");
	if (body->getInvMass() <= 0)
		throw InputError("body inverse mass = " + std::to_string(body->getInvMass()) +
		                 " is out of range: the aerodynamics plugin needs a dynamic body (mass > 0)");
	validate(shape);
	ForceModel* m = model ? model : m_def.model;
	if (m == nullptr)
		throw InputError("model = null is out of range: pass a ForceModel to addBody or set AeroPluginDef.model");

	Entry* e = new Entry;
	e->body = body;
	e->shape = shape;
	e->model = m;
	e->id = m_nextId;
	e->savedFlags = body->getFlags();
	e->savedActivation = body->getActivationState();
	e->savedLinearFactor = body->getLinearFactor();
	e->savedAngularFactor = body->getAngularFactor();

	// 3DOF models: the body must already be in planar motion, then stays there
	if (m->planar())
	{
		const btVector3 v = body->getLinearVelocity(), w = body->getAngularVelocity();
		const btVector3 span_W = body->getCenterOfMassTransform().getBasis().getColumn(2);
		if (v.z() != 0 || w.x() != 0 || w.y() != 0 || span_W.cross(btVector3(0, 0, 1)).length() > 1e-9 ||
		    span_W.z() < 0)
		{
			delete e;
			throw InputError("body state v_WP = " + vec(v) + " m/s, w_WP = " + vec(w) + " rad/s, span axis " +
			                 vec(span_W) + " is out of range for the planar model '" + m->name() +
			                 "': needs v_z = 0, w_x = w_y = 0 and the span axis along +Z");
		}
		body->setLinearFactor(btVector3(1, 1, 0));
		body->setAngularFactor(btVector3(0, 0, 1));
	}
	// the model learns the body (shape, mass properties, state, allowed motion); it may refuse it
	AeroBodyDef def;
	def.id = e->id;
	def.name = "body " + std::to_string(m_entries.size());
	def.shape = shape;
	def.mass = 1.0 / body->getInvMass();
	def.inertia_P = inertiaFromInverse(body->getInvInertiaDiagLocal());
	const btTransform& X = body->getCenterOfMassTransform();
	def.state = BodyState{X.getOrigin(), X.getBasis(), body->getLinearVelocity(), body->getAngularVelocity()};
	def.linear_factor = body->getLinearFactor();
	def.angular_factor = body->getAngularFactor();
	def.t = m_time;
	def.wind = m_def.wind;
	def.air_density = m_def.air_density;
	def.gravity_W = m_world ? m_world->getGravity() : m_def.gravity_W;
	try
	{
		m->addBody(def);
	}
	catch (...)
	{
		body->setLinearFactor(e->savedLinearFactor);
		body->setAngularFactor(e->savedAngularFactor);
		delete e;
		throw;
	}
	++m_nextId;
	// gyroscopic treatment (third_party_notes/bullet.md)
	if (m_def.gyroscopic == Gyroscopic::TorqueFreeRk4)
		body->setFlags(body->getFlags() & ~kGyroFlags);
	else
		body->setFlags((body->getFlags() & ~kGyroFlags) | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
	// a sleeping body ignores impulses (third_party_notes/bullet.md)
	body->forceActivationState(DISABLE_DEACTIVATION);

	m_entries.push_back(e);
	m_byBody[body] = e;
	++m_pendingImpacts;
	m_groupsDirty = true;
	return int(m_entries.size()) - 1;
}

int AeroPlugin::addPlate(Plate& plate, ForceModel* model)
{
	return addBody(plate.body(), plate.geometry(), model);
}

int AeroPlugin::addDebris(Debris& debris, ForceModel* model)
{
	return addBody(debris.body(), debris.shape(), model);
}

void AeroPlugin::removeBody(btRigidBody* body)
{
	for (std::size_t i = 0; i < m_entries.size(); ++i)
	{
		Entry* e = m_entries[i];
		if (e->body != body) continue;
		e->model->removeBody(e->id);
		body->setFlags(e->savedFlags);
		body->setLinearFactor(e->savedLinearFactor);
		body->setAngularFactor(e->savedAngularFactor);
		body->forceActivationState(e->savedActivation);
		m_byBody.erase(body);
		if (!e->impact.happened) --m_pendingImpacts;
		delete e;
		m_entries.erase(m_entries.begin() + std::ptrdiff_t(i));
		// the group arrays stay as they are (other entries' start pointers stay valid) until the
		// next substep rebuilds them
		m_groupsDirty = true;
		return;
	}
	throw InputError("body is not registered with this AeroPlugin (removeBody)");
}

int AeroPlugin::bodyCount() const
{
	return int(m_entries.size());
}

void AeroPlugin::install(btDiscreteDynamicsWorld* world)
{
	if (world == nullptr)
		throw InputError("world = null is out of range: install needs a btDiscreteDynamicsWorld");
	if (m_world != nullptr)
		throw InputError("AeroPlugin is already installed in a world (one plugin per world; call uninstall first)");
	{
		std::lock_guard<std::mutex> lock(registryMutex());
		if (registry().count(world))
			throw InputError("world already has an installed AeroPlugin (one plugin per world: it has one pre-tick slot)");
		registry()[world] = this;
	}
	m_world = world;
	// the single pre-tick slot and the shared user-info pointer (third_party_notes/bullet.md)
	world->setInternalTickCallback(&AeroPlugin::preTick, this, true);
	world->addAction(this);
}

void AeroPlugin::uninstall()
{
	if (m_world == nullptr) return;
	{
		std::lock_guard<std::mutex> lock(registryMutex());
		registry().erase(m_world);
	}
	m_world->setInternalTickCallback(nullptr, m_world->getWorldUserInfo() == this ? nullptr : m_world->getWorldUserInfo(),
	                                 true);
	m_world->removeAction(this);
	m_world = nullptr;
}

void AeroPlugin::preTick(btDynamicsWorld* world, btScalar dt)
{
	AeroPlugin* self = nullptr;
	{
		std::lock_guard<std::mutex> lock(registryMutex());
		auto it = registry().find(world);
		if (it != registry().end()) self = it->second;
	}
	if (self == nullptr)
		throw SimulationError("AeroPlugin pre-tick: no plugin is installed for this world (uninstalled while the "
		                      "callback was still set?)");
	self->applyAerodynamics(dt);
}

void AeroPlugin::rebuildGroups()
{
	// one group per model in order of first registration; members in registration order
	m_groups.clear();
	for (std::size_t i = 0; i < m_entries.size(); ++i)
	{
		Entry* e = m_entries[i];
		Group* g = nullptr;
		for (Group& h : m_groups)
			if (h.model == e->model)
			{
				g = &h;
				break;
			}
		if (g == nullptr)
		{
			m_groups.emplace_back();
			g = &m_groups.back();
			g->model = e->model;
		}
		AeroBody b;
		b.shape = e->shape;
		b.geometry = e->shape.plateGeometry();
		b.state.R_WP.setIdentity();  // the state is written at every substep
		b.id = e->id;
		g->bodies.push_back(b);
		g->rigid.push_back(e->body);
		g->entry.push_back(e);
		g->index.push_back(i);
	}
	m_hot.assign(m_entries.size(), Hot{});
	for (Group& g : m_groups)
	{
		g.loads.assign(g.bodies.size(), AeroLoad{});
		for (std::size_t k = 0; k < g.bodies.size(); ++k)
		{
			Entry* e = g.entry[k];
			e->start = &g.bodies[k].state;
			e->haveStart = true;  // written by the caller right after the rebuild
			e->applied = &g.loads[k];
			Hot& h = m_hot[g.index[k]];
			h.body = e->body;
			h.start = e->start;
			h.load = e->applied;
		}
	}
	m_groupsDirty = false;
}

void AeroPlugin::checkStartStates(double t0, double dt) const
{
	// the exact checks in registration order: the first culprit is named as precisely as ever
	for (std::size_t i = 0; i < m_entries.size(); ++i)
	{
		const BodyState& s = *m_entries[i]->start;
		if (!finite(s.x_WP)) simulationFail(int(i), t0, "x_WP = " + vec(s.x_WP) + " m is not finite");
		if (!finite(s.R_WP)) simulationFail(int(i), t0, "R_WP is not finite");
		if (!finite(s.v_WP)) simulationFail(int(i), t0, "v_WP = " + vec(s.v_WP) + " m/s is not finite");
		if (!finite(s.w_WP)) simulationFail(int(i), t0, "w_WP = " + vec(s.w_WP) + " rad/s is not finite");
		checkRotation(int(i), t0, s.w_WP, dt, "start of substep");
	}
}

void AeroPlugin::checkLoads(const Group& g, double t0) const
{
	for (std::size_t k = 0; k < g.loads.size(); ++k)
	{
		const AeroLoad& L = g.loads[k];
		const int j = int(g.index[k]);
		if (!finite(L.F_W))
			simulationFail(j, t0, "model '" + g.model->name() + "' returned F_W = " + vec(L.F_W) + " N, not finite");
		if (!finite(L.M_W))
			simulationFail(j, t0, "model '" + g.model->name() + "' returned M_W = " + vec(L.M_W) + " N m, not finite");
	}
}

void AeroPlugin::applyAerodynamics(btScalar dt)
{
	if (!std::isfinite(dt) || !(dt > 0))
	{
		std::ostringstream s;
		s.precision(10);
		s << "applyAerodynamics: dt = " << dt << " s is out of range: must be finite and > 0 s";
		throw SimulationError(s.str());
	}
	const double t0 = m_time;
	m_substepStart = t0;
	const double dt2 = double(dt) * double(dt);
	if (m_groupsDirty) rebuildGroups();

	// 1. the state at t(n), the start of the substep, written straight into the model batches;
	// one finiteness and rotation test per body, the exact checks only if one fails
	bool ok = true;
	for (Group& g : m_groups)
	{
		AeroBody* ab = g.bodies.data();
		btRigidBody* const* rb = g.rigid.data();
		const std::size_t m = g.bodies.size();
		for (std::size_t k = 0; k < m; ++k)
		{
			if (k + kPrefetchAhead < m) prefetchState(rb[k + kPrefetchAhead]);
			const btRigidBody* b = rb[k];
			BodyState& s = ab[k].state;
			const btTransform& X_WP = b->getCenterOfMassTransform();
			s.x_WP = X_WP.getOrigin();
			s.R_WP = X_WP.getBasis();
			s.v_WP = b->getLinearVelocity();
			s.w_WP = b->getAngularVelocity();
			RigidMassProperties& mp = ab[k].mass;
			mp.inv_mass = b->getInvMass();
			mp.inv_inertia_P = b->getInvInertiaDiagLocal();
			mp.linear_factor = b->getLinearFactor();
			mp.angular_factor = b->getAngularFactor();
			const double all = sum(s.x_WP) + sum(s.R_WP) + sum(s.v_WP) + sum(s.w_WP);
			ok = ok & std::isfinite(all) & rotationOk(s.w_WP, dt2);
		}
	}
	if (!ok) checkStartStates(t0, dt);

	// 2. loads, one computeLoads call per model with all its bodies
	AeroContext ctx;
	ctx.t = t0;
	ctx.dt = dt;
	ctx.air_density = m_def.air_density;
	ctx.wind = m_def.wind;
	ctx.gravity_W = m_world ? m_world->getGravity() : m_def.gravity_W;
	for (Group& g : m_groups)
	{
		const std::size_t m = g.bodies.size();
		std::fill(g.loads.begin(), g.loads.end(), AeroLoad{});  // a model may leave a zero load unwritten
		g.model->computeLoads(ctx, g.bodies.data(), g.loads.data(), m);
		bool fine = true;
		for (std::size_t k = 0; k < m; ++k)
		{
			const AeroLoad& L = g.loads[k];
			fine = fine & std::isfinite(sum(L.F_W) + sum(L.M_W));
		}
		if (!fine) checkLoads(g, t0);
	}

	// 3. torque-free rotation (RK4 in the body frame), 4. the loads as impulses
	const bool rk4 = m_def.gyroscopic == Gyroscopic::TorqueFreeRk4;
	const std::size_t n = m_hot.size();
	Hot* hot = m_hot.data();
	for (std::size_t i = 0; i < n; ++i)
	{
		if (i + kPrefetchAhead < n) prefetchImpulse(hot[i + kPrefetchAhead].body);
		Hot& h = hot[i];
		btRigidBody* b = h.body;
		const BodyState& s = *h.start;
		if (rk4)
		{
			const btVector3& invI = b->getInvInertiaDiagLocal();
			if (invI.x() > 0 && invI.y() > 0 && invI.z() > 0 && !rk4IsIdentity(s))
			{
				// I from Bullet's inverse diagonal, recomputed whenever that diagonal changes (a
				// user's setMassProps / updateInertiaTensor is detected, not assumed away)
				if (!(invI.x() == h.invI.x() && invI.y() == h.invI.y() && invI.z() == h.invI.z()))
				{
					h.invI = invI;
					h.I = inertiaFromInverse(invI);
				}
				// skipped only where the update is the identity bit for bit (see rk4IsIdentity)
				const btMatrix3x3& R_WP = s.R_WP;
				const btVector3 w_P = R_WP.transpose() * s.w_WP;
				const btVector3 w_W = R_WP * torqueFreeRk4(w_P, h.I, h.invI, dt);
				// the angular factor filters the change as it filters any torque
				b->setAngularVelocity(s.w_WP + (w_W - s.w_WP) * b->getAngularFactor());
			}
		}
		const AeroLoad& L = *h.load;
		b->applyCentralImpulse(L.F_W * dt);
		b->applyTorqueImpulse(L.M_W * dt);
		const btVector3& v = b->getLinearVelocity();
		const btVector3& w = b->getAngularVelocity();
		if (!(std::isfinite(sum(v) + sum(w)) & rotationOk(w, dt2)))
		{
			if (!finite(v) || !finite(w))
				simulationFail(int(i), t0, "velocity after the aerodynamic impulse is not finite: v_WP = " + vec(v) +
				                             " m/s, w_WP = " + vec(w) + " rad/s");
			checkRotation(int(i), t0, w, dt, "after the aerodynamic impulse");
		}
	}
	m_time = t0 + dt;
}

void AeroPlugin::updateAction(btCollisionWorld* world, btScalar dt)
{
	// first contact per body: a manifold point closer than contact_distance, or one at which the
	// contact solver pushed in this substep (a speculative point, e.g. a CCD predictive contact
	// that stopped the body at the surface before it could touch)
	if (m_pendingImpacts == 0) return;
	btDispatcher* dispatcher = world->getDispatcher();
	const int nm = dispatcher->getNumManifolds();
	for (int k = 0; k < nm; ++k)
	{
		const btPersistentManifold* pm = dispatcher->getManifoldByIndexInternal(k);
		bool touching = false;
		for (int c = 0; c < pm->getNumContacts(); ++c)
		{
			const btManifoldPoint& cp = pm->getContactPoint(c);
			if (cp.getDistance() < m_def.contact_distance || cp.getAppliedImpulse() > 0)
			{
				touching = true;
				break;
			}
		}
		if (!touching) continue;
		const btCollisionObject* a = pm->getBody0();
		const btCollisionObject* o = pm->getBody1();
		for (int side = 0; side < 2; ++side)
		{
			const btCollisionObject* self = side == 0 ? a : o;
			const btCollisionObject* other = side == 0 ? o : a;
			auto it = m_byBody.find(self);
			if (it != m_byBody.end() && !it->second->impact.happened)
			{
				Entry* e = it->second;
				const btRigidBody* b = e->body;
				const BodyState s = e->haveStart
				                        ? *e->start
				                        : BodyState{b->getCenterOfMassPosition(), b->getCenterOfMassTransform().getBasis(),
				                                    b->getLinearVelocity(), b->getAngularVelocity()};
				const double m = 1.0 / b->getInvMass();
				const btVector3 I = inertiaFromInverse(b->getInvInertiaDiagLocal());
				const btVector3 w_P = s.R_WP.transpose() * s.w_WP;
				ImpactRecord& r = e->impact;
				r.happened = true;
				r.t = e->haveStart ? m_substepStart : m_time;
				r.x_WP = s.x_WP;
				r.v_WP = s.v_WP;
				r.w_WP = s.w_WP;
				r.speed = s.v_WP.length();
				r.kinetic_energy = 0.5 * m * s.v_WP.length2() + 0.5 * w_P.dot(I * w_P);
				r.momentum = m * r.speed;
				r.other = other;
				--m_pendingImpacts;
			}
		}
	}
}

void AeroPlugin::debugDraw(btIDebugDraw* drawer)
{
	// force arrows: the weight m g is drawn as one chord length; moments likewise per m g L
	for (const Entry* e : m_entries)
	{
		const btRigidBody* b = e->body;
		const double m = 1.0 / b->getInvMass();
		const double L = e->shape.referenceLength();
		const double scale = L / (m * 9.81);
		const btVector3 x = b->getCenterOfMassPosition();
		const AeroLoad& load = e->applied ? *e->applied : e->load;
		const btVector3 tipF = x + load.F_W * scale;
		drawer->drawLine(x, tipF, btVector3(1, 0.2, 0.1));
		const btVector3 d = tipF - x;
		if (d.length() > 1e-12)
		{
			// arrow head: two short strokes back from the tip
			btVector3 side = d.cross(btVector3(0, 0, 1));
			if (side.length() < 1e-9 * d.length()) side = d.cross(btVector3(0, 1, 0));
			side = side.normalized() * (0.15 * d.length());
			drawer->drawLine(tipF, tipF - 0.25 * d + side, btVector3(1, 0.2, 0.1));
			drawer->drawLine(tipF, tipF - 0.25 * d - side, btVector3(1, 0.2, 0.1));
		}
		drawer->drawLine(x, x + load.M_W * (scale / L), btVector3(0.1, 0.4, 1));
	}
}

double AeroPlugin::time() const
{
	return m_time;
}

namespace {
constexpr char kStateMagic[8] = {'W', 'B', 'A', 'E', 'R', 'O', 'P', '1'};
template <class T>
void put(std::string& s, const T& v)
{
	s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
void putVec(std::string& s, const btVector3& v)
{
	for (int i = 0; i < 3; ++i) put<double>(s, v[i]);
}
void putTransform(std::string& s, const btTransform& X)
{
	for (int r = 0; r < 3; ++r) putVec(s, X.getBasis()[r]);
	putVec(s, X.getOrigin());
}
struct StateReader {
	const std::string& b;
	std::size_t pos = 0;
	template <class T>
	T get()
	{
		if (pos + sizeof(T) > b.size())
			throw InputError("AeroPlugin state is truncated or from another set-up (needed " + std::to_string(sizeof(T)) +
			                 " more bytes at offset " + std::to_string(pos) + ")");
		T v;
		std::memcpy(&v, b.data() + pos, sizeof(T));
		pos += sizeof(T);
		return v;
	}
	btVector3 vec()
	{
		btVector3 v;
		for (int i = 0; i < 3; ++i) v[i] = get<double>();
		return v;
	}
	btTransform transform()
	{
		btMatrix3x3 R;
		for (int r = 0; r < 3; ++r) R[r] = vec();
		const btVector3 o = vec();
		return btTransform(R, o);
	}
	std::string bytes(std::size_t n)
	{
		if (pos + n > b.size()) throw InputError("AeroPlugin state is truncated or from another set-up");
		std::string out = b.substr(pos, n);
		pos += n;
		return out;
	}
};
}  // namespace

std::string AeroPlugin::saveState() const
{
	std::string s(kStateMagic, 8);
	put<double>(s, m_time);
	put<std::int32_t>(s, m_nextId);
	put<std::uint64_t>(s, m_entries.size());
	for (const Entry* e : m_entries)
	{
		const btRigidBody* b = e->body;
		put<std::int32_t>(s, e->id);
		putTransform(s, b->getWorldTransform());
		putTransform(s, b->getInterpolationWorldTransform());
		putVec(s, b->getLinearVelocity());
		putVec(s, b->getAngularVelocity());
		putVec(s, b->getInterpolationLinearVelocity());
		putVec(s, b->getInterpolationAngularVelocity());
		const ImpactRecord& r = e->impact;
		put<std::uint8_t>(s, r.happened ? 1 : 0);
		put<double>(s, r.t);
		putVec(s, r.x_WP);
		putVec(s, r.v_WP);
		putVec(s, r.w_WP);
		put<double>(s, r.speed);
		put<double>(s, r.kinetic_energy);
		put<double>(s, r.momentum);
		const AeroLoad& L = e->applied ? *e->applied : e->load;
		putVec(s, L.F_W);
		putVec(s, L.M_W);
	}
	// each model once, in order of first registration
	std::vector<const ForceModel*> models;
	for (const Entry* e : m_entries)
		if (std::find(models.begin(), models.end(), e->model) == models.end()) models.push_back(e->model);
	put<std::uint64_t>(s, models.size());
	for (const ForceModel* m : models)
	{
		const std::string name = m->name(), blob = m->saveState();
		put<std::uint64_t>(s, name.size());
		s += name;
		put<std::uint64_t>(s, blob.size());
		s += blob;
	}
	s.append(kStateMagic, 8);
	return s;
}

void AeroPlugin::loadState(const std::string& bytes)
{
	if (bytes.size() < 16 || std::memcmp(bytes.data(), kStateMagic, 8) != 0)
		throw InputError("AeroPlugin state is not a windborne plugin state (bad magic)");
	StateReader r{bytes, 8};
	const double t = r.get<double>();
	const int nextId = r.get<std::int32_t>();
	const auto n = r.get<std::uint64_t>();
	if (n != m_entries.size())
		throw InputError("AeroPlugin state holds " + std::to_string(n) + " bodies, this plugin has " +
		                 std::to_string(m_entries.size()) + ": restart with the set-up of the first run");
	struct Saved {
		btTransform X, Xi;
		btVector3 v, w, vi, wi;
		ImpactRecord impact;
		AeroLoad load;
	};
	std::vector<Saved> saved(n);
	for (std::size_t i = 0; i < n; ++i)
	{
		const int id = r.get<std::int32_t>();
		if (id != m_entries[i]->id)
			throw InputError("AeroPlugin state holds body id " + std::to_string(id) + " at index " + std::to_string(i) +
			                 ", this plugin " + std::to_string(m_entries[i]->id) + ": restart with the set-up of the first run");
		Saved& v = saved[i];
		v.X = r.transform();
		v.Xi = r.transform();
		v.v = r.vec();
		v.w = r.vec();
		v.vi = r.vec();
		v.wi = r.vec();
		v.impact.happened = r.get<std::uint8_t>() != 0;
		v.impact.t = r.get<double>();
		v.impact.x_WP = r.vec();
		v.impact.v_WP = r.vec();
		v.impact.w_WP = r.vec();
		v.impact.speed = r.get<double>();
		v.impact.kinetic_energy = r.get<double>();
		v.impact.momentum = r.get<double>();
		v.load.F_W = r.vec();
		v.load.M_W = r.vec();
	}
	std::vector<ForceModel*> models;
	for (const Entry* e : m_entries)
		if (std::find(models.begin(), models.end(), e->model) == models.end()) models.push_back(e->model);
	const auto nm = r.get<std::uint64_t>();
	if (nm != models.size())
		throw InputError("AeroPlugin state holds " + std::to_string(nm) + " force models, this plugin uses " +
		                 std::to_string(models.size()) + ": restart with the set-up of the first run");
	std::vector<std::string> blobs;
	for (ForceModel* m : models)
	{
		const std::string name = r.bytes(r.get<std::uint64_t>());
		if (name != m->name())
			throw InputError("AeroPlugin state holds model \"" + name + "\" where this plugin uses \"" + m->name() +
			                 "\": restart with the set-up of the first run");
		blobs.push_back(r.bytes(r.get<std::uint64_t>()));
	}
	if (r.pos + 8 != bytes.size() || std::memcmp(bytes.data() + r.pos, kStateMagic, 8) != 0)
		throw InputError("AeroPlugin state is damaged (bad end marker)");
	// the models first: a refusal leaves the plugin and the bodies as they were
	for (std::size_t k = 0; k < models.size(); ++k) models[k]->loadState(blobs[k]);
	m_time = t;
	m_substepStart = t;
	m_nextId = nextId;
	m_pendingImpacts = 0;
	if (m_groupsDirty) rebuildGroups();
	for (std::size_t i = 0; i < n; ++i)
	{
		Entry* e = m_entries[i];
		btRigidBody* b = e->body;
		const Saved& v = saved[i];
		b->setWorldTransform(v.X);
		b->setInterpolationWorldTransform(v.Xi);
		b->setLinearVelocity(v.v);
		b->setAngularVelocity(v.w);
		b->setInterpolationLinearVelocity(v.vi);
		b->setInterpolationAngularVelocity(v.wi);
		if (b->getMotionState()) b->getMotionState()->setWorldTransform(v.X);
		e->impact = v.impact;
		if (!e->impact.happened) ++m_pendingImpacts;
		if (e->applied) *const_cast<AeroLoad*>(e->applied) = v.load;
		e->load = v.load;
	}
}

namespace {
void requireIndex(int index, std::size_t n, const char* what)
{
	if (index < 0 || std::size_t(index) >= n)
		throw InputError(std::string(what) + ": index = " + std::to_string(index) + " is out of range: must be in [0, " +
		                 std::to_string(int(n) - 1) + "]");
}
}  // namespace

const AeroLoad& AeroPlugin::lastLoad(int index) const
{
	requireIndex(index, m_entries.size(), "lastLoad");
	const Entry* e = m_entries[std::size_t(index)];
	if (e->applied) e->load = *e->applied;
	return e->load;
}

const ImpactRecord& AeroPlugin::impact(int index) const
{
	requireIndex(index, m_entries.size(), "impact");
	return m_entries[std::size_t(index)]->impact;
}

btRigidBody* AeroPlugin::body(int index) const
{
	requireIndex(index, m_entries.size(), "body");
	return m_entries[std::size_t(index)]->body;
}

}  // namespace wb
