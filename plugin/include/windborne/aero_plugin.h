// windborne: the aerodynamics plugin for a btDiscreteDynamicsWorld.
//
// Substep contract (third_party_notes/bullet.md):
// - When it runs. install() takes the world's single internal PRE-tick callback slot and the
//   world user-info pointer, and registers the plugin as a btActionInterface. Bullet then calls
//   applyAerodynamics(dt) at the start of every internal substep, before collision detection and
//   the constraint solver, and updateAction(dt) after that substep's integration. If you already
//   own the pre-tick callback, do not install(); call applyAerodynamics(dt) from your callback and
//   add the plugin with world->addAction() yourself (impact detection lives in updateAction).
// - What it reads. Each registered body's centre-of-mass transform, linear and angular velocity
//   at t(n), the start of the substep (never the interpolated motion states), plus the wind at
//   the centroids at t(n). Time t is accumulated by the plugin from the substep lengths it sees.
// - Batching. Bodies are grouped by force model; each model gets one computeLoads() call per
//   substep with all its bodies (registration order), all computed from the t(n) states.
// - How loads reach Bullet. The load is applied as impulses F dt and M dt
//   (applyCentralImpulse, applyTorqueImpulse): they never accumulate across substeps, never
//   remove gravity or user forces, and are exact for any number of substeps per stepSimulation.
// - Rotation. Bullet's gyroscopic flags are cleared on registered bodies (flags = 0 gives no
//   Dzhanibekov effect; the default implicit term loses half the rotational energy in 30 s at
//   60 Hz). The plugin instead advances the torque-free Euler equations I dw/dt = -w x I w in the
//   body frame with one RK4 step per substep (Gyroscopic::TorqueFreeRk4). Order in a substep:
//   loads from the t(n) state, then the RK4 update of w, then the impulses. The inertia is
//   Bullet's inverse principal diagonal, compared every substep: a setMassProps on a registered
//   body takes effect at the next substep. Where the update is the identity bit for bit (w = 0,
//   or w along a body z axis that is exactly world Z, as for planar bodies) it is skipped.
// - Cost. The per-model batches (AeroBody arrays the models read) persist between substeps and
//   are rebuilt only after addBody / removeBody; each model's loads array is zeroed before its
//   computeLoads call.
// - Guards. Bullet's orientation update distorts rotations once |omega| dt > pi/4; the plugin
//   throws wb::SimulationError when |omega| dt >= pi/4 (at the start of the substep and after its
//   impulses), and when any state or load is not
//   finite, naming the body, the time and the value. Keep |omega| dt well below pi/4.
// - Sleeping. Registered bodies get DISABLE_DEACTIVATION (a sleeping body ignores impulses).
// - 2D models. Bodies of a planar() model are constrained to the XY plane (linear factor
//   (1,1,0), angular factor (0,0,1)) when added.
#ifndef WINDBORNE_AERO_PLUGIN_H
#define WINDBORNE_AERO_PLUGIN_H

#include <string>
#include <unordered_map>
#include <vector>

#include <BulletDynamics/Dynamics/btActionInterface.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>

#include "windborne/force_model.h"
#include "windborne/debris.h"
#include "windborne/plate.h"
#include "windborne/wind_field.h"

namespace wb {

enum class Gyroscopic {
	TorqueFreeRk4,   // default: plugin-side RK4 body-frame update, energy and |L| conserved
	BulletImplicit,  // Bullet's default BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY, set on add (dissipative)
};

// First contact of a registered body with anything (ground, building, another plate): the first
// substep after which a contact manifold of the body holds a point closer than
// AeroPluginDef::contact_distance, or a point at which the contact solver applied an impulse in
// that substep (a speculative or CCD predictive contact that stopped the body at the surface).
// The state is the one at the start of the substep in which the contact first appeared, i.e.
// just before the contact impulse: the impact state.
struct ImpactRecord {
	bool happened = false;
	double t = 0;                 // [s]
	btVector3 x_WP{0, 0, 0};      // centroid [m]
	btVector3 v_WP{0, 0, 0};      // [m/s]
	btVector3 w_WP{0, 0, 0};      // [rad/s]
	double speed = 0;             // |v_WP| [m/s]
	double kinetic_energy = 0;    // translational + rotational, m v^2/2 + w.I w/2 [J]
	double momentum = 0;          // |m v_WP| [kg m/s]
	const btCollisionObject* other = nullptr;  // what it hit
};

struct AeroPluginDef {
	double air_density = 1.225;             // rho [kg/m^3]
	const WindField* wind = nullptr;        // non-owning; required
	ForceModel* model = nullptr;            // non-owning; default model for addBody()
	Gyroscopic gyroscopic = Gyroscopic::TorqueFreeRk4;
	double contact_distance = 1e-3;         // a manifold point closer than this counts as contact [m]
	// gravity handed to the models (AeroContext::gravity_W) when the plugin is not installed in a
	// world; an installed plugin passes the world's own gravity [m/s^2]
	btVector3 gravity_W{0, -9.81, 0};
};

ATTRIBUTE_ALIGNED16(class) AeroPlugin : public btActionInterface {
public:
	BT_DECLARE_ALIGNED_ALLOCATOR();

	explicit AeroPlugin(const AeroPluginDef& def);  // validates, throws wb::InputError
	~AeroPlugin() override;  // uninstalls; forgets the bodies untouched (they may be gone first)

	// Registers a body (non-owning). model == nullptr uses the plugin's default model. Returns the
	// body's index. Sets DISABLE_DEACTIVATION, the gyroscopic treatment and planar factors (a
	// planar model needs the body already in planar motion: v_z = 0, w_x = w_y = 0, span along
	// +Z; else InputError). removeBody (not the destructor) restores flags, factors, activation;
	// the indices of later bodies shift down by one (AeroBody::id stays stable).
	// The model's addBody() is called with the body's shape, mass properties, state and allowed
	// motion (AeroBodyDef); a model that refuses the shape throws InputError and nothing changes.
	int addBody(btRigidBody* body, const BodyShape& shape, ForceModel* model = nullptr);
	int addBody(btRigidBody* body, const PlateGeometry& geometry, ForceModel* model = nullptr);
	int addPlate(Plate& plate, ForceModel* model = nullptr);
	int addDebris(Debris& debris, ForceModel* model = nullptr);
	void removeBody(btRigidBody* body);
	int bodyCount() const;

	// Takes the world's pre-tick slot and user-info pointer, and adds the action. One plugin per world.
	// The callback finds the plugin from the world pointer, so a user-info pointer replaced later
	// (a post-tick callback registered with its own user info) does not break it. Uninstall (or
	// destroy the plugin) before destroying the world; the destructor uninstalls. uninstall() clears
	// the pre-tick slot (Bullet offers no way to see whether someone replaced the callback since).
	void install(btDiscreteDynamicsWorld* world);
	void uninstall();

	// The per-substep work (see the contract above). Call it yourself only if you did not install().
	void applyAerodynamics(btScalar dt);

	// btActionInterface: impact detection after each substep; force arrows for debug drawing.
	void updateAction(btCollisionWorld* world, btScalar dt) override;
	void debugDraw(btIDebugDraw* drawer) override;

	double time() const;                        // accumulated simulated time [s]

	// A snapshot of the plugin and everything it drives, for checkpoints: its clock, every
	// registered body's Bullet motion (transform, velocities and their interpolation copies), impact
	// record and last load, and the state of every force model in use (ForceModel::saveState).
	// loadState() takes bytes saved by a plugin with the same bodies (same order, ids, models) and
	// puts all of it back, so that a world continued from it repeats the steps of the original bit for
	// bit while no contact is active (Bullet keeps contact warm-starting in its manifolds, which are
	// not part of the snapshot). Bytes of another set-up are refused (InputError).
	std::string saveState() const;
	void loadState(const std::string& bytes);
	// Load applied in the last substep (zero before the first). The reference stays valid until
	// the body is removed; it holds the value read at this call (call again after stepping).
	const AeroLoad& lastLoad(int index) const;
	const ImpactRecord& impact(int index) const;
	btRigidBody* body(int index) const;

private:
	struct Entry;
	// bodies of one force model, registration order: persistent arrays the model reads and writes
	// directly (rebuilt only after addBody / removeBody, at the next substep)
	struct Group {
		ForceModel* model = nullptr;
		std::vector<AeroBody> bodies;       // geometry and id set on rebuild, state written per substep
		std::vector<AeroLoad> loads;        // zeroed before each computeLoads call
		std::vector<btRigidBody*> rigid;    // rigid[k] is the Bullet body of bodies[k]
		std::vector<Entry*> entry;          // its registration entry
		std::vector<std::size_t> index;     // its registration index (for messages)
	};
	// what the impulse loop reads per body, in registration order (rebuilt with the groups)
	struct Hot {
		btRigidBody* body = nullptr;
		const BodyState* start = nullptr;  // in its group's bodies
		const AeroLoad* load = nullptr;    // in its group's loads
		btVector3 invI{0, 0, 0};           // Bullet's inverse principal inertia when I was taken [1/(kg m^2)]
		btVector3 I{0, 0, 0};              // principal inertia [kg m^2]
	};
	static void preTick(btDynamicsWorld* world, btScalar dt);
	void rebuildGroups();
	void checkStartStates(double t0, double dt) const;
	void checkLoads(const Group& g, double t0) const;
	AeroPluginDef m_def;
	btDiscreteDynamicsWorld* m_world = nullptr;
	std::vector<Entry*> m_entries;
	std::unordered_map<const btCollisionObject*, Entry*> m_byBody;  // impact scan lookup
	int m_pendingImpacts = 0;                                        // bodies without an impact yet
	double m_time = 0;
	double m_substepStart = 0;  // time at the start of the current substep [s]
	int m_nextId = 0;
	std::vector<Group> m_groups;  // by model, in order of first registration
	std::vector<Hot> m_hot;       // registration order
	bool m_groupsDirty = true;    // addBody / removeBody since the last rebuild
};

}  // namespace wb

#endif
