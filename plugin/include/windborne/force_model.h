// windborne: the aerodynamic force-model interface and its registry.
//
// A force model turns the states of a batch of bodies (and the wind) into aerodynamic loads.
// The batch form is what a coupled CFD model needs: it advances one fluid step for all its
// bodies together, then hands out per-body loads. Quasi-steady models evaluate each body
// independently (see QuasiSteadyModel below).
#ifndef WINDBORNE_FORCE_MODEL_H
#define WINDBORNE_FORCE_MODEL_H

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <LinearMath/btMatrix3x3.h>
#include <LinearMath/btVector3.h>

#include "windborne/plate.h"
#include "windborne/qs_params.h"
#include "windborne/wind_field.h"

namespace wb {

// Rigid-body state of one plate at the start of a substep, world frame, about the centroid.
struct BodyState {
	btVector3 x_WP{0, 0, 0};     // centroid position [m]
	btMatrix3x3 R_WP;            // rotation body -> world (columns: chord, normal, span axes)
	btVector3 v_WP{0, 0, 0};     // centroid velocity [m/s]
	btVector3 w_WP{0, 0, 0};     // angular velocity [rad/s]
};

// One body as a force model sees it.
struct AeroBody {
	PlateGeometry geometry;
	BodyState state;
	int id = 0;                  // stable per-plugin index (for models that keep per-body state)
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
};

class ForceModel {
public:
	virtual ~ForceModel() = default;
	// Registry name: "none", "qs1", "qs2", "qs3d", later "cfd".
	virtual std::string name() const = 0;
	// True for the seed's 3DOF models (QS1, QS2): their bodies must be constrained to the XY
	// plane (linear factor (1,1,0), angular factor (0,0,1)); the plugin enforces this.
	virtual bool planar() const { return false; }
	// Computes loads[i] for bodies[i], i < n. Called once per Bullet substep by the plugin.
	virtual void computeLoads(const AeroContext& ctx, const AeroBody* bodies, AeroLoad* loads,
	                          std::size_t n) = 0;
};

// Base for quasi-steady models: samples the wind at all centroids in one batched call, then
// evaluates load() per body (OpenMP-parallel for n >= 4096, serial below: measured cheaper). load() must be thread-safe (const,
// no shared scratch). Models: Qs1Model, Qs2Model (qs1_model.h, qs2_model.h), Qs3dModel.
class QuasiSteadyModel : public ForceModel {
public:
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

// Options the registry passes to models (unused fields are ignored by a model).
struct ForceModelOptions {
	double cn90 = 1.17;              // broadside normal-force coefficient C_N90 [-]
	std::string coefficient_file;    // rotating-plate table (qs-models.md section 4); empty: ESTIMATE defaults
	// QS3D only: which spin drives the rotating-plate terms (docs/models/qs3d.md)
	Qs3dSpinAxis qs3d_spin_axis = Qs3dSpinAxis::Spanwise;
};

// Names the registry knows, in a stable order: none, qs1, qs2, qs3d.
std::vector<std::string> forceModelNames();
// Creates a model by name; throws wb::InputError naming the parameter "model" and listing the
// accepted names, or naming the coefficient file and the line that could not be parsed.
std::unique_ptr<ForceModel> makeForceModel(const std::string& name, const ForceModelOptions& opt = {});

}  // namespace wb

#endif
