// windborne: the aerodynamic force-model interface and its registry.
//
// A force model turns the states of a batch of bodies (and the wind) into aerodynamic loads.
// The batch form is what a coupled CFD model needs: it advances one fluid step for all its
// bodies together, then hands out per-body loads. Quasi-steady models evaluate each body
// independently (see QuasiSteadyModel below).
#ifndef WINDBORNE_FORCE_MODEL_H
#define WINDBORNE_FORCE_MODEL_H

#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>

#include "windborne/body_shape.h"
#include "windborne/qs_params.h"
#include "windborne/rigid_motion.h"
#include "windborne/wind_field.h"

namespace wb {

// Rigid-body state of one body at the start of a substep, world frame, about the centroid.
struct BodyState {
	btVector3 x_WP{0, 0, 0};     // centroid position [m]
	btMatrix3x3 R_WP;            // rotation body -> world (columns: body x, y, z; a plate's chord, normal, span)
	btVector3 v_WP{0, 0, 0};     // centroid velocity [m/s]
	btVector3 w_WP{0, 0, 0};     // angular velocity [rad/s]
};

// One body as a force model sees it at every substep.
struct AeroBody {
	BodyShape shape;             // plate, box or sphere (body_shape.h)
	PlateGeometry geometry;      // shape.plateGeometry(): a plate's chord, span and thickness [m]
	BodyState state;
	RigidMassProperties mass;    // inverse mass and inertia, motion filters, as Bullet has them now
	int id = 0;                  // stable per-plugin index (for models that keep per-body state)
};

// What a stateful model learns of a body when it is registered (ForceModel::addBody): its shape,
// mass properties, initial state and the motion Bullet allows it, read from the btRigidBody.
struct AeroBodyDef {
	int id = 0;                          // the AeroBody::id it will carry
	std::string name;                    // for messages, e.g. "body 0"
	BodyShape shape;
	double mass = 0;                     // [kg]
	btVector3 inertia_P{0, 0, 0};        // principal inertia about the centroid [kg m^2]
	BodyState state;                     // at registration
	btVector3 linear_factor{1, 1, 1};    // Bullet's per-axis filters of the linear and angular
	btVector3 angular_factor{1, 1, 1};   // velocity changes (world axes; a planar body: (1,1,0), (0,0,1))
	// the surroundings at registration, as the substeps will see them (AeroContext)
	double t = 0;                        // plugin time [s]
	const WindField* wind = nullptr;     // non-owning; the plugin's wind field
	double air_density = 1.225;          // [kg/m^3]
	btVector3 gravity_W{0, -9.81, 0};    // [m/s^2]
};

// Aerodynamic load on one body: force and moment about the centroid, world frame.
struct AeroLoad {
	btVector3 F_W{0, 0, 0};      // [N]
	btVector3 M_W{0, 0, 0};      // [N m]
};

// What a model may read besides the bodies.
struct AeroContext {
	double t = 0;                // time at the start of the substep [s]
	double dt = 0;               // substep length [s]
	double air_density = 1.225;  // rho [kg/m^3]
	const WindField* wind = nullptr;  // nullptr: still air (u_air_W = 0)
	btVector3 gravity_W{0, -9.81, 0}; // the gravity the world applies [m/s^2] (buoyancy, implicit coupling)
};

// A force model turns body states into aerodynamic loads, once per Bullet substep. A model may
// keep state (a coupled flow solver does); its lifecycle, called by the AeroPlugin:
//   addBody(def)     when a body is registered (a model refuses shapes it cannot handle with
//                    wb::InputError naming the model, the body and the shape);
//   computeLoads()   every substep, all the model's bodies at once (registration order);
//   removeBody(id)   when a body is removed;
//   reset()          forget all state, as if every body had just been added (time restarts at 0);
//   saveState() / loadState()  an opaque snapshot of that state, for checkpoints (empty for a
//                    memoryless model); loadState refuses bytes from another set-up (InputError).
class ForceModel {
public:
	virtual ~ForceModel() = default;
	// Registry name: "none", "qs1", "qs2", "qs3d", "cfd", ...
	virtual std::string name() const = 0;
	// True for the 3DOF models (QS1, QS2, the 2D coupled model): their bodies must be constrained
	// to the XY plane (linear factor (1,1,0), angular factor (0,0,1)); the plugin enforces this.
	virtual bool planar() const { return false; }
	// True when the loads depend on nothing but the current states (computeLoads may be called
	// again on any state without changing later results): the quasi-steady models and "none".
	virtual bool memoryless() const { return true; }
	// Lifecycle (see above). The defaults accept every shape and keep no state.
	virtual void addBody(const AeroBodyDef& def) {}
	virtual void removeBody(int id) {}
	virtual void reset() {}
	virtual std::string saveState() const { return {}; }
	virtual void loadState(const std::string& bytes) {}
	// The largest substep [s] the model would take next for efficiency and stability (a flow
	// solver's stable time step); +infinity for models without a limit. Tools that let the model
	// choose the step use it; any smaller step is always accepted.
	virtual double preferredStep() const;
	// Computes loads[i] for bodies[i], i < n. Called once per Bullet substep by the plugin.
	virtual void computeLoads(const AeroContext& ctx, const AeroBody* bodies, AeroLoad* loads,
	                          std::size_t n) = 0;
};

// Base for quasi-steady models: samples the wind at all centroids in one batched call, then
// evaluates load() per body (OpenMP-parallel for n >= 4096, serial below: measured cheaper). load() must be thread-safe (const,
// no shared scratch). Models: Qs1Model, Qs2Model (qs1_model.h, qs2_model.h), Qs3dModel. They
// describe plates only: addBody refuses boxes and spheres.
class QuasiSteadyModel : public ForceModel {
public:
	void addBody(const AeroBodyDef& def) override;
	void computeLoads(const AeroContext& ctx, const AeroBody* bodies, AeroLoad* loads,
	                  std::size_t n) override;
	// Load on one plate in relative wind; u_air_W is the air velocity at the centroid [m/s].
	virtual AeroLoad load(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W,
	                      double air_density) const = 0;
private:
	std::vector<btVector3> m_x, m_u;  // scratch for the batched wind call
};

// The zero model: no aerodynamic load (a ballistic flight, for baselines).
class NoAeroModel : public ForceModel {
public:
	std::string name() const override { return "none"; }
	void computeLoads(const AeroContext&, const AeroBody*, AeroLoad* loads, std::size_t n) override;
};

// Options the registry passes to a model's factory. The typed fields belong to the quasi-steady
// models (other models ignore them); `values` holds model-specific options as name = text, named
// as the command-line options of the tools without the dashes' prefix (e.g. "cells-per-length" =
// "16" for the cfd model). A model refuses a name it does not know, and a value out of range,
// with wb::InputError naming the option.
struct ForceModelOptions {
	double cn90 = 1.17;              // broadside normal-force coefficient C_N90 [-]
	std::string coefficient_file;    // rotating-plate table (docs/models/static-coefficients.md); empty: ESTIMATE defaults
	// QS3D only: which spin drives the rotating-plate terms (docs/models/qs3d.md)
	Qs3dSpinAxis qs3d_spin_axis = Qs3dSpinAxis::Spanwise;
	std::map<std::string, std::string> values;
};

// The registry: a name-to-factory table. The built-in models (none, qs1, qs2, qs3d) are always
// there; other libraries add theirs (windborne::cfd registers "cfd" with wb::cfd::registerModel()).
using ForceModelFactory = std::function<std::unique_ptr<ForceModel>(const ForceModelOptions&)>;
struct ForceModelEntry {
	std::string name;         // registry name
	std::string summary;      // one line for --help texts
	ForceModelFactory make;
};
// Adds a model; throws InputError if the name is empty or already registered. Thread-safe.
void registerForceModel(const ForceModelEntry& entry);
bool isForceModelRegistered(const std::string& name);
// Names the registry knows, in registration order (the built-ins first: none, qs1, qs2, qs3d).
std::vector<std::string> forceModelNames();
// The entry of a name; throws InputError naming the parameter "model" and listing the names.
ForceModelEntry forceModelEntry(const std::string& name);
// Creates a model by name; throws wb::InputError naming the parameter "model" and listing the
// accepted names, or naming the coefficient file and the line that could not be parsed.
std::unique_ptr<ForceModel> makeForceModel(const std::string& name, const ForceModelOptions& opt = {});

}  // namespace wb

#endif
