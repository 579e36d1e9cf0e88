// windborne fluid: the uniform staggered (MAC) grid and its flat field storage.
//
// Layout (docs/fluid-design.md section 1):
// - nx * ny * nz cells of size dx * dy * dz; the box spans [origin, origin + (lx, ly, lz)] in the
//   FRAME coordinates (m). In 2D (dim = 2) nz = 1, w is identically zero and there are no ghost
//   layers in z.
// - Every field (u, v, w, p, nu_t, body forces) uses the SAME flat array shape and the same index
//   function idx(i, j, k) = (i + G) + (j + G) * sy + (k + Gz) * sz with G = 2 ghost layers
//   (Gz = G in 3D, 0 in 2D); x is fastest. Valid i: -G .. nx + G - 1 (same for j, k in 3D).
// - Locations (frame coordinates, m):
//     p, nu_t         at cell centres        (xc(i), yc(j), zc(k))
//     u(i, j, k)      on the WEST x-face     (xf(i), yc(j), zc(k))   i = 0 is the x-min boundary,
//                                                                     i = nx the x-max boundary
//     v(i, j, k)      on the SOUTH y-face    (xc(i), yf(j), zc(k))
//     w(i, j, k)      on the BOTTOM z-face   (xc(i), yc(j), zf(k))
//   with xf(i) = x0 + i dx and xc(i) = x0 + (i + 1/2) dx (same in y, z).
// - Divergence of cell (i,j,k): (u(i+1)-u(i))/dx + (v(j+1)-v(j))/dy + (w(k+1)-w(k))/dz.
#ifndef WINDBORNE_FLUID_GRID_H
#define WINDBORNE_FLUID_GRID_H

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace wb::fluid {

// a 3-vector (x, y, z) of the fluid side: positions (m), velocities (m/s), accelerations (m/s^2).
// Eigen does not initialise its vectors: every declaration gives a value (Vec3::Zero() for zero).
using Vec3 = Eigen::Vector3d;

// Definition of a grid (documented defaults; validated in one place, Grid's constructor).
struct GridDef
{
	int dim = 3;                 // 2 or 3
	int nx = 32, ny = 32, nz = 32;  // cells per direction, each >= 2 (nz is forced to 1 when dim = 2)
	double lx = 1.0, ly = 1.0, lz = 1.0;  // box size (m), > 0; in 2D lz is the span used for
	                                      // volumes and forces per unit depth (default 1 m)
	Vec3 origin_F{0.0, 0.0, 0.0};   // lower corner of the box in frame coordinates (m)
	// grid stretching ratio per axis (x, y, z): only 1 (uniform spacing) is supported; anything
	// else is an InputError (the FFT Poisson solve needs uniform spacing)
	Vec3 stretch{1.0, 1.0, 1.0};
};

// Index arithmetic shared by every field. Cheap to copy.
class Grid
{
public:
	static constexpr int kGhost = 2;  // ghost layers in x, y (and z in 3D)

	Grid() = default;
	explicit Grid(const GridDef& def);  // throws InputError naming the bad parameter

	int dim = 3;
	int nx = 0, ny = 0, nz = 0;
	int gz = kGhost;             // ghost layers in z: kGhost in 3D, 0 in 2D
	double lx = 0, ly = 0, lz = 0;
	double dx = 0, dy = 0, dz = 0;  // cell size (m); in 2D dz = lz
	Vec3 origin_F = Vec3::Zero();
	std::ptrdiff_t sy = 0, sz = 0;  // strides of j and k (the stride of i is 1)
	std::size_t size = 0;           // number of doubles in one field, ghosts included

	// flat index of (i, j, k); i in [-kGhost, nx + kGhost), j likewise, k in [-gz, nz + gz)
	std::ptrdiff_t idx(int i, int j, int k) const
	{
		return (i + kGhost) + (j + kGhost) * sy + (k + gz) * sz;
	}
	std::size_t cells() const { return std::size_t(nx) * ny * nz; }
	double cellVolume() const { return dx * dy * dz; }

	// face (f) and centre (c) coordinates in the frame (m)
	double xf(int i) const { return origin_F.x() + i * dx; }
	double yf(int j) const { return origin_F.y() + j * dy; }
	double zf(int k) const { return origin_F.z() + k * dz; }
	double xc(int i) const { return origin_F.x() + (i + 0.5) * dx; }
	double yc(int j) const { return origin_F.y() + (j + 0.5) * dy; }
	double zc(int k) const { return origin_F.z() + (k + 0.5) * dz; }
};

// One scalar field on the grid (cell- or face-centred, see the layout above). Unchecked access in
// operator() for hot loops; at() checks the range (tests, tools). The solver swaps the storage of
// u, v, w between RK stages (the Field objects stay the same): take data() afresh in every hook
// call instead of caching the pointer.
class Field
{
public:
	Field() = default;
	explicit Field(const Grid& g) : m_data(g.size, 0.0), m_sy(g.sy), m_sz(g.sz),
		m_off(Grid::kGhost + Grid::kGhost * g.sy + g.gz * g.sz), m_g(g) {}

	double& operator()(int i, int j, int k) { return m_data[m_off + i + j * m_sy + k * m_sz]; }
	double operator()(int i, int j, int k) const { return m_data[m_off + i + j * m_sy + k * m_sz]; }
	double& at(int i, int j, int k);        // throws InputError when out of range (ghosts allowed)
	double at(int i, int j, int k) const;

	double* data() { return m_data.data(); }
	const double* data() const { return m_data.data(); }
	std::size_t size() const { return m_data.size(); }
	void fill(double value);
	const Grid& grid() const { return m_g; }
	std::vector<double>& raw() { return m_data; }
	const std::vector<double>& raw() const { return m_data; }

private:
	std::vector<double> m_data;
	std::ptrdiff_t m_sy = 0, m_sz = 0, m_off = 0;
	Grid m_g;
};

}  // namespace wb::fluid

#endif
