// windborne: the aerodynamics plugin (see the substep contract in aero_plugin.h).
#include "windborne/aero_plugin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

#include <BulletCollision/BroadphaseCollision/btDispatcher.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <LinearMath/btIDebugDraw.h>

#include "windborne/errors.h"

namespace wb {

// Bullet's rigid-body flags (btRigidBody.h): the three gyroscopic treatments.
constexpr int kGyroFlags = BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                           BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY;
// ANGULAR_MOTION_THRESHOLD of btTransformUtil.h: beyond it the orientation update is distorted
constexpr double kRotationLimit = 0.25 * SIMD_PI;

struct AeroPlugin::Entry {
	btRigidBody* body = nullptr;
	PlateGeometry geometry;
	ForceModel* model = nullptr;
	int id = 0;
	AeroLoad load;
	ImpactRecord impact;
	BodyState start;         // state at the start of the current substep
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

// body-frame Euler equations without torque: dw/dt = -I^-1 (w x I w)
btVector3 eulerRate(const btVector3& w_P, const btVector3& I, const btVector3& invI)
{
	const btVector3 Iw = I * w_P;
	return -(w_P.cross(Iw)) * invI;
}

// one classical RK4 step of the torque-free Euler equations over h (bullet-notes 2.3, t3b)
btVector3 rk4TorqueFree(const btVector3& w0, const btVector3& I, const btVector3& invI, double h)
{
	const btVector3 k1 = eulerRate(w0, I, invI);
	const btVector3 k2 = eulerRate(w0 + k1 * (0.5 * h), I, invI);
	const btVector3 k3 = eulerRate(w0 + k2 * (0.5 * h), I, invI);
	const btVector3 k4 = eulerRate(w0 + k3 * h, I, invI);
	return w0 + (k1 + 2.0 * k2 + 2.0 * k3 + k4) * (h / 6.0);
}

void checkRotation(int index, double t, const btVector3& w_W, double dt, const char* when)
{
	const double wn = w_W.length();
	if (!(wn * dt < kRotationLimit))
	{
		std::ostringstream s;
		s.precision(10);
		s << "rotation guard (" << when << "): |w_WP| = " << wn << " rad/s with dt = " << dt
		  << " s gives |w| dt = " << wn * dt << " rad, which must be < pi/4 = " << kRotationLimit
		  << " rad (Bullet's ANGULAR_MOTION_THRESHOLD distorts larger rotations); reduce dt";
		simulationFail(index, t, s.str());
	}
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
	while (!m_entries.empty())
		removeBody(m_entries.back()->body);
}

int AeroPlugin::addBody(btRigidBody* body, const PlateGeometry& geometry, ForceModel* model)
{
	if (body == nullptr)
		throw InputError("body = null is out of range: addBody needs a btRigidBody");
	for (std::size_t i = 0; i < m_entries.size(); ++i)
		if (m_entries[i]->body == body)
			throw InputError("body is already registered with this AeroPlugin (index " + std::to_string(i) + ")");
	if (body->getInvMass() <= 0)
		throw InputError("body inverse mass = " + std::to_string(body->getInvMass()) +
		                 " is out of range: the aerodynamics plugin needs a dynamic body (mass > 0)");
	requirePositive("geometry.length", geometry.length, "m");
	requirePositive("geometry.width", geometry.width, "m");
	requirePositive("geometry.thickness", geometry.thickness, "m");
	ForceModel* m = model ? model : m_def.model;
	if (m == nullptr)
		throw InputError("model = null is out of range: pass a ForceModel to addBody or set AeroPluginDef.model");

	Entry* e = new Entry;
	e->body = body;
	e->geometry = geometry;
	e->model = m;
	e->id = m_nextId++;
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
	// gyroscopic treatment (bullet-notes 2.3)
	if (m_def.gyroscopic == Gyroscopic::TorqueFreeRk4)
		body->setFlags(body->getFlags() & ~kGyroFlags);
	else
		body->setFlags((body->getFlags() & ~kGyroFlags) | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
	// a sleeping body ignores impulses (bullet-notes 2.6)
	body->forceActivationState(DISABLE_DEACTIVATION);

	m_entries.push_back(e);
	m_byBody[body] = e;
	++m_pendingImpacts;
	return int(m_entries.size()) - 1;
}

int AeroPlugin::addPlate(Plate& plate, ForceModel* model)
{
	return addBody(plate.body(), plate.geometry(), model);
}

void AeroPlugin::removeBody(btRigidBody* body)
{
	for (std::size_t i = 0; i < m_entries.size(); ++i)
	{
		Entry* e = m_entries[i];
		if (e->body != body) continue;
		body->setFlags(e->savedFlags);
		body->setLinearFactor(e->savedLinearFactor);
		body->setAngularFactor(e->savedAngularFactor);
		body->forceActivationState(e->savedActivation);
		m_byBody.erase(body);
		if (!e->impact.happened) --m_pendingImpacts;
		delete e;
		m_entries.erase(m_entries.begin() + std::ptrdiff_t(i));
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
	// the single pre-tick slot and the shared user-info pointer (bullet-notes 1.3)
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
	const std::size_t n = m_entries.size();

	// 1. the state at t(n), the start of the substep
	for (std::size_t i = 0; i < n; ++i)
	{
		Entry& e = *m_entries[i];
		const btTransform& X_WP = e.body->getCenterOfMassTransform();
		e.start.x_WP = X_WP.getOrigin();
		e.start.R_WP = X_WP.getBasis();
		e.start.v_WP = e.body->getLinearVelocity();
		e.start.w_WP = e.body->getAngularVelocity();
		e.haveStart = true;
		if (!finite(e.start.x_WP)) simulationFail(int(i), t0, "x_WP = " + vec(e.start.x_WP) + " m is not finite");
		if (!finite(e.start.R_WP)) simulationFail(int(i), t0, "R_WP is not finite");
		if (!finite(e.start.v_WP)) simulationFail(int(i), t0, "v_WP = " + vec(e.start.v_WP) + " m/s is not finite");
		if (!finite(e.start.w_WP)) simulationFail(int(i), t0, "w_WP = " + vec(e.start.w_WP) + " rad/s is not finite");
		checkRotation(int(i), t0, e.start.w_WP, dt, "start of substep");
	}

	// 2. loads, one computeLoads call per model with all its bodies
	AeroContext ctx;
	ctx.t = t0;
	ctx.dt = dt;
	ctx.air_density = m_def.air_density;
	ctx.wind = m_def.wind;
	m_done.assign(n, 0);
	for (std::size_t i = 0; i < n; ++i)
	{
		if (m_done[i]) continue;
		ForceModel* model = m_entries[i]->model;
		m_batch.clear();
		m_batchIndex.clear();
		for (std::size_t j = i; j < n; ++j)
		{
			if (m_done[j] || m_entries[j]->model != model) continue;
			AeroBody b;
			b.geometry = m_entries[j]->geometry;
			b.state = m_entries[j]->start;
			b.id = m_entries[j]->id;
			m_batch.push_back(b);
			m_batchIndex.push_back(j);
			m_done[j] = 1;
		}
		m_batchLoads.assign(m_batch.size(), AeroLoad{});
		model->computeLoads(ctx, m_batch.data(), m_batchLoads.data(), m_batch.size());
		for (std::size_t k = 0; k < m_batch.size(); ++k)
		{
			const std::size_t j = m_batchIndex[k];
			const AeroLoad& L = m_batchLoads[k];
			if (!finite(L.F_W))
				simulationFail(int(j), t0, "model '" + model->name() + "' returned F_W = " + vec(L.F_W) + " N, not finite");
			if (!finite(L.M_W))
				simulationFail(int(j), t0, "model '" + model->name() + "' returned M_W = " + vec(L.M_W) + " N m, not finite");
			m_entries[j]->load = L;
		}
	}

	// 3. torque-free rotation (RK4 in the body frame), 4. the loads as impulses
	for (std::size_t i = 0; i < n; ++i)
	{
		Entry& e = *m_entries[i];
		btRigidBody* b = e.body;
		if (m_def.gyroscopic == Gyroscopic::TorqueFreeRk4)
		{
			const btVector3 invI = b->getInvInertiaDiagLocal();
			if (invI.x() > 0 && invI.y() > 0 && invI.z() > 0)
			{
				const btVector3 I = inertiaFromInverse(invI);
				const btMatrix3x3& R_WP = e.start.R_WP;
				const btVector3 w_P = R_WP.transpose() * e.start.w_WP;
				const btVector3 w_W = R_WP * rk4TorqueFree(w_P, I, invI, dt);
				// the angular factor filters the change as it filters any torque
				b->setAngularVelocity(e.start.w_WP + (w_W - e.start.w_WP) * b->getAngularFactor());
			}
		}
		b->applyCentralImpulse(e.load.F_W * dt);
		b->applyTorqueImpulse(e.load.M_W * dt);
		if (!finite(b->getLinearVelocity()) || !finite(b->getAngularVelocity()))
			simulationFail(int(i), t0, "velocity after the aerodynamic impulse is not finite: v_WP = " +
			                             vec(b->getLinearVelocity()) + " m/s, w_WP = " + vec(b->getAngularVelocity()) + " rad/s");
		checkRotation(int(i), t0, b->getAngularVelocity(), dt, "after the aerodynamic impulse");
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
				                        ? e->start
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
		const double L = e->geometry.length;
		const double scale = L / (m * 9.81);
		const btVector3 x = b->getCenterOfMassPosition();
		const btVector3 tipF = x + e->load.F_W * scale;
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
		drawer->drawLine(x, x + e->load.M_W * (scale / L), btVector3(0.1, 0.4, 1));
	}
}

double AeroPlugin::time() const
{
	return m_time;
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
	return m_entries[std::size_t(index)]->load;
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
