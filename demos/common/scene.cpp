#include "scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "json.h"
#include "paraview_output.h"
#include "windborne/errors.h"

namespace wb {

namespace {

std::string vec(const btVector3& v)
{
	std::ostringstream s;
	s.precision(10);
	s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
	return s.str();
}

void requireFiniteVec(const std::string& name, const btVector3& v, const char* unit)
{
	if (!std::isfinite(v.x()) || !std::isfinite(v.y()) || !std::isfinite(v.z()))
		throw InputError(name + " = " + vec(v) + " " + unit + " is out of range: every component must be finite");
}

// re-throws an InputError with the field path in front ("plates[3]." + message)
template <class F>
void withPrefix(const std::string& prefix, F&& f)
{
	try
	{
		f();
	}
	catch (const InputError& e)
	{
		throw InputError(prefix + e.what());
	}
}

// a wind field scaled by min(rate t / u_ref, 1) (SceneWind::ramp)
class RampedWind : public WindField
{
public:
	RampedWind(std::unique_ptr<WindField> inner, double rate, double u_ref) : m_inner(std::move(inner)), m_rate(rate), m_uRef(u_ref) {}
	void velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const override
	{
		m_inner->velocity(t, x_W, u_air_W, n);
		const double f = std::min(std::max(m_rate * t, 0.0) / m_uRef, 1.0);
		for (std::size_t i = 0; i < n; ++i) u_air_W[i] *= f;
	}

private:
	std::unique_ptr<WindField> m_inner;
	double m_rate, m_uRef;
};

}  // namespace

// one roof sheet's fasteners in the world
struct Scene::SheetState
{
	std::vector<std::unique_ptr<btFixedConstraint>> fasteners;  // nullptr once broken
	std::vector<double> capacity;                               // [N]
	SheetPlacement place;
	bool lifting = false;                                        // released, not yet clear of the roof
	int pluginIndex = -1;                                        // once clear of the roof
	btVector3 F_W{0, 0, 0};                                      // uplift applied in the current step's start state
};

void validate(const SceneDef& def)
{
	requireClosed("ground_friction", def.ground_friction, 0, 1);
	requireClosed("ground_restitution", def.ground_restitution, 0, 1);
	requirePositive("air_density", def.air_density, "kg/m^3");
	requireOpen("dt", def.dt, 0, 0.1 + 1e-15, "s");
	if (def.record_every < 0)
		throw InputError("record_every = " + std::to_string(def.record_every) + " is out of range: must be >= 0");
	for (std::size_t i = 0; i < def.buildings.size(); ++i)
	{
		const BuildingDef& b = def.buildings[i];
		const std::string p = "buildings[" + std::to_string(i) + "].";
		requireFiniteVec(p + "center_W", b.center_W, "m");
		requireFiniteVec(p + "size", b.size, "m");
		if (!(b.size.x() > 0 && b.size.y() > 0 && b.size.z() > 0))
			throw InputError(p + "size = " + vec(b.size) + " m is out of range: every extent must be > 0 m");
		withPrefix(p, [&] {
			requireClosed("friction", b.friction, 0, 1);
			requireClosed("restitution", b.restitution, 0, 1);
		});
	}
	for (std::size_t i = 0; i < def.plates.size(); ++i)
		withPrefix("plates[" + std::to_string(i) + "].", [&] { validate(def.plates[i]); });
	if (def.wind.kind == SceneWind::Kind::Uniform)
		requireFiniteVec("wind.uniform_W", def.wind.uniform_W, "m/s");
	else if (def.wind.kind == SceneWind::Kind::PowerLaw)
		withPrefix("wind.power_law.", [&] { PowerLawWind check(def.wind.power_law); });
	else
		withPrefix("wind.log_law.", [&] { LogLawWind check(def.wind.log_law); });
	if (!(def.wind.ramp >= 0) || !std::isfinite(def.wind.ramp))
		throw InputError("wind.ramp = " + std::to_string(def.wind.ramp) + " m/s^2 is out of range: must be finite and >= 0 m/s^2");
	if (def.wind.ramp > 0 && !(referenceSpeed(def.wind) > 0))
		throw InputError("wind.ramp = " + std::to_string(def.wind.ramp) +
		                 " m/s^2 needs a reference speed > 0 m/s to ramp to");
	if (def.wind.building_wake)
	{
		const SceneWind& w = def.wind;
		if (w.kind == SceneWind::Kind::Uniform)
			throw InputError("wind.building_wake = true needs a power or log profile: a uniform wind has no ground layer");
		if (def.buildings.empty())
			throw InputError("wind.building_wake = true needs a building: the scene has none");
		withPrefix("wind.", [&] {
			requireClosed("wake_cells_per_height", w.wake_cells_per_height, 4, 32);
			requireOpen("wake_spin_up", w.wake_spin_up, 0, 1000 * (1 + 1e-12));
			requireOpen("wake_average", w.wake_average, 0, 1000 * (1 + 1e-12));
		});
		const BuildingDef& b = def.buildings[0];
		const double H = b.size.y(), cell = H / w.wake_cells_per_height;
		if (std::fabs(b.center_W.y() - 0.5 * H) > 1e-9 * H)
			throw InputError("buildings[0].center = " + vec(b.center_W) + " m is out of range for wind.building_wake: the building must stand on the ground (centre y = height / 2)");
		if (std::min(b.size.x(), b.size.z()) < 4 * cell * (1 - 1e-12))
			throw InputError("wind.wake_cells_per_height = " + std::to_string(w.wake_cells_per_height) +
			                 " is out of range: the 4 cells it needs across buildings[0]'s smallest extent must be >= " +
			                 std::to_string(4 * H / std::min(b.size.x(), b.size.z())));
	}
	if (!def.plate_models.empty() && def.plate_models.size() != def.plates.size())
		throw InputError("plate_models has " + std::to_string(def.plate_models.size()) + " entries: must be empty or one per plate (" +
		                 std::to_string(def.plates.size()) + ")");
	const std::vector<std::string> names = forceModelNames();
	for (std::size_t i = 0; i < def.plate_models.size(); ++i)
		if (!def.plate_models[i].empty() && std::find(names.begin(), names.end(), def.plate_models[i]) == names.end())
			throw InputError("plates[" + std::to_string(i) + "].model = '" + def.plate_models[i] + "' is out of range: must be a registered force model");
	for (std::size_t r = 0; r < def.roofs.size(); ++r)
		validate(def.roofs[r], def.buildings, "roofs[" + std::to_string(r) + "].");
}

cfd::BuildingWakeDef buildingWakeDef(const SceneDef& def)
{
	const SceneWind& w = def.wind;
	const BuildingDef& b = def.buildings.at(0);
	cfd::BuildingWakeDef d;
	if (w.kind == SceneWind::Kind::PowerLaw)
	{
		d.inflow.law = ProfileLaw::Power;
		d.inflow.u_ref = w.power_law.u_ref;
		d.inflow.y_ref = w.power_law.y_ref;
		d.inflow.exponent = w.power_law.exponent;
	}
	else
	{
		d.inflow.law = ProfileLaw::Log;
		d.inflow.u_ref = w.log_law.u_ref;
		d.inflow.y_ref = w.log_law.y_ref;
		d.inflow.z0 = w.log_law.z0;
	}
	d.dim = 3;
	d.building_x = b.center_W.x() - 0.5 * b.size.x();
	d.building_length = b.size.x();
	d.building_height = b.size.y();
	d.building_width = b.size.z();
	d.building_z = b.center_W.z();
	d.cell = b.size.y() / w.wake_cells_per_height;
	d.upstream = 3.0;
	d.downstream = 8.0;
	d.fringe = 2.0;
	d.top = 5.0;
	d.side = 3.0;
	d.spin_up = w.wake_spin_up;
	d.average = w.wake_average;
	return d;
}

double referenceSpeed(const SceneWind& w)
{
	switch (w.kind)
	{
	case SceneWind::Kind::Uniform: return w.uniform_W.length();
	case SceneWind::Kind::PowerLaw: return w.power_law.u_ref;
	default: return w.log_law.u_ref;
	}
}

const char* hitKindName(HitKind k)
{
	switch (k)
	{
	case HitKind::Ground: return "ground";
	case HitKind::Building: return "building";
	case HitKind::Plate: return "plate";
	default: return "none";
	}
}

Scene::Scene(const SceneDef& def) : m_def(def)
{
	validate(def);

	// the world, double precision, Y up, g = 9.81 m/s^2
	m_config = std::make_unique<btDefaultCollisionConfiguration>();
	m_dispatcher = std::make_unique<btCollisionDispatcher>(m_config.get());
	m_broadphase = std::make_unique<btDbvtBroadphase>();
	m_solver = std::make_unique<btSequentialImpulseConstraintSolver>();
	m_world = std::make_unique<btDiscreteDynamicsWorld>(m_dispatcher.get(), m_broadphase.get(), m_solver.get(), m_config.get());
	m_world->setGravity(btVector3(0, -9.81, 0));

	// ground plane y = 0 and static box buildings (mass 0)
	if (def.ground)
	{
		m_groundShape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0);
		btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, m_groundShape.get());
		info.m_friction = def.ground_friction;
		info.m_restitution = def.ground_restitution;
		m_groundBody = std::make_unique<btRigidBody>(info);
		m_world->addRigidBody(m_groundBody.get());
	}
	for (const BuildingDef& b : def.buildings)
	{
		m_buildingShapes.push_back(std::make_unique<btBoxShape>(0.5 * b.size));
		btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, m_buildingShapes.back().get());
		info.m_startWorldTransform.setIdentity();
		info.m_startWorldTransform.setOrigin(b.center_W);
		info.m_friction = b.friction;
		info.m_restitution = b.restitution;
		m_buildingBodies.push_back(std::make_unique<btRigidBody>(info));
		m_world->addRigidBody(m_buildingBodies.back().get());
	}

	// plates
	for (const PlateDef& p : def.plates)
	{
		m_plates.push_back(std::make_unique<Plate>(p));
		m_world->addRigidBody(m_plates.back()->body());
	}

	// wind, model and plugin
	std::unique_ptr<WindField> wind;
	if (def.wind.building_wake)
		wind = std::make_unique<cfd::BuildingWake>(buildingWakeDef(def));
	else if (def.wind.kind == SceneWind::Kind::Uniform)
		wind = std::make_unique<UniformWind>(def.wind.uniform_W);
	else if (def.wind.kind == SceneWind::Kind::PowerLaw)
		wind = std::make_unique<PowerLawWind>(def.wind.power_law);
	else
		wind = std::make_unique<LogLawWind>(def.wind.log_law);
	if (def.wind.ramp > 0)
		m_wind = std::make_unique<RampedWind>(std::move(wind), def.wind.ramp, referenceSpeed(def.wind));
	else
		m_wind = std::move(wind);
	const bool planarModel = def.aero && makeForceModel(def.model, def.model_options)->planar();
	if (def.aero)
	{
		m_model = makeForceModel(def.model, def.model_options);
		AeroPluginDef pd;
		pd.air_density = def.air_density;
		pd.wind = m_wind.get();
		pd.model = m_model.get();
		m_plugin = std::make_unique<AeroPlugin>(pd);
		for (std::size_t i = 0; i < m_plates.size(); ++i)
		{
			ForceModel* model = def.plate_models.empty() ? nullptr : modelFor(def.plate_models[i]);
			withPrefix("plates[" + std::to_string(i) + "]: ", [&] { m_plugin->addPlate(*m_plates[i], model); });
		}
		m_plugin->install(m_world.get());
	}

	// roofs: a static attic prism on the building, sheets held to it by breakable fixed constraints
	for (std::size_t r = 0; r < def.roofs.size(); ++r)
	{
		const RoofDef& roof = def.roofs[r];
		const RoofGeometry g = roofGeometry(roof, def.buildings[std::size_t(roof.building)]);
		m_roofGeometry.push_back(g);
		auto hull = std::make_unique<btConvexHullShape>();
		for (double z : {g.z_min, g.z_max})
		{
			hull->addPoint(btVector3(g.x_eave0, g.y_eave, z), false);
			hull->addPoint(btVector3(g.x_eave1, g.y_eave, z), false);
			hull->addPoint(btVector3(g.x_ridge, g.y_ridge, z), false);
		}
		hull->recalcLocalAabb();
		// a hull's margin lies outside its points: keep it well below the sheets' clearance
		hull->setMargin(0.1 * roof.gap);
		btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, hull.get());
		info.m_startWorldTransform.setIdentity();
		info.m_friction = def.buildings[std::size_t(roof.building)].friction;
		info.m_restitution = def.buildings[std::size_t(roof.building)].restitution;
		m_roofShapes.push_back(std::move(hull));
		m_roofBodies.push_back(std::make_unique<btRigidBody>(info));
		btRigidBody* roofBody = m_roofBodies.back().get();
		m_world->addRigidBody(roofBody);
		const std::vector<std::vector<double>> capacities = fastenerCapacities(roof);
		for (std::size_t k = 0; k < roof.sheets.size(); ++k)
		{
			const SheetDef& sd = roof.sheets[k];
			SheetState st;
			st.place = placeSheet(g, roof, sd);
			PlateDef pd = defaultPlateDef();
			pd.geometry.length = sd.length;
			pd.geometry.width = sd.width;
			pd.geometry.thickness = sd.thickness;
			pd.mass = sd.mass;
			pd.x_WP = st.place.x_WP;
			pd.q_WP = st.place.q_WP;
			pd.planar = planarModel;
			m_sheets.push_back(std::make_unique<Plate>(pd));
			btRigidBody* body = m_sheets.back()->body();
			m_world->addRigidBody(body);
			// fasteners at the centres of equal cells of the sheet, on its underside
			const btTransform X_WP(st.place.q_WP, st.place.x_WP);
			for (int a = 0; a < sd.fasteners_along; ++a)
				for (int c = 0; c < sd.fasteners_across; ++c)
				{
					const btVector3 r_P((a + 0.5) / sd.fasteners_along * sd.length - 0.5 * sd.length, -0.5 * sd.thickness,
					                    (c + 0.5) / sd.fasteners_across * sd.width - 0.5 * sd.width);
					btTransform inSheet;
					inSheet.setIdentity();
					inSheet.setOrigin(r_P);
					const btTransform inRoof = X_WP * inSheet;  // the roof body's frame is the world
					auto f = std::make_unique<btFixedConstraint>(*body, *roofBody, inSheet, inRoof);
					f->setBreakingImpulseThreshold(capacities[k][st.fasteners.size()] * def.dt);
					m_world->addConstraint(f.get(), true);
					st.fasteners.push_back(std::move(f));
				}
			st.capacity = capacities[k];
			SheetRecord rec;
			rec.roof = int(r);
			rec.index = int(k);
			const SheetCp cp = sheetCp(g, roof, sd);
			rec.zone = cp.main_zone;
			rec.cp_net = cp.cp_net;
			rec.area = sd.length * sd.width;
			rec.capacities = capacities[k];
			rec.strength = sheetStrength(capacities[k]);
			m_sheetRecords.push_back(rec);
			m_sheetState.push_back(std::move(st));
		}
	}
	m_sheetRows.resize(m_sheets.size());
	m_rows.resize(m_plates.size());
	m_pending.resize(m_plates.size());
}

Scene::~Scene()
{
	if (m_plugin) m_plugin->uninstall();
	for (auto& st : m_sheetState)
		for (auto& f : st.fasteners)
			if (f) m_world->removeConstraint(f.get());
	for (auto& p : m_sheets) m_world->removeRigidBody(p->body());
	for (auto& b : m_roofBodies) m_world->removeRigidBody(b.get());
	for (auto& p : m_plates) m_world->removeRigidBody(p->body());
	for (auto& b : m_buildingBodies) m_world->removeRigidBody(b.get());
	if (m_groundBody) m_world->removeRigidBody(m_groundBody.get());
	m_plugin.reset();
	m_world.reset();
}

ForceModel* Scene::modelFor(const std::string& name)
{
	if (name.empty() || name == m_def.model) return nullptr;
	for (auto& m : m_plateModels)
		if (m.first == name) return m.second.get();
	m_plateModels.emplace_back(name, makeForceModel(name, m_def.model_options));
	return m_plateModels.back().second.get();
}

double Scene::roofWindSpeed(int r, double t) const
{
	const RoofGeometry& g = m_roofGeometry.at(std::size_t(r));
	return m_wind->velocityAt(t, btVector3(g.x_ridge, g.y_ridge, 0.5 * (g.z_min + g.z_max))).length();
}

// the roof's loads at the start of the step (time t): fasteners broken by Bullet in the last step
// are taken out, the withdrawal load is shared among the intact fasteners by tributary area (equal
// cells: equally), every fastener whose share reaches its capacity breaks (repeated until the rest
// hold); a sheet without fasteners lifts off under the roof pressure and is handed to the force
// model once it is liftoff_height off its place
void Scene::updateRoofs()
{
	const double t = time();
	for (std::size_t i = 0; i < m_sheets.size(); ++i)
	{
		SheetState& st = m_sheetState[i];
		SheetRecord& rec = m_sheetRecords[i];
		if (rec.failed && !st.lifting) continue;  // in free flight
		const double U = roofWindSpeed(rec.roof, t);
		const double q = 0.5 * m_def.air_density * U * U;
		const double uplift = -rec.cp_net * q * rec.area;  // along n [N]
		st.F_W = uplift * st.place.n_W;
		btRigidBody* body = m_sheets[i]->body();
		if (rec.failed)
		{
			// lift-off: the roof pressure acts until the sheet is liftoff_height off its place
			const double height = (body->getCenterOfMassPosition() - rec.x_fail).dot(st.place.n_W);
			if (height < m_def.roofs[std::size_t(rec.roof)].liftoff_height)
			{
				body->applyCentralImpulse(st.F_W * m_def.dt);
				continue;
			}
			st.lifting = false;
			st.F_W.setZero();
			if (m_plugin)
			{
				m_plugin->addPlate(*m_sheets[i]);
				st.pluginIndex = m_plugin->bodyCount() - 1;
			}
			continue;
		}
		for (auto& f : st.fasteners)
			if (f && !f->isEnabled())
			{
				m_world->removeConstraint(f.get());
				f.reset();
				++rec.fasteners_broken;
			}
		const double load = uplift + m_sheets[i]->mass() * m_world->getGravity().dot(st.place.n_W);  // minus m g cos(pitch)
		bool broke = true;
		while (broke && rec.fasteners_broken < int(st.fasteners.size()))
		{
			broke = false;
			const double share = load / double(int(st.fasteners.size()) - rec.fasteners_broken);
			for (std::size_t k = 0; k < st.fasteners.size(); ++k)
				if (st.fasteners[k] && share >= st.capacity[k])
				{
					m_world->removeConstraint(st.fasteners[k].get());
					st.fasteners[k].reset();
					++rec.fasteners_broken;
					broke = true;
				}
		}
		if (rec.fasteners_broken < int(st.fasteners.size())) continue;
		rec.failed = true;
		rec.t_fail = t;
		rec.u_fail = U;
		rec.x_fail = body->getCenterOfMassPosition();
		st.lifting = true;
		body->applyCentralImpulse(st.F_W * m_def.dt);
	}
}

void Scene::record(std::vector<TrajectoryRow>& rows, const btRigidBody* b) const
{
	rows.push_back(bodyStateRow(b, time(), m_steps));
}

void Scene::step()
{
	const bool keep = m_def.record_every > 0 && m_steps % m_def.record_every == 0;
	if (keep)
	{
		for (int i = 0; i < plateCount(); ++i) record(m_rows[std::size_t(i)], m_plates[std::size_t(i)]->body());
		for (int i = 0; i < sheetCount(); ++i) record(m_sheetRows[std::size_t(i)], m_sheets[std::size_t(i)]->body());
	}
	updateRoofs();
	m_world->stepSimulation(m_def.dt, 0);
	// released sheets: the first touch of the ground (the lowest corner of the box)
	for (std::size_t i = 0; i < m_sheets.size(); ++i)
	{
		SheetRecord& rec = m_sheetRecords[i];
		if (!rec.failed || rec.grounded || !m_groundBody) continue;
		const btTransform& X = m_sheets[i]->body()->getCenterOfMassTransform();
		const PlateGeometry& g = m_sheets[i]->geometry();
		const btVector3 row = X.getBasis().getRow(1);
		const double reach = 0.5 * (std::fabs(row.x()) * g.length + std::fabs(row.y()) * g.thickness + std::fabs(row.z()) * g.width);
		if (X.getOrigin().y() - reach > 0.02) continue;
		rec.grounded = true;
		rec.t_ground = time() + m_def.dt;
		rec.x_ground = X.getOrigin();
	}
	// the load computed from the recorded state is the one applied in this step (an attached
	// sheet's: the roof-pressure uplift its fasteners carry)
	if (keep && m_plugin)
	{
		for (int i = 0; i < plateCount(); ++i)
		{
			TrajectoryRow& r = m_rows[std::size_t(i)].back();
			const AeroLoad& load = m_plugin->lastLoad(i);
			r.F_W = load.F_W;
			r.M_W = load.M_W;
		}
		for (int i = 0; i < sheetCount(); ++i)
		{
			TrajectoryRow& r = m_sheetRows[std::size_t(i)].back();
			const SheetState& st = m_sheetState[std::size_t(i)];
			if (st.pluginIndex >= 0)
			{
				const AeroLoad& load = m_plugin->lastLoad(st.pluginIndex);
				r.F_W = load.F_W;
				r.M_W = load.M_W;
			}
			else
				r.F_W = st.F_W;
		}
	}
	++m_steps;
}

void Scene::runUntil(double t_end)
{
	requireFinite("t_end", t_end, "s");
	while (time() < t_end - 0.5 * m_def.dt) step();
}

Plate& Scene::plate(int i)
{
	return *m_plates.at(std::size_t(i));
}

const Plate& Scene::plate(int i) const
{
	return *m_plates.at(std::size_t(i));
}

const std::vector<TrajectoryRow>& Scene::trajectory(int i) const
{
	return m_rows.at(std::size_t(i));
}

const ImpactRecord& Scene::impact(int i) const
{
	static const ImpactRecord kNone;
	if (i < 0 || i >= plateCount())
		throw InputError("plate index = " + std::to_string(i) + " is out of range: must be in [0, " +
		                 std::to_string(plateCount()) + ")");
	return m_plugin ? m_plugin->impact(i) : kNone;
}

HitKind Scene::kindOf(const ImpactRecord& r) const
{
	if (!r.happened) return HitKind::None;
	if (r.other && r.other == m_groundBody.get()) return HitKind::Ground;
	for (const auto& b : m_buildingBodies)
		if (r.other == b.get()) return HitKind::Building;
	for (const auto& b : m_roofBodies)
		if (r.other == b.get()) return HitKind::Building;
	for (const auto& p : m_plates)
		if (r.other == p->body()) return HitKind::Plate;
	for (const auto& p : m_sheets)
		if (r.other == p->body()) return HitKind::Plate;
	return HitKind::None;
}

HitKind Scene::hitKind(int i) const
{
	return kindOf(impact(i));
}

int Scene::hitBuilding(int i) const
{
	const ImpactRecord& r = impact(i);
	for (std::size_t k = 0; r.happened && k < m_buildingBodies.size(); ++k)
		if (r.other == m_buildingBodies[k].get()) return static_cast<int>(k);
	for (std::size_t k = 0; r.happened && k < m_roofBodies.size(); ++k)
		if (r.other == m_roofBodies[k].get()) return m_def.roofs[k].building;
	return -1;
}

Plate& Scene::sheet(int i)
{
	return *m_sheets.at(std::size_t(i));
}

const Plate& Scene::sheet(int i) const
{
	return *m_sheets.at(std::size_t(i));
}

const SheetRecord& Scene::sheetRecord(int i) const
{
	return m_sheetRecords.at(std::size_t(i));
}

const std::vector<TrajectoryRow>& Scene::sheetTrajectory(int i) const
{
	return m_sheetRows.at(std::size_t(i));
}

const ImpactRecord& Scene::sheetImpact(int i) const
{
	static const ImpactRecord kNone;
	const SheetState& st = m_sheetState.at(std::size_t(i));
	return m_plugin && st.pluginIndex >= 0 ? m_plugin->impact(st.pluginIndex) : kNone;
}

HitKind Scene::sheetHitKind(int i) const
{
	return kindOf(sheetImpact(i));
}

int Scene::hitPlate(int i) const
{
	const ImpactRecord& r = impact(i);
	for (std::size_t k = 0; r.happened && k < m_plates.size(); ++k)
		if (r.other == m_plates[k]->body()) return static_cast<int>(k);
	return -1;
}

std::string sceneTrajectoryCsv(const std::vector<TrajectoryRow>& rows)
{
	std::ostringstream s;
	s.precision(17);
	s << "t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz\n";
	for (const TrajectoryRow& r : rows)
	{
		s << r.t << ',' << r.x_WP.x() << ',' << r.x_WP.y() << ',' << r.x_WP.z() << ',' << r.q_WP.w() << ','
		  << r.q_WP.x() << ',' << r.q_WP.y() << ',' << r.q_WP.z() << ',' << r.v_WP.x() << ',' << r.v_WP.y() << ','
		  << r.v_WP.z() << ',' << r.w_WP.x() << ',' << r.w_WP.y() << ',' << r.w_WP.z() << ',' << r.F_W.x() << ','
		  << r.F_W.y() << ',' << r.F_W.z() << ',' << r.M_W.x() << ',' << r.M_W.y() << ',' << r.M_W.z() << '\n';
	}
	return s.str();
}

std::string impactTableCsv(const Scene& scene)
{
	std::ostringstream s;
	s.precision(17);
	s << "plate,t,x,y,z,speed,kinetic_energy,momentum,hit\n";
	for (int i = 0; i < scene.plateCount(); ++i)
	{
		const ImpactRecord& r = scene.impact(i);
		if (!r.happened) continue;
		s << i << ',' << r.t << ',' << r.x_WP.x() << ',' << r.x_WP.y() << ',' << r.x_WP.z() << ',' << r.speed << ','
		  << r.kinetic_energy << ',' << r.momentum << ',' << hitKindName(scene.hitKind(i)) << '\n';
	}
	return s.str();
}

std::string scenePlateFileName(int i)
{
	char name[64];
	std::snprintf(name, sizeof name, "scene_plate_%02d.csv", i);
	return name;
}

std::string sceneDescriptionJson(const Scene& scene)
{
	auto vec = [](const btVector3& v) {
		Json a = Json::array();
		for (int k = 0; k < 3; ++k) a.push(Json(double(v[k])));
		return a;
	};
	Json buildings = Json::array(), plates = Json::array();
	for (const BuildingDef& b : scene.def().buildings)
	{
		Json j = Json::object();
		j.set("center", vec(b.center_W));
		j.set("size", vec(b.size));
		buildings.push(j);
	}
	auto body = [](const std::string& file, const PlateGeometry& g) {
		Json j = Json::object();
		j.set("trajectory", file);
		j.set("length", g.length);
		j.set("width", g.width);
		j.set("thickness", g.thickness);
		return j;
	};
	for (int i = 0; i < scene.plateCount(); ++i) plates.push(body(scenePlateFileName(i), scene.plate(i).geometry()));
	Json sheets = Json::array();
	for (int i = 0; i < scene.sheetCount(); ++i)
	{
		char name[64];
		std::snprintf(name, sizeof name, "scene_sheet_%02d.csv", i);
		sheets.push(body(name, scene.sheet(i).geometry()));
	}
	Json d = Json::object();
	d.set("buildings", buildings);
	d.set("plates", plates);
	d.set("sheets", sheets);
	return d.dump(2) + "\n";
}

long writeSceneParaView(const Scene& scene, const std::string& dir, double every)
{
	// the plates' rows, then the roof sheets'
	std::vector<RecordedBody> bodies;
	for (int i = 0; i < scene.plateCount(); ++i) bodies.push_back(RecordedBody{scene.plate(i).geometry(), &scene.trajectory(i)});
	for (int i = 0; i < scene.sheetCount(); ++i) bodies.push_back(RecordedBody{scene.sheet(i).geometry(), &scene.sheetTrajectory(i)});
	return writeParaViewFlights(dir, bodies, every);
}

std::string sheetTableCsv(const Scene& scene)
{
	std::ostringstream s;
	s.precision(17);
	s << "sheet,roof,index,face,zone,cp_net,area,strength,fasteners,fasteners_broken,failed,t_fail,u_fail,x_fail,y_fail,z_fail,"
	     "landed,t_land,x_land,y_land,z_land,hit,grounded,t_ground,x_ground,z_ground\n";
	for (int i = 0; i < scene.sheetCount(); ++i)
	{
		const SheetRecord& r = scene.sheetRecord(i);
		const SheetDef& d = scene.def().roofs[std::size_t(r.roof)].sheets[std::size_t(r.index)];
		s << i << ',' << r.roof << ',' << r.index << ',' << (d.face == 0 ? "windward" : "leeward") << ',' << roofZoneName(r.zone)
		  << ',' << r.cp_net << ',' << r.area << ',' << r.strength << ',' << r.capacities.size() << ',' << r.fasteners_broken << ','
		  << (r.failed ? 1 : 0) << ',';
		if (r.failed)
			s << r.t_fail << ',' << r.u_fail << ',' << r.x_fail.x() << ',' << r.x_fail.y() << ',' << r.x_fail.z() << ',';
		else
			s << ",,,,,";
		const ImpactRecord& imp = scene.sheetImpact(i);
		if (imp.happened)
			s << "1," << imp.t << ',' << imp.x_WP.x() << ',' << imp.x_WP.y() << ',' << imp.x_WP.z() << ','
			  << hitKindName(scene.sheetHitKind(i)) << ',';
		else
			s << "0,,,,,none,";
		if (r.grounded)
			s << "1," << r.t_ground << ',' << r.x_ground.x() << ',' << r.x_ground.z() << '\n';
		else
			s << "0,,,\n";
	}
	return s.str();
}

SceneDef makeBenchmarkScene(int n, double spacing, double wind, double dt)
{
	if (n < 1) throw InputError("plates = " + std::to_string(n) + " is out of range: must be >= 1");
	requireOpen("spacing", spacing, 1.5, 1e6, "m");  // > the 1.41 m plate diagonal
	requireFinite("wind", wind, "m/s");
	SceneDef def;
	def.ground = false;
	def.model = "qs2";
	def.wind.kind = SceneWind::Kind::Uniform;
	def.wind.uniform_W = btVector3(wind, 0, 0);
	def.dt = dt;
	def.record_every = 0;
	int side = 1;
	while (side * side * side < n) ++side;
	for (int k = 0; k < n; ++k)
	{
		const int ix = k % side, iy = (k / side) % side, iz = k / (side * side);
		PlateDef p = defaultPlateDef();
		p.planar = true;
		p.x_WP = btVector3(ix * spacing, 100.0 + iy * spacing, iz * spacing);
		// pitch about +Z through a fixed sequence of angles in (-90, 90] deg
		const double alpha = (-80.0 + 17.0 * (k % 10)) * SIMD_PI / 180.0;
		p.q_WP = btQuaternion(btVector3(0, 0, 1), -alpha);
		p.v_WP = btVector3(wind, 0, 0);
		def.plates.push_back(p);
	}
	return def;
}

}  // namespace wb
