#include "scene_config.h"

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "windborne/errors.h"

namespace wb {

namespace {

using config::ConfigNode;
using config::ConfigTable;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDeg = SIMD_PI / 180.0;

btVector3 vec3(ConfigTable& t, const std::string& key, const btVector3& fallback, double lo, double hi, const char* unit)
{
	if (!t.has(key))
	{
		t.alsoKnown({key});
		return fallback;
	}
	const std::vector<double> v = t.numbers(key, 3, lo, hi, unit);
	return btVector3(v[0], v[1], v[2]);
}

// a key that belongs to another choice of the table ("exponent" with profile = "log")
void refuseForeign(ConfigTable& t, const std::string& key, const std::string& why)
{
	if (const ConfigNode* n = t.node(key)) throw InputError(n->where() + ": " + key + " in " + t.context() + " does not apply: " + why);
}

bool planarModel(const std::string& name)
{
	return makeForceModel(name)->planar();
}

// "FILE:LINE" of the tables the scene's fields come from, to place validate()'s messages
struct Places
{
	std::vector<std::pair<std::string, std::string>> byPrefix;  // "roofs[0].sheets[2]." -> "scene.toml:31"
	std::string file;
	std::string placeOf(const std::string& message) const
	{
		std::size_t best = 0;
		std::string where = file;
		for (const auto& p : byPrefix)
			if (message.compare(0, p.first.size(), p.first) == 0 && p.first.size() > best)
			{
				best = p.first.size();
				where = p.second;
			}
		return where;
	}
};

void readWind(ConfigTable& w, SceneWind& wind)
{
	const std::string profile = w.choice("profile", "power", {"uniform", "power", "log"});
	const double speed = w.number("speed", 20.0, 0, 150, "m/s");
	wind.ramp = w.number("ramp", 0.0, 0, 100, "m/s^2");
	if (profile == "uniform")
	{
		wind.kind = SceneWind::Kind::Uniform;
		wind.uniform_W = btVector3(speed, 0, 0);
		for (const char* k : {"reference_height", "exponent", "roughness"})
			refuseForeign(w, k, "a uniform wind has no profile");
	}
	else if (profile == "power")
	{
		wind.kind = SceneWind::Kind::PowerLaw;
		wind.power_law.u_ref = speed;
		wind.power_law.y_ref = w.number("reference_height", 10.0, 0.1, 1000, "m");
		wind.power_law.exponent = w.number("exponent", 0.14, 0, 1);
		refuseForeign(w, "roughness", "it belongs to profile = 'log'");
	}
	else
	{
		wind.kind = SceneWind::Kind::LogLaw;
		wind.log_law.u_ref = speed;
		wind.log_law.y_ref = w.number("reference_height", 10.0, 0.1, 1000, "m");
		wind.log_law.z0 = w.number("roughness", 0.03, 1e-5, 5, "m");
		refuseForeign(w, "exponent", "it belongs to profile = 'power'");
	}
	wind.building_wake = w.boolean("building_wake", false);
	if (wind.building_wake)
	{
		wind.wake_cells_per_height = w.number("wake_cells_per_height", wind.wake_cells_per_height, 4, 32);
		wind.wake_spin_up = w.number("wake_spin_up", wind.wake_spin_up, 1e-3, 1000, "H/U(H)");
		wind.wake_average = w.number("wake_average", wind.wake_average, 1e-3, 1000, "H/U(H)");
		if (profile == "uniform")
			throw InputError(w.source().where() + ": building_wake = true in [wind] needs profile = 'power' or 'log': a uniform wind has no ground layer");
	}
	else
		for (const char* k : {"wake_cells_per_height", "wake_spin_up", "wake_average"})
			refuseForeign(w, k, "it belongs to building_wake = true");
	if (wind.ramp > 0 && !(speed > 0))
		throw InputError(w.source().where() + ": ramp = " + std::to_string(wind.ramp) + " m/s^2 in [wind] needs speed > 0 m/s (the speed it ramps to)");
	w.finish();
}

BuildingDef readBuilding(ConfigTable& t)
{
	BuildingDef b;
	b.size = vec3(t, "size", b.size, 1e-3, 1e4, "m");
	// default: standing on the ground at the origin
	b.center_W = vec3(t, "center", btVector3(0, 0.5 * b.size.y(), 0), -1e5, 1e5, "m");
	b.friction = t.number("friction", b.friction, 0, 1);
	b.restitution = t.number("restitution", b.restitution, 0, 1);
	t.finish();
	return b;
}

PlateDef readPlate(ConfigTable& t, const std::string& sceneModel, std::string& model)
{
	PlateDef p = defaultPlateDef();
	p.x_WP = vec3(t, "position", p.x_WP, -1e5, 1e5, "m");
	p.geometry.length = t.number("length", p.geometry.length, 1e-3, 100, "m");
	p.geometry.width = t.number("width", p.geometry.width, 1e-3, 100, "m");
	p.geometry.thickness = t.number("thickness", p.geometry.thickness, 1e-4, 10, "m");
	if (t.has("mass") && t.has("density"))
		throw InputError(t.source().member("density")->where() + ": density in " + t.context() +
		                 " does not apply: give either mass or density, not both");
	p.mass = t.number("mass", p.mass, 1e-6, 1e5, "kg");
	p.density = t.number("density", 0.0, 1e-3, 1e5, "kg/m^3");
	const double pitch = t.number("pitch", 0.0, -180, 180, "deg");
	const double roll = t.number("roll", 0.0, -180, 180, "deg");
	const double yaw = t.number("yaw", 0.0, -180, 180, "deg");
	p.v_WP = vec3(t, "velocity", p.v_WP, -1e3, 1e3, "m/s");
	p.w_WP = vec3(t, "spin", p.w_WP, -1e3, 1e3, "rad/s");
	p.friction = t.number("friction", p.friction, 0, 1);
	p.restitution = t.number("restitution", p.restitution, 0, 1);
	model = t.choice("model", "", forceModelNames());
	const std::string used = model.empty() ? sceneModel : model;
	if (planarModel(used))
	{
		if (roll != 0 || yaw != 0 || p.v_WP.z() != 0 || p.w_WP.x() != 0 || p.w_WP.y() != 0)
			throw InputError(t.source().where() + ": " + t.context() + " flies under the planar model '" + used +
			                 "': roll, yaw, velocity z and spin x, y must be 0");
		p.planar = true;
		p.q_WP = btQuaternion(btVector3(0, 0, 1), -pitch * kDeg);
	}
	else
	{
		const btQuaternion qYaw(btVector3(0, 1, 0), yaw * kDeg), qRoll(btVector3(1, 0, 0), roll * kDeg);
		const btQuaternion qPitch(btVector3(0, 0, 1), -pitch * kDeg);
		p.q_WP = (qYaw * qRoll * qPitch).normalized();
	}
	t.finish();
	return p;
}

// a number in (0, hi]
double positive(ConfigTable& t, const std::string& key, double fallback, double hi, const char* unit)
{
	const double v = t.number(key, fallback, 0, hi, unit);
	if (!(v > 0))
		throw InputError(t.source().member(key)->where() + ": " + key + " = 0 " + unit + " in " + t.context() +
		                 " is out of range: must be in (0, " + std::to_string(long(hi)) + "] " + unit);
	return v;
}

// the fastener and capacity keys shared by [roof.grid] and [[roof.sheet]]
void readFastening(ConfigTable& t, SheetDef& s)
{
	s.thickness = t.number("thickness", s.thickness, 1e-4, 1, "m");
	if (t.has("fasteners"))
	{
		const std::vector<double> n = t.numbers("fasteners", 2, 1, 20);
		if (n[0] != std::floor(n[0]) || n[1] != std::floor(n[1]))
			throw InputError(t.source().member("fasteners")->where() + ": " + t.describe("fasteners") +
			                 " must be two whole numbers [along the slope, along the ridge]");
		s.fasteners_along = int(n[0]);
		s.fasteners_across = int(n[1]);
	}
	else
		t.alsoKnown({"fasteners"});
	s.capacity = positive(t, "capacity", s.capacity, 1e7, "N");
	s.capacity_cov = t.number("capacity_cov", s.capacity_cov, 0, 1);
}

void readRoof(ConfigTable& t, RoofDef& roof, const SceneDef& def, Places& places, const std::string& prefix)
{
	roof.building = int(t.integer("building", 0, 0, 1000000));
	roof.pitch_deg = t.number("pitch", roof.pitch_deg, 5, 45, "deg");
	roof.cpi = t.number("cpi", roof.cpi, -1, 1);
	roof.gap = t.number("gap", roof.gap, 1e-4, 1, "m");
	roof.liftoff_height = t.number("liftoff_height", roof.liftoff_height, 1e-3, 100, "m");
	roof.seed = std::uint64_t(t.integer("seed", 1, 0, std::numeric_limits<long long>::max()));
	if (roof.building >= int(def.buildings.size()))
	{
		const ConfigNode* at = t.source().member("building");
		const std::string range = def.buildings.empty() ? "the scene has no [[building]]"
		                                                : "must be in [0, " + std::to_string(int(def.buildings.size()) - 1) + "] (a [[building]] of the scene)";
		throw InputError((at ? at->where() : t.source().where()) + ": building = " + std::to_string(roof.building) + " in " +
		                 t.context() + " is out of range: " + range);
	}
	const RoofGeometry g = roofGeometry(roof, def.buildings[std::size_t(roof.building)]);
	if (const ConfigNode* gridNode = t.table("grid"))
	{
		ConfigTable grid(*gridNode, t.context() + " [grid]");
		const int rows = int(grid.integer("rows", 2, 1, 50));
		const int columns = int(grid.integer("columns", 4, 1, 200));
		const std::string faces = grid.choice("faces", "both", {"both", "windward", "leeward"});
		const double density = grid.number("areal_density", 4.5, 1e-3, 1e3, "kg/m^2");
		SheetDef proto;
		readFastening(grid, proto);
		grid.finish();
		// equal sheets filling the face, 10 mm apart
		const double gapBetween = 2 * kSheetClearance;
		proto.length = g.slope_length / rows - gapBetween;
		proto.width = (g.z_max - g.z_min) / columns - gapBetween;
		if (!(proto.length > 0 && proto.width > 0))
			throw InputError(gridNode->where() + ": rows = " + std::to_string(rows) + ", columns = " + std::to_string(columns) +
			                 " in " + grid.context() + " leave no room for a sheet: fewer rows or columns");
		proto.mass = density * proto.length * proto.width;
		for (int face = 0; face < 2; ++face)
		{
			if ((faces == "windward" && face == 1) || (faces == "leeward" && face == 0)) continue;
			for (int r = 0; r < rows; ++r)
				for (int c = 0; c < columns; ++c)
				{
					SheetDef s = proto;
					s.face = face;
					s.s = (r + 0.5) * g.slope_length / rows;
					s.z = (c + 0.5) * (g.z_max - g.z_min) / columns - 0.5 * (g.z_max - g.z_min);
					places.byPrefix.emplace_back(prefix + "sheets[" + std::to_string(roof.sheets.size()) + "].", gridNode->where());
					roof.sheets.push_back(s);
				}
		}
	}
	for (const ConfigNode* n : t.tables("sheet"))
	{
		ConfigTable st(*n, t.context() + " [[sheet]] " + std::to_string(roof.sheets.size() + 1));
		SheetDef s;
		s.face = st.choice("face", "windward", {"windward", "leeward"}) == "windward" ? 0 : 1;
		s.length = st.number("length", s.length, 1e-3, 100, "m");
		s.width = st.number("width", s.width, 1e-3, 100, "m");
		s.s = st.number("s", 0.5 * s.length, -kInf, kInf, "m");
		s.z = st.number("z", 0.0, -kInf, kInf, "m");
		s.mass = st.number("mass", s.mass, 1e-6, 1e5, "kg");
		readFastening(st, s);
		if (st.has("capacities"))
		{
			s.capacities = st.numbers("capacities", 0, 0, 1e7, "N");
			for (double c : s.capacities)
				if (!(c > 0))
					throw InputError(n->member("capacities")->where() + ": capacities in " + st.context() +
					                 " is out of range: every capacity must be > 0 N");
		}
		else
			st.alsoKnown({"capacities"});
		st.finish();
		places.byPrefix.emplace_back(prefix + "sheets[" + std::to_string(roof.sheets.size()) + "].", n->where());
		roof.sheets.push_back(s);
	}
	t.finish();
}

}  // namespace

SceneConfig sceneConfigFrom(const ConfigNode& root)
{
	SceneConfig c;
	SceneDef& def = c.def;
	Places places;
	places.file = root.file;
	ConfigTable top(root, "top level");
	c.duration = top.number("duration", c.duration, 1e-6, 600, "s");
	def.dt = top.number("dt", 1e-3, 1e-6, kSceneMaxDt, "s");
	def.model = top.choice("model", "qs3d", forceModelNames());
	def.air_density = top.number("air_density", def.air_density, 1e-3, 100, "kg/m^3");
	if (const ConfigNode* n = top.table("wind"))
	{
		ConfigTable w(*n, "[wind]");
		readWind(w, def.wind);
	}
	else
	{
		ConfigNode empty;
		empty.file = root.file;
		ConfigTable w(empty, "[wind]");
		readWind(w, def.wind);
	}
	if (const ConfigNode* n = top.table("ground"))
	{
		ConfigTable g(*n, "[ground]");
		def.ground_friction = g.number("friction", def.ground_friction, 0, 1);
		def.ground_restitution = g.number("restitution", def.ground_restitution, 0, 1);
		g.finish();
	}
	if (const ConfigNode* n = top.table("output"))
	{
		ConfigTable o(*n, "[output]");
		c.outputs.trajectories = o.boolean("trajectories", c.outputs.trajectories);
		c.outputs.picture = o.boolean("picture", c.outputs.picture);
		c.outputs.record_interval = o.number("record_interval", c.outputs.record_interval, def.dt, 600, "s");
		o.finish();
	}
	else if (c.outputs.record_interval < def.dt)
		c.outputs.record_interval = def.dt;
	def.record_every = std::max(1L, long(std::lround(c.outputs.record_interval / def.dt)));
	int k = 0;
	for (const ConfigNode* n : top.tables("building"))
	{
		ConfigTable b(*n, "[[building]] " + std::to_string(++k));
		places.byPrefix.emplace_back("buildings[" + std::to_string(k - 1) + "].", n->where());
		def.buildings.push_back(readBuilding(b));
	}
	k = 0;
	bool anyModel = false;
	std::vector<std::string> models;
	for (const ConfigNode* n : top.tables("plate"))
	{
		ConfigTable p(*n, "[[plate]] " + std::to_string(++k));
		places.byPrefix.emplace_back("plates[" + std::to_string(k - 1) + "]", n->where());
		std::string model;
		def.plates.push_back(readPlate(p, def.model, model));
		anyModel = anyModel || !model.empty();
		models.push_back(model);
	}
	if (anyModel) def.plate_models = models;
	k = 0;
	for (const ConfigNode* n : top.tables("roof"))
	{
		ConfigTable r(*n, "[[roof]] " + std::to_string(++k));
		const std::string prefix = "roofs[" + std::to_string(k - 1) + "].";
		places.byPrefix.emplace_back(prefix, n->where());
		RoofDef roof;
		readRoof(r, roof, def, places, prefix);
		def.roofs.push_back(roof);
	}
	top.finish();
	try
	{
		validate(def);
	}
	catch (const InputError& e)
	{
		throw InputError(places.placeOf(e.what()) + ": " + e.what());
	}
	return c;
}

SceneConfig readSceneConfig(const std::string& path)
{
	return sceneConfigFrom(config::readConfigFile(path));
}

}  // namespace wb
