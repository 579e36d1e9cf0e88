#include "scene.h"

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

}  // namespace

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
	else
		withPrefix("wind.power_law.", [&] { PowerLawWind check(def.wind.power_law); });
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
	if (def.wind.kind == SceneWind::Kind::Uniform)
		m_wind = std::make_unique<UniformWind>(def.wind.uniform_W);
	else
		m_wind = std::make_unique<PowerLawWind>(def.wind.power_law);
	if (def.aero)
	{
		m_model = makeForceModel(def.model, def.model_options);
		AeroPluginDef pd;
		pd.air_density = def.air_density;
		pd.wind = m_wind.get();
		pd.model = m_model.get();
		m_plugin = std::make_unique<AeroPlugin>(pd);
		for (std::size_t i = 0; i < m_plates.size(); ++i)
			withPrefix("plates[" + std::to_string(i) + "]: ", [&] { m_plugin->addPlate(*m_plates[i]); });
		m_plugin->install(m_world.get());
	}
	m_rows.resize(m_plates.size());
	m_pending.resize(m_plates.size());
}

Scene::~Scene()
{
	if (m_plugin) m_plugin->uninstall();
	for (auto& p : m_plates) m_world->removeRigidBody(p->body());
	for (auto& b : m_buildingBodies) m_world->removeRigidBody(b.get());
	if (m_groundBody) m_world->removeRigidBody(m_groundBody.get());
	m_plugin.reset();
	m_world.reset();
}

void Scene::record(std::vector<TrajectoryRow>& rows, int i) const
{
	const btRigidBody* b = m_plates[std::size_t(i)]->body();
	TrajectoryRow r;
	r.t = time();
	r.step = m_steps;
	const btTransform& X = b->getCenterOfMassTransform();
	r.x_WP = X.getOrigin();
	r.q_WP = X.getRotation();
	r.v_WP = b->getLinearVelocity();
	r.w_WP = b->getAngularVelocity();
	rows.push_back(r);
}

void Scene::step()
{
	const bool keep = m_def.record_every > 0 && m_steps % m_def.record_every == 0;
	if (keep)
		for (int i = 0; i < plateCount(); ++i) record(m_rows[std::size_t(i)], i);
	m_world->stepSimulation(m_def.dt, 0);
	// the load computed from the recorded state is the one applied in this step
	if (keep && m_plugin)
		for (int i = 0; i < plateCount(); ++i)
		{
			TrajectoryRow& r = m_rows[std::size_t(i)].back();
			const AeroLoad& load = m_plugin->lastLoad(i);
			r.F_W = load.F_W;
			r.M_W = load.M_W;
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

HitKind Scene::hitKind(int i) const
{
	const ImpactRecord& r = impact(i);
	if (!r.happened) return HitKind::None;
	if (r.other && r.other == m_groundBody.get()) return HitKind::Ground;
	if (hitBuilding(i) >= 0) return HitKind::Building;
	if (hitPlate(i) >= 0) return HitKind::Plate;
	return HitKind::None;
}

int Scene::hitBuilding(int i) const
{
	const ImpactRecord& r = impact(i);
	for (std::size_t k = 0; r.happened && k < m_buildingBodies.size(); ++k)
		if (r.other == m_buildingBodies[k].get()) return static_cast<int>(k);
	return -1;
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
	for (int i = 0; i < scene.plateCount(); ++i)
	{
		const PlateGeometry& g = scene.plate(i).geometry();
		Json j = Json::object();
		j.set("trajectory", scenePlateFileName(i));
		j.set("length", g.length);
		j.set("width", g.width);
		j.set("thickness", g.thickness);
		plates.push(j);
	}
	Json d = Json::object();
	d.set("buildings", buildings);
	d.set("plates", plates);
	return d.dump(2) + "\n";
}

long writeSceneParaView(const Scene& scene, const std::string& dir, double every)
{
	std::vector<std::vector<FlightRow>> rows(std::size_t(scene.plateCount()));
	std::vector<RecordedBody> bodies;
	for (int i = 0; i < scene.plateCount(); ++i)
	{
		for (const TrajectoryRow& t : scene.trajectory(i))
		{
			FlightRow r;
			r.t = t.t;
			r.x_WP = t.x_WP;
			r.q_WP = t.q_WP;
			r.v_WP = t.v_WP;
			r.w_WP = t.w_WP;
			r.F_W = t.F_W;
			r.M_W = t.M_W;
			r.step = t.step;
			rows[std::size_t(i)].push_back(r);
		}
		bodies.push_back(RecordedBody{scene.plate(i).geometry(), &rows[std::size_t(i)]});
	}
	return writeParaViewFlights(dir, bodies, every);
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
