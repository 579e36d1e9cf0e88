#include "paraview_output.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <sys/stat.h>

#include "atomic_file.h"
#include "windborne/errors.h"
#include "windborne/fluid/body_surface.h"
#include "windborne/fluid/vtk.h"

namespace wb {

namespace {

// shortest round-trip text of a double
std::string num(double v)
{
	char buf[32];
	std::snprintf(buf, sizeof buf, "%.17g", v);
	return buf;
}

Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

// one Float64 DataArray of 3 components per row: `field` picks the vector of a row
template <class F>
void vectorArray(std::ostringstream& s, const char* name, const std::vector<RecordedBody>& bodies, F field)
{
	s << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
	for (const RecordedBody& b : bodies)
		for (const FlightRow& r : *b.rows)
		{
			const btVector3 v = field(r);
			s << "          " << num(v.x()) << ' ' << num(v.y()) << ' ' << num(v.z()) << '\n';
		}
	s << "        </DataArray>\n";
}

fluid::BodySurfaceData surfaceOf(int id, const RecordedBody& b, const FlightRow& r)
{
	fluid::BodySurfaceData d;
	d.id = id;
	d.shape.kind = b.sphere ? fluid::ShapeKind::Sphere : fluid::ShapeKind::Box;
	d.shape.size = Eigen::Vector3d(b.geometry.length, b.geometry.thickness, b.geometry.width);
	d.shape.radius = 0.5 * b.geometry.length;
	d.state.p_GB = eig(r.x_WP);
	d.state.R_WB = fluid::rotationFromQuaternion(r.q_WP.w(), r.q_WP.x(), r.q_WP.y(), r.q_WP.z());
	d.state.v_WB = eig(r.v_WP);
	d.state.w_WB = eig(r.w_WP);
	auto arr = [](const char* name, const btVector3& v) {
		return fluid::BodyArray{name, {v.x(), v.y(), v.z()}};
	};
	d.cellData = {arr("centroid_velocity", r.v_WP), arr("angular_velocity", r.w_WP), arr("force", r.F_W),
	              arr("moment", r.M_W)};
	return d;
}

// the last row of `rows` whose time is <= t (the first if none)
const FlightRow& rowNotAfter(const std::vector<FlightRow>& rows, double t)
{
	const auto it = std::upper_bound(rows.begin(), rows.end(), t, [](double v, const FlightRow& r) { return v < r.t; });
	return it == rows.begin() ? rows.front() : *(it - 1);
}

}  // namespace

void checkParaViewFolder(const std::string& dir)
{
	struct stat st;
	if (::stat(dir.c_str(), &st) == 0)
	{
		if (!S_ISDIR(st.st_mode)) throw InputError("--pvd = '" + dir + "' is a file: must be a folder");
		return;
	}
	const std::size_t slash = dir.find_last_of('/');
	const std::string parent = slash == std::string::npos ? "." : (slash == 0 ? "/" : dir.substr(0, slash));
	if (::stat(parent.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
		throw InputError("--pvd = '" + dir + "' cannot be created: its parent folder '" + parent + "' does not exist");
}

std::string trajectoriesVtp(const std::vector<RecordedBody>& bodies)
{
	std::size_t points = 0;
	for (const RecordedBody& b : bodies) points += b.rows->size();
	std::ostringstream s;
	s << "<?xml version=\"1.0\"?>\n"
	  << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
	  << "  <PolyData>\n"
	  << "    <Piece NumberOfPoints=\"" << points << "\" NumberOfVerts=\"0\" NumberOfLines=\"" << bodies.size()
	  << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
	  << "      <PointData Vectors=\"velocity\" Scalars=\"time\">\n"
	  << "        <DataArray type=\"Float64\" Name=\"time\" format=\"ascii\">\n";
	for (const RecordedBody& b : bodies)
		for (const FlightRow& r : *b.rows) s << "          " << num(r.t) << '\n';
	s << "        </DataArray>\n";
	vectorArray(s, "velocity", bodies, [](const FlightRow& r) { return r.v_WP; });
	vectorArray(s, "angular_velocity", bodies, [](const FlightRow& r) { return r.w_WP; });
	vectorArray(s, "force", bodies, [](const FlightRow& r) { return r.F_W; });
	vectorArray(s, "moment", bodies, [](const FlightRow& r) { return r.M_W; });
	s << "      </PointData>\n"
	  << "      <CellData Scalars=\"body_id\">\n"
	  << "        <DataArray type=\"Int32\" Name=\"body_id\" format=\"ascii\">\n";
	for (std::size_t i = 0; i < bodies.size(); ++i) s << "          " << i << '\n';
	s << "        </DataArray>\n"
	  << "      </CellData>\n"
	  << "      <Points>\n";
	vectorArray(s, "position", bodies, [](const FlightRow& r) { return r.x_WP; });
	s << "      </Points>\n"
	  << "      <Lines>\n"
	  << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
	for (std::size_t k = 0; k < points; ++k) s << "          " << k << '\n';
	s << "        </DataArray>\n"
	  << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
	std::size_t end = 0;
	for (const RecordedBody& b : bodies) s << "          " << (end += b.rows->size()) << '\n';
	s << "        </DataArray>\n"
	  << "      </Lines>\n"
	  << "    </Piece>\n"
	  << "  </PolyData>\n"
	  << "</VTKFile>\n";
	return s.str();
}

long writeParaViewFlights(const std::string& dir, const std::vector<RecordedBody>& bodies, double every)
{
	if (bodies.empty()) throw InputError("--pvd: no body to write");
	for (const RecordedBody& b : bodies)
		if (!b.rows || b.rows->empty()) throw InputError("--pvd: a body without recorded rows");
	if (!(every >= 0) || !std::isfinite(every))
		throw InputError("--pvd-every = " + num(every) + " s is out of range: must be >= 0 s");
	const std::string text = trajectoriesVtp(bodies);
	checkParaViewFolder(dir);
	struct stat st;
	if (::stat(dir.c_str(), &st) != 0 && ::mkdir(dir.c_str(), 0777) != 0)
		throw InputError("--pvd = '" + dir + "' cannot be created: its parent folder must exist and be writable");
	// the times of the body files: the first body's rows, `every` apart, and its last row
	const std::vector<FlightRow>& lead = *bodies.front().rows;
	std::vector<double> times;
	for (const FlightRow& r : lead)
		if (times.empty() || r.t >= times.back() + every * (1 - 1e-9)) times.push_back(r.t);
	if (times.back() != lead.back().t) times.push_back(lead.back().t);
	fluid::PvdSeries series(dir + "/bodies.pvd");
	fluid::SurfacePlacement place;
	for (std::size_t k = 0; k < times.size(); ++k)
	{
		std::vector<fluid::BodySurfaceData> surfaces;
		for (std::size_t i = 0; i < bodies.size(); ++i)
			surfaces.push_back(surfaceOf(int(i), bodies[i], rowNotAfter(*bodies[i].rows, times[k])));
		const std::string name = fluid::numberedFileName("bodies", std::int64_t(k), "vtp");
		fluid::writeBodiesVtp(dir + "/" + name, surfaces, place, times[k]);
		series.add(times[k], name);
	}
	writeFileAtomically(dir + "/trajectories.vtp", text);
	return long(times.size());
}

}  // namespace wb
