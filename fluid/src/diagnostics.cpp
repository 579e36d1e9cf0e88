// windborne fluid: diagnostics, sampling and VTK output.
#include "windborne/fluid/io.h"
#include "windborne/fluid/solver.h"

#include "solver_impl.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace wb::fluid {

namespace {

// sums one value per (j, k) row in a fixed order (results do not depend on the thread count)
template <class RowFn>
double orderedSum(const Grid& g, bool par, RowFn rowFn)
{
	const int ny = g.ny, nz = g.nz;
	std::vector<double> rows(std::size_t(ny) * nz, 0.0);
#pragma omp parallel for collapse(2) schedule(static) if (par)
	for (int k = 0; k < nz; ++k)
		for (int j = 0; j < ny; ++j)
			rows[std::size_t(k) * ny + j] = rowFn(j, k);
	double s = 0.0;
	for (double r : rows)
		s += r;
	return s;
}

}  // namespace

double Solver::maxDivergence() const
{
	const Grid& g = m_grid;
	const std::ptrdiff_t sy = g.sy, sz = g.sz;
	const double idx = 1.0 / g.dx, idy = 1.0 / g.dy, idz = 1.0 / g.dz;
	const bool threeD = g.dim == 3;
	double m = 0.0;
#pragma omp parallel for collapse(2) schedule(static) reduction(max : m) if (m_impl->parallel)
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				const std::ptrdiff_t c = g.idx(i, j, k);
				const double* U = m_u.data();
				const double* V = m_v.data();
				const double* W = m_w.data();
				double d = (U[c + 1] - U[c]) * idx + (V[c + sy] - V[c]) * idy;
				if (threeD)
					d += (W[c + sz] - W[c]) * idz;
				m = std::max(m, std::fabs(d));
			}
	return m;
}

double Solver::kineticEnergy() const
{
	const Grid& g = m_grid;
	const std::ptrdiff_t sy = g.sy, sz = g.sz;
	const bool threeD = g.dim == 3;
	const double* U = m_u.data();
	const double* V = m_v.data();
	const double* W = m_w.data();
	const double s = orderedSum(g, m_impl->parallel, [&](int j, int k) {
		double r = 0.0;
		for (int i = 0; i < g.nx; ++i)
		{
			const std::ptrdiff_t c = g.idx(i, j, k);
			double e = U[c] * U[c] + U[c + 1] * U[c + 1] + V[c] * V[c] + V[c + sy] * V[c + sy];
			if (threeD)
				e += W[c] * W[c] + W[c + sz] * W[c + sz];
			r += 0.25 * e;
		}
		return r;
	});
	return s / double(g.cells());
}

double Solver::dissipation() const
{
	const Grid& g = m_grid;
	const std::ptrdiff_t sy = g.sy, sz = g.sz;
	const bool threeD = g.dim == 3;
	const double idx = 1.0 / g.dx, idy = 1.0 / g.dy, idz = 1.0 / g.dz;
	const double* F[3] = {m_u.data(), m_v.data(), m_w.data()};
	const double s = orderedSum(g, m_impl->parallel, [&](int j, int k) {
		double r = 0.0;
		for (int i = 0; i < g.nx; ++i)
		{
			const std::ptrdiff_t c = g.idx(i, j, k);
			for (int a = 0; a < (threeD ? 3 : 2); ++a)
			{
				const double* q = F[a];
				// derivative along the component's own axis at the cell centre, the others at edges
				const double gx = a == 0 ? (q[c + 1] - q[c]) * idx : (q[c] - q[c - 1]) * idx;
				const double gy = a == 1 ? (q[c + sy] - q[c]) * idy : (q[c] - q[c - sy]) * idy;
				r += gx * gx + gy * gy;
				if (threeD)
				{
					const double gzv = a == 2 ? (q[c + sz] - q[c]) * idz : (q[c] - q[c - sz]) * idz;
					r += gzv * gzv;
				}
			}
		}
		return r;
	});
	return m_def.nu * s / double(g.cells());
}

double Solver::maxSpeed() const
{
	const Grid& g = m_grid;
	double m = 0.0;
	const Field* F[3] = {&m_u, &m_v, &m_w};
	for (int a = 0; a < g.dim; ++a)
	{
		const double* q = F[a]->data();
#pragma omp parallel for collapse(2) schedule(static) reduction(max : m) if (m_impl->parallel)
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i < g.nx; ++i)
					m = std::max(m, std::fabs(q[g.idx(i, j, k)]));
	}
	return m;
}

void Solver::cellVelocity(std::vector<double>& uc, std::vector<double>& vc, std::vector<double>& wc) const
{
	const Grid& g = m_grid;
	const std::size_t n = g.cells();
	uc.assign(n, 0.0);
	vc.assign(n, 0.0);
	wc.assign(n, 0.0);
#pragma omp parallel for collapse(2) schedule(static) if (m_impl->parallel)
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				const std::size_t q = std::size_t(i) + std::size_t(g.nx) * (std::size_t(j) + std::size_t(g.ny) * k);
				uc[q] = 0.5 * (m_u(i, j, k) + m_u(i + 1, j, k));
				vc[q] = 0.5 * (m_v(i, j, k) + m_v(i, j + 1, k));
				wc[q] = g.dim == 3 ? 0.5 * (m_w(i, j, k) + m_w(i, j, k + 1)) : 0.0;
			}
}

void Solver::cellVorticity(std::vector<double>& ox, std::vector<double>& oy, std::vector<double>& oz) const
{
	const Grid& g = m_grid;
	const std::size_t n = g.cells();
	ox.assign(n, 0.0);
	oy.assign(n, 0.0);
	oz.assign(n, 0.0);
	const double idx = 1.0 / g.dx, idy = 1.0 / g.dy, idz = 1.0 / g.dz;
	const Field& U = m_u;
	const Field& V = m_v;
	const Field& W = m_w;
	// edge vorticities averaged to the cell centre
	auto wz = [&](int i, int j, int k) { return (V(i, j, k) - V(i - 1, j, k)) * idx - (U(i, j, k) - U(i, j - 1, k)) * idy; };
	auto wx = [&](int i, int j, int k) { return (W(i, j, k) - W(i, j - 1, k)) * idy - (V(i, j, k) - V(i, j, k - 1)) * idz; };
	auto wy = [&](int i, int j, int k) { return (U(i, j, k) - U(i, j, k - 1)) * idz - (W(i, j, k) - W(i - 1, j, k)) * idx; };
#pragma omp parallel for collapse(2) schedule(static) if (m_impl->parallel)
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				const std::size_t q = std::size_t(i) + std::size_t(g.nx) * (std::size_t(j) + std::size_t(g.ny) * k);
				oz[q] = 0.25 * (wz(i, j, k) + wz(i + 1, j, k) + wz(i, j + 1, k) + wz(i + 1, j + 1, k));
				if (g.dim == 3)
				{
					ox[q] = 0.25 * (wx(i, j, k) + wx(i, j + 1, k) + wx(i, j, k + 1) + wx(i, j + 1, k + 1));
					oy[q] = 0.25 * (wy(i, j, k) + wy(i + 1, j, k) + wy(i, j, k + 1) + wy(i + 1, j, k + 1));
				}
			}
}

// --- sampling ------------------------------------------------------------------------------------

namespace {

// trilinear (bilinear in 2D) interpolation on the lattice of one component; off = lattice offset
// in cells (0 for the component's own axis, 0.5 otherwise)
inline double interp(const Grid& g, const Field& f, double x, double y, double z, double ox, double oy, double oz)
{
	const double fx = (x - g.origin_F.x()) / g.dx - ox;
	const double fy = (y - g.origin_F.y()) / g.dy - oy;
	int i = int(std::floor(fx)), j = int(std::floor(fy));
	const int G = Grid::kGhost;
	i = std::min(std::max(i, -G), g.nx + G - 2);
	j = std::min(std::max(j, -G), g.ny + G - 2);
	const double tx = fx - i, ty = fy - j;
	if (g.dim == 2)
		return (1 - ty) * ((1 - tx) * f(i, j, 0) + tx * f(i + 1, j, 0)) + ty * ((1 - tx) * f(i, j + 1, 0) + tx * f(i + 1, j + 1, 0));
	const double fz = (z - g.origin_F.z()) / g.dz - oz;
	int k = int(std::floor(fz));
	k = std::min(std::max(k, -G), g.nz + G - 2);
	const double tz = fz - k;
	auto plane = [&](int kk) {
		return (1 - ty) * ((1 - tx) * f(i, j, kk) + tx * f(i + 1, j, kk)) + ty * ((1 - tx) * f(i, j + 1, kk) + tx * f(i + 1, j + 1, kk));
	};
	return (1 - tz) * plane(k) + tz * plane(k + 1);
}

void requireInside(const Grid& g, double x, double y, double z, std::size_t q, const char* frame)
{
	const double ex = 1e-9 * g.dx, ey = 1e-9 * g.dy, ez = 1e-9 * g.dz;
	const bool in = x >= g.origin_F.x() - ex && x <= g.origin_F.x() + g.lx + ex && y >= g.origin_F.y() - ey
		&& y <= g.origin_F.y() + g.ly + ey && (g.dim == 2 || (z >= g.origin_F.z() - ez && z <= g.origin_F.z() + g.lz + ez));
	if (!in)
	{
		std::ostringstream os;
		os << "sample point " << q << " = (" << x << ", " << y << ", " << z << ") m (" << frame
		   << ") is outside the fluid box: must lie in [" << g.origin_F.x() << ", " << g.origin_F.x() + g.lx << "] x ["
		   << g.origin_F.y() << ", " << g.origin_F.y() + g.ly << "] x [" << g.origin_F.z() << ", " << g.origin_F.z() + g.lz
		   << "] m in frame coordinates";
		throw InputError(os.str());
	}
}

}  // namespace

void Solver::sampleVelocityRelative(const double* xyz, double* uvw, std::size_t n) const
{
	const Grid& g = m_grid;
	for (std::size_t q = 0; q < n; ++q)
	{
		const double x = xyz[3 * q], y = xyz[3 * q + 1], z = xyz[3 * q + 2];
		requireInside(g, x, y, z, q, "frame");
		uvw[3 * q] = interp(g, m_u, x, y, z, 0.0, 0.5, 0.5);
		uvw[3 * q + 1] = interp(g, m_v, x, y, z, 0.5, 0.0, 0.5);
		uvw[3 * q + 2] = g.dim == 3 ? interp(g, m_w, x, y, z, 0.5, 0.5, 0.0) : 0.0;
	}
}

void Solver::sampleVelocity(const double* xyz_W, double* uvw_W, std::size_t n) const
{
	sampleVelocity(xyz_W, 3, uvw_W, 3, n);
}

void Solver::sampleVelocity(const double* xyz_W, std::size_t si, double* uvw_W, std::size_t so, std::size_t n) const
{
	if (si < 3 || so < 3)
		throw InputError("sampleVelocity strides = (" + std::to_string(si) + ", " + std::to_string(so)
			+ ") are out of range: must be >= 3 doubles");
	const Grid& g = m_grid;
	const Vec3 V = frameVelocity_W();
	for (std::size_t q = 0; q < n; ++q)
	{
		const double* p = xyz_W + si * q;
		double* o = uvw_W + so * q;
		const double x = p[0] - m_framePos_W.x(), y = p[1] - m_framePos_W.y(), z = p[2] - m_framePos_W.z();
		requireInside(g, x, y, z, q, "world point minus frame position");
		o[0] = interp(g, m_u, x, y, z, 0.0, 0.5, 0.5) + V.x();
		o[1] = interp(g, m_v, x, y, z, 0.5, 0.0, 0.5) + V.y();
		o[2] = (g.dim == 3 ? interp(g, m_w, x, y, z, 0.5, 0.5, 0.0) : 0.0) + V.z();
	}
}

void Solver::samplePressure(const double* xyz_W, double* p, std::size_t n) const
{
	const Grid& g = m_grid;
	for (std::size_t q = 0; q < n; ++q)
	{
		const double x = xyz_W[3 * q] - m_framePos_W.x(), y = xyz_W[3 * q + 1] - m_framePos_W.y(),
			z = xyz_W[3 * q + 2] - m_framePos_W.z();
		requireInside(g, x, y, z, q, "world point minus frame position");
		p[q] = interp(g, m_p, x, y, z, 0.5, 0.5, 0.5);
	}
}

// --- VTK -----------------------------------------------------------------------------------------

namespace {

void putBE(std::string& s, double x)
{
	std::uint64_t b;
	std::memcpy(&b, &x, 8);
	char c[8];
	for (int q = 0; q < 8; ++q)
		c[q] = char((b >> (56 - 8 * q)) & 0xff);
	s.append(c, 8);
}

void putValue(std::string& s, double x, bool binary)
{
	if (binary)
		putBE(s, x);
	else
	{
		char buf[32];
		std::snprintf(buf, sizeof buf, "%.9g\n", x);
		s += buf;
	}
}

}  // namespace

void Solver::writeVtk(const std::string& path, bool binary) const
{
	const Grid& g = m_grid;
	std::vector<double> uc, vc, wc, ox, oy, oz;
	cellVelocity(uc, vc, wc);
	cellVorticity(ox, oy, oz);
	const std::size_t n = g.cells();
	std::ostringstream h;
	h.precision(17);
	h << "# vtk DataFile Version 3.0\nwindborne fluid t = " << m_time << " s step " << m_step << "\n"
	  << (binary ? "BINARY" : "ASCII") << "\nDATASET STRUCTURED_POINTS\nDIMENSIONS " << g.nx << " " << g.ny << " "
	  << g.nz << "\nORIGIN " << g.xc(0) + m_framePos_W.x() << " " << g.yc(0) + m_framePos_W.y() << " "
	  << g.zc(0) + m_framePos_W.z() << "\nSPACING " << g.dx << " " << g.dy << " " << g.dz << "\nPOINT_DATA " << n
	  << "\nVECTORS velocity double\n";
	std::string s = h.str();
	s.reserve(s.size() + n * 7 * (binary ? 8 : 18) + 256);
	for (std::size_t q = 0; q < n; ++q)
	{
		putValue(s, uc[q], binary);
		putValue(s, vc[q], binary);
		putValue(s, wc[q], binary);
	}
	s += "\nSCALARS pressure double 1\nLOOKUP_TABLE default\n";
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
				putValue(s, m_p(i, j, k), binary);
	s += "\nVECTORS vorticity double\n";
	for (std::size_t q = 0; q < n; ++q)
	{
		putValue(s, ox[q], binary);
		putValue(s, oy[q], binary);
		putValue(s, oz[q], binary);
	}
	s += "\n";
	writeFileAtomically(path, s);
}

}  // namespace wb::fluid
