// windborne fluid: VTK XML writers of the flow (.vti) and the body surfaces (.vtp) (see vtk.h).
#include "windborne/fluid/vtk.h"

#include "vtk_detail.h"

#include "windborne/fluid/errors.h"
#include "windborne/fluid/ibm.h"
#include "windborne/fluid/io.h"
#include "windborne/fluid/solver.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

namespace wb::fluid {

using detail::escapeXml;
using detail::kXmlHead;
using detail::num;

namespace {

// --- little-endian raw bytes ------------------------------------------------------------------

char* grow(std::string& s, std::size_t bytes)
{
	const std::size_t at = s.size();
	s.resize(at + bytes);
	return &s[at];
}

void storeLE(char* at, std::uint64_t bits, int bytes)
{
	for (int q = 0; q < bytes; ++q)
		at[q] = char((bits >> (8 * q)) & 0xffu);
}

void storeF64(char* at, double x)
{
	std::uint64_t bits;
	std::memcpy(&bits, &x, 8);
	storeLE(at, bits, 8);
}

// --- appended arrays --------------------------------------------------------------------------

// one DataArray of the appended block: type, shape and a function that appends exactly
// tuples * components * size bytes
struct Appended
{
	std::string name;
	const char* type;  // "Float64", "Int32", "Int64"
	int size;          // bytes per value
	int components;
	std::size_t tuples;
	std::function<void(std::string&)> emit;
	std::uint64_t bytes() const { return std::uint64_t(tuples) * components * size; }
};

// the DataArray tags of arrays (in order) with their offsets into the appended block, starting at
// offset; returns the offset after the last one
std::uint64_t dataArrayTags(std::string& xml, const std::vector<Appended>& arrays, std::uint64_t offset,
	const std::string& indent)
{
	for (const Appended& a : arrays)
	{
		xml += indent + "<DataArray type=\"" + a.type + "\"";
		if (!a.name.empty())
			xml += " Name=\"" + escapeXml(a.name) + "\"";
		xml += " NumberOfComponents=\"" + std::to_string(a.components) + "\" format=\"appended\" offset=\"" +
		       std::to_string(offset) + "\"/>\n";
		offset += 8 + a.bytes();
	}
	return offset;
}

void appendedBlock(std::string& out, const std::vector<const std::vector<Appended>*>& groups)
{
	out += "  <AppendedData encoding=\"raw\">\n   _";
	for (const auto* g : groups)
		for (const Appended& a : *g)
		{
			storeLE(grow(out, 8), a.bytes(), 8);
			const std::size_t before = out.size();
			a.emit(out);
			if (out.size() - before != a.bytes())
				throw SolverError("VTK array '" + a.name + "': internal size mismatch");
		}
	out += "\n  </AppendedData>\n</VTKFile>\n";
}

// interleaved Float64 tuples from component vectors, plus a constant per component
Appended float64Array(const std::string& name, std::vector<const std::vector<double>*> comps,
	std::vector<double> add = {})
{
	add.resize(comps.size(), 0.0);
	const std::size_t n = comps.front()->size();
	Appended a{name, "Float64", 8, int(comps.size()), n, nullptr};
	a.emit = [comps, add, n](std::string& out)
	{
		char* at = grow(out, n * comps.size() * 8);
		for (std::size_t q = 0; q < n; ++q)
			for (std::size_t c = 0; c < comps.size(); ++c, at += 8)
				storeF64(at, (*comps[c])[q] + add[c]);
	};
	return a;
}

std::string fieldArray(const std::string& name, const char* type, const std::vector<double>& values)
{
	std::string s = "      <DataArray type=\"" + std::string(type) + "\" Name=\"" + name + "\" NumberOfComponents=\"" +
	                std::to_string(values.size()) + "\" NumberOfTuples=\"1\" format=\"ascii\">";
	for (std::size_t c = 0; c < values.size(); ++c)
		s += (c ? " " : "") + (std::string(type) == "Int64" ? std::to_string(std::int64_t(values[c])) : num(values[c]));
	return s + "</DataArray>\n";
}

void requireFiniteArray(const char* name, const std::vector<double>& v, const Grid& g)
{
	for (std::size_t q = 0; q < v.size(); ++q)
		if (!std::isfinite(v[q]))
		{
			const std::size_t i = q % std::size_t(g.nx), j = (q / std::size_t(g.nx)) % std::size_t(g.ny),
			                  k = q / (std::size_t(g.nx) * std::size_t(g.ny));
			throw SolverError(std::string("VTK output: ") + name + " is not finite at cell (" + std::to_string(i) + ", " +
			                  std::to_string(j) + ", " + std::to_string(k) + ")");
		}
}

}  // namespace

// --- ImageData ----------------------------------------------------------------------------------

void writeVti(const std::string& path, const Solver& solver, const VtiOptions& options)
{
	const Grid& g = solver.grid();
	const Vec3 X = solver.framePosition_W(), V = solver.frameVelocity_W();
	const double rho = solver.def().rho;
	const std::size_t n = g.cells();

	std::vector<double> uc, vc, wc, ox, oy, oz, pr(n), nut;
	solver.cellVelocity(uc, vc, wc);
	solver.cellVorticity(ox, oy, oz);
	bool withNuT = options.nu_t == NuTOutput::On;
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				const std::size_t q = std::size_t(i) + std::size_t(g.nx) * (std::size_t(j) + std::size_t(g.ny) * k);
				pr[q] = rho * solver.p()(i, j, k);
				if (options.nu_t == NuTOutput::Auto && solver.nuT()(i, j, k) != 0.0)
					withNuT = true;
			}
	if (withNuT)
	{
		nut.resize(n);
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i < g.nx; ++i)
					nut[std::size_t(i) + std::size_t(g.nx) * (std::size_t(j) + std::size_t(g.ny) * k)] = solver.nuT()(i, j, k);
	}
	requireFiniteArray("velocity_relative u", uc, g);
	requireFiniteArray("velocity_relative v", vc, g);
	requireFiniteArray("velocity_relative w", wc, g);
	requireFiniteArray("pressure", pr, g);
	requireFiniteArray("vorticity z", oz, g);
	if (withNuT)
		requireFiniteArray("nu_t", nut, g);

	std::vector<Appended> arrays;
	arrays.push_back(float64Array("velocity", {&uc, &vc, &wc}, {V.x(), V.y(), V.z()}));
	arrays.push_back(float64Array("velocity_relative", {&uc, &vc, &wc}));
	arrays.push_back(float64Array("pressure", {&pr}));
	arrays.push_back(float64Array("vorticity", {&ox, &oy, &oz}));
	if (withNuT)
		arrays.push_back(float64Array("nu_t", {&nut}));

	// geometry: points at the cell centres, or cells = solver cells (2D: the single z layer)
	const bool cells = options.location == VtkLocation::Cells;
	const int e = cells ? 0 : 1;
	const std::string extent = "0 " + std::to_string(g.nx - e) + " 0 " + std::to_string(g.ny - e) + " 0 " +
	                           std::to_string(g.nz - e);
	const double ox0 = X.x() + (cells ? g.xf(0) : g.xc(0));
	const double oy0 = X.y() + (cells ? g.yf(0) : g.yc(0));
	const double oz0 = X.z() + (cells ? g.zf(0) : g.zc(0));

	std::string xml = kXmlHead;
	xml += "<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
	xml += "  <ImageData WholeExtent=\"" + extent + "\" Origin=\"" + num(ox0) + " " + num(oy0) + " " + num(oz0) +
	       "\" Spacing=\"" + num(g.dx) + " " + num(g.dy) + " " + num(g.dz) + "\">\n";
	xml += "    <FieldData>\n";
	xml += fieldArray("TimeValue", "Float64", {solver.time()});
	xml += fieldArray("step", "Int64", {double(solver.stepCount())});
	xml += fieldArray("frame_position", "Float64", {X.x(), X.y(), X.z()});
	xml += fieldArray("frame_velocity", "Float64", {V.x(), V.y(), V.z()});
	xml += "    </FieldData>\n";
	xml += "    <Piece Extent=\"" + extent + "\">\n";
	const char* tag = cells ? "CellData" : "PointData";
	xml += std::string("      <") + tag + " Scalars=\"pressure\" Vectors=\"velocity\">\n";
	dataArrayTags(xml, arrays, 0, "        ");
	xml += std::string("      </") + tag + ">\n";
	xml += "    </Piece>\n  </ImageData>\n";

	std::uint64_t total = 0;
	for (const Appended& a : arrays)
		total += 8 + a.bytes();
	xml.reserve(xml.size() + total + 64);
	appendedBlock(xml, {&arrays});
	writeFileAtomically(path, xml);
}

// --- PolyData -----------------------------------------------------------------------------------

void writeBodiesVtp(const std::string& path, const std::vector<BodySurfaceData>& bodies, const SurfacePlacement& place,
	double time)
{
	if (!std::isfinite(time))
		throw InputError("writeBodiesVtp time = " + num(time) + " s is not finite");
	// every body carries the same arrays
	for (const BodySurfaceData& b : bodies)
	{
		const auto& ref = bodies.front().cellData;
		bool same = b.cellData.size() == ref.size();
		for (std::size_t a = 0; same && a < ref.size(); ++a)
			same = b.cellData[a].name == ref[a].name && b.cellData[a].values.size() == ref[a].values.size();
		if (!same)
			throw InputError("writeBodiesVtp '" + path + "': body " + std::to_string(b.id) +
			                 " has other cell-data arrays than body " + std::to_string(bodies.front().id) +
			                 " (every body must carry the same names and component counts)");
		for (const BodyArray& a : b.cellData)
		{
			if (a.values.empty() || a.values.size() > 9 || a.name.empty())
				throw InputError("writeBodiesVtp body " + std::to_string(b.id) + " array '" + a.name + "' has " +
				                 std::to_string(a.values.size()) + " components: must be 1..9, with a name");
			for (double x : a.values)
				if (!std::isfinite(x))
					throw InputError("writeBodiesVtp body " + std::to_string(b.id) + " array '" + a.name + "' is not finite");
			if (a.name == "body_id")
				throw InputError("writeBodiesVtp body " + std::to_string(b.id) + " array name 'body_id' is reserved");
		}
	}

	// the meshes, and per polygon the index of its body
	SurfaceMesh mesh;
	std::vector<std::size_t> owner;
	for (std::size_t b = 0; b < bodies.size(); ++b)
	{
		const SurfaceMesh m = bodySurface(bodies[b].shape, bodies[b].state, place);
		mesh.append(m);
		owner.insert(owner.end(), m.polygonCount(), b);
	}
	const std::size_t np = mesh.points_W.size(), nc = mesh.polygonCount();

	auto vec3Array = [](const std::string& name, const std::vector<Eigen::Vector3d>& v)
	{
		Appended a{name, "Float64", 8, 3, v.size(), nullptr};
		a.emit = [&v](std::string& out)
		{
			char* at = grow(out, v.size() * 24);
			for (const Eigen::Vector3d& x : v)
				for (int c = 0; c < 3; ++c, at += 8)
					storeF64(at, x[c]);
		};
		return a;
	};
	auto int64Array = [](const std::string& name, const std::vector<std::int64_t>& v)
	{
		Appended a{name, "Int64", 8, 1, v.size(), nullptr};
		a.emit = [&v](std::string& out)
		{
			char* at = grow(out, v.size() * 8);
			for (std::int64_t x : v)
			{
				storeLE(at, std::uint64_t(x), 8);
				at += 8;
			}
		};
		return a;
	};

	std::vector<Appended> pointData{vec3Array("velocity", mesh.velocity_W)};
	std::vector<Appended> cellData;
	{
		Appended id{"body_id", "Int32", 4, 1, nc, nullptr};
		id.emit = [&](std::string& out)
		{
			char* at = grow(out, nc * 4);
			for (std::size_t p = 0; p < nc; ++p, at += 4)
				storeLE(at, std::uint64_t(std::uint32_t(std::int32_t(bodies[owner[p]].id))), 4);
		};
		cellData.push_back(id);
	}
	if (!bodies.empty())
		for (std::size_t a = 0; a < bodies.front().cellData.size(); ++a)
		{
			const int comps = int(bodies.front().cellData[a].values.size());
			Appended arr{bodies.front().cellData[a].name, "Float64", 8, comps, nc, nullptr};
			arr.emit = [&, a, comps](std::string& out)
			{
				char* at = grow(out, nc * std::size_t(comps) * 8);
				for (std::size_t p = 0; p < nc; ++p)
					for (int c = 0; c < comps; ++c, at += 8)
						storeF64(at, bodies[owner[p]].cellData[a].values[std::size_t(c)]);
			};
			cellData.push_back(arr);
		}
	std::vector<Appended> points{vec3Array("", mesh.points_W)};
	std::vector<Appended> polys{int64Array("connectivity", mesh.connectivity), int64Array("offsets", mesh.offsets)};

	std::string xml = kXmlHead;
	xml += "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
	xml += "  <PolyData>\n    <FieldData>\n";
	xml += fieldArray("TimeValue", "Float64", {time});
	xml += "    </FieldData>\n";
	xml += "    <Piece NumberOfPoints=\"" + std::to_string(np) +
	       "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"" + std::to_string(nc) + "\">\n";
	std::uint64_t off = 0;
	xml += "      <PointData Vectors=\"velocity\">\n";
	off = dataArrayTags(xml, pointData, off, "        ");
	xml += "      </PointData>\n      <CellData Scalars=\"body_id\">\n";
	off = dataArrayTags(xml, cellData, off, "        ");
	xml += "      </CellData>\n      <Points>\n";
	off = dataArrayTags(xml, points, off, "        ");
	xml += "      </Points>\n      <Polys>\n";
	dataArrayTags(xml, polys, off, "        ");
	xml += "      </Polys>\n    </Piece>\n  </PolyData>\n";
	appendedBlock(xml, {&pointData, &cellData, &points, &polys});
	writeFileAtomically(path, xml);
}

std::vector<BodySurfaceData> immersedBodies(const ImmersedBoundary& ibm)
{
	std::vector<BodySurfaceData> out;
	for (int id : ibm.bodyIds())
	{
		BodySurfaceData b;
		b.id = id;
		b.shape = ibm.shape(id);
		b.state = ibm.state(id);
		const BodyLoads& l = ibm.loads(id);
		b.cellData = {{"force", {l.F_W.x(), l.F_W.y(), l.F_W.z()}},
		              {"moment", {l.M_W.x(), l.M_W.y(), l.M_W.z()}},
		              {"angular_velocity", {b.state.w_WB.x(), b.state.w_WB.y(), b.state.w_WB.z()}}};
		out.push_back(std::move(b));
	}
	return out;
}

}  // namespace wb::fluid
