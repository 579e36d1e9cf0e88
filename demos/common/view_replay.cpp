#include "view_replay.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "cli.h"
#include "json.h"
#include "trajectory_csv.h"
#include "windborne/errors.h"

namespace wb {

namespace {

bool isDirectory(const std::string& path)
{
	struct stat st;
	return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string readText(const std::string& path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in) throw InputError("'" + path + "' cannot be read");
	std::ostringstream s;
	s << in.rdbuf();
	return s.str();
}

void checkGeometry(const PlateGeometry& g, const std::string& where)
{
	requirePositive((where + " length").c_str(), g.length, "m");
	requirePositive((where + " width").c_str(), g.width, "m");
	requirePositive((where + " thickness").c_str(), g.thickness, "m");
}

btVector3 vec3(const Json& j, const std::string& where)
{
	if (!j.isArray() || j.size() != 3) throw InputError(where + " must be an array of 3 numbers");
	return btVector3(j[0].asNumber(), j[1].asNumber(), j[2].asNumber());
}

void spanTimes(Replay& r)
{
	r.t_begin = r.bodies.front().rows.front().t;
	r.t_end = r.bodies.front().rows.back().t;
	for (const ReplayBody& b : r.bodies)
	{
		r.t_begin = std::min(r.t_begin, b.rows.front().t);
		r.t_end = std::max(r.t_end, b.rows.back().t);
	}
}

// the first impacts of a scene's plates (plate,t,x,y,z,speed,kinetic_energy,momentum,hit); the
// plates are the first `plates` bodies
void readImpacts(Replay& r, std::size_t plates, const std::string& path)
{
	std::istringstream in(readText(path));
	std::string line;
	std::getline(in, line);
	for (int n = 2; std::getline(in, line); ++n)
	{
		std::istringstream f(line);
		std::string cell[5];
		for (std::string& c : cell) std::getline(f, c, ',');
		long i = -1;
		double v[4];
		bool ok = readFiniteNumber(cell[0], v[0]) && v[0] == std::floor(v[0]) && v[0] >= 0 && v[0] < double(plates);
		if (ok) i = long(v[0]);
		for (int k = 0; k < 4 && ok; ++k) ok = readFiniteNumber(cell[k + 1], v[k]);
		if (!ok)
			throw InputError(path + ", line " + std::to_string(n) + ": '" + line +
			                 "' is not an impact row (plate index of scene.json, t, x, y, z, ...)");
		ReplayBody& b = r.bodies[std::size_t(i)];
		b.impact = true;
		b.t_impact = v[0];
		b.x_impact = btVector3(v[1], v[2], v[3]);
	}
}

Replay loadSceneFolder(const std::string& dir)
{
	const std::string descPath = dir + "/scene.json";
	struct stat st;
	if (::stat(descPath.c_str(), &st) != 0)
		throw InputError("'" + dir + "' is a folder without scene.json: must be a wb_scene output folder or a trajectory CSV");
	try
	{
		const Json d = parseJson(readText(descPath));
		Replay r;
		r.source = dir;
		for (const Json& b : d["buildings"].elements())
		{
			BuildingDef def;
			def.center_W = vec3(b["center"], descPath + ": buildings[].center");
			def.size = vec3(b["size"], descPath + ": buildings[].size");
			for (int k = 0; k < 3; ++k) requirePositive((descPath + ": buildings[].size").c_str(), def.size[k], "m");
			r.buildings.push_back(def);
		}
		// the plates, then the roof sheets (a scene with roofs)
		std::size_t plates = 0;
		for (const char* kind : {"plates", "sheets"})
		{
			if (!d.has(kind)) continue;
			const std::string single = std::string(kind) == "plates" ? "plate " : "sheet ";
			int k = 0;
			for (const Json& p : d[kind].elements())
			{
				ReplayBody body;
				body.name = single + std::to_string(k);
				body.geometry.length = p["length"].asNumber();
				body.geometry.width = p["width"].asNumber();
				body.geometry.thickness = p["thickness"].asNumber();
				checkGeometry(body.geometry, descPath + ": " + kind + "[" + std::to_string(k++) + "]");
				const std::string file = dir + "/" + p["trajectory"].asString();
				body.rows = readTrajectoryCsv(file);
				if (body.rows.empty()) throw InputError(file + " has no rows: must hold at least one");
				body.colour = replayColour(int(r.bodies.size()));
				r.bodies.push_back(std::move(body));
			}
			if (single == "plate ") plates = r.bodies.size();
		}
		if (r.bodies.empty()) throw InputError(descPath + " lists no plates or sheets: must list at least one");
		const std::string impacts = dir + "/scene_impacts.csv";
		if (::stat(impacts.c_str(), &st) == 0) readImpacts(r, plates, impacts);
		spanTimes(r);
		return r;
	}
	catch (const InputError& e)
	{
		const std::string what = e.what();
		if (what.find(dir) != std::string::npos) throw;
		throw InputError(descPath + ": " + what);
	}
}

}  // namespace

btVector3 replayColour(int i)
{
	static const btVector3 palette[] = {
		{0.85, 0.10, 0.10}, {0.10, 0.35, 0.85}, {0.05, 0.60, 0.20}, {0.90, 0.50, 0.00}, {0.55, 0.15, 0.70},
		{0.00, 0.65, 0.70}, {0.80, 0.20, 0.55}, {0.45, 0.45, 0.00}, {0.30, 0.20, 0.10}, {0.95, 0.75, 0.00},
		{0.20, 0.80, 0.55}, {0.40, 0.55, 1.00},
	};
	return palette[((i % 12) + 12) % 12];
}

std::size_t rowAt(const ReplayBody& body, double t)
{
	const auto it = std::upper_bound(body.rows.begin(), body.rows.end(), t,
	                                 [](double v, const FlightRow& r) { return v < r.t; });
	return it == body.rows.begin() ? 0 : std::size_t(it - body.rows.begin()) - 1;
}

BodyPose poseAt(const ReplayBody& body, double t)
{
	const std::size_t i = rowAt(body, t);
	const FlightRow& a = body.rows[i];
	BodyPose p;
	if (t <= a.t || i + 1 >= body.rows.size())
	{
		p.x_WP = a.x_WP;
		p.q_WP = a.q_WP;
		return p;
	}
	const FlightRow& b = body.rows[i + 1];
	const double s = (t - a.t) / (b.t - a.t);
	p.x_WP = a.x_WP.lerp(b.x_WP, s);
	p.q_WP = a.q_WP.slerp(b.q_WP, s).normalized();
	return p;
}

Replay loadReplay(const std::string& path, const PlateGeometry& plate)
{
	if (isDirectory(path)) return loadSceneFolder(path);
	checkGeometry(plate, "--plate");
	Replay r;
	r.source = path;
	ReplayBody body;
	const std::size_t slash = path.find_last_of('/');
	body.name = slash == std::string::npos ? path : path.substr(slash + 1);
	body.geometry = plate;
	body.rows = readTrajectoryCsv(path);
	if (body.rows.empty()) throw InputError(path + " has no rows: must hold at least one");
	body.colour = replayColour(0);
	r.bodies.push_back(std::move(body));
	spanTimes(r);
	return r;
}

}  // namespace wb
