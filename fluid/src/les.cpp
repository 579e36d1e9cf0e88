// windborne fluid: Vreman and WALE eddy viscosity (see les.h and docs/models/les.md).
#include "windborne/fluid/les.h"

#include "row_kernel.h"

#include <cmath>
#include <sstream>

namespace wb::fluid {

namespace {

void requireRange(const char* name, double value, double lo, double hi)
{
	if (!(value >= lo && value <= hi))
	{
		std::ostringstream msg;
		msg << name << " = " << value << " is out of range: must be in [" << lo << ", " << hi << "]";
		throw InputError(msg.str());
	}
}

}  // namespace

SgsModel sgsModelFromName(const std::string& name)
{
	if (name == "none")
		return SgsModel::None;
	if (name == "vreman")
		return SgsModel::Vreman;
	if (name == "wale")
		return SgsModel::Wale;
	throw InputError("sgs model = \"" + name + "\" is not known: must be one of none, vreman, wale");
}

const char* sgsModelName(SgsModel model)
{
	switch (model)
	{
	case SgsModel::None: return "none";
	case SgsModel::Vreman: return "vreman";
	case SgsModel::Wale: return "wale";
	}
	return "?";
}

void LesDef::validate() const
{
	if (model != SgsModel::None && model != SgsModel::Vreman && model != SgsModel::Wale)
		throw InputError("les.model = " + std::to_string(int(model)) + " is not a SgsModel value");
	requireRange("les.c_vreman", c_vreman, 0.0, 1.0);
	requireRange("les.c_wale", c_wale, 0.0, 2.0);
}

namespace {

// Vreman's nu_t from g[i][j] = du_i/dx_j and the squared cell sizes (the public function and the
// grid loop share this code)
inline double vremanCore(const Gradient3& g, const double d2[3], double c)
{
	// alpha_mi = du_i/dx_m = g[i][m]; beta_ij = sum_m Delta_m^2 alpha_mi alpha_mj (symmetric: the
	// upper triangle is all B_beta needs)
	double beta[3][3];
	double aa = 0.0;
	for (int i = 0; i < 3; ++i)
	{
		for (int j = 0; j < 3; ++j)
		{
			if (j >= i)
			{
				double s = 0.0;
				for (int m = 0; m < 3; ++m)
					s += d2[m] * g[i][m] * g[j][m];
				beta[i][j] = s;
			}
			aa += g[i][j] * g[i][j];
		}
	}
	// second invariant of beta (sum of its principal 2x2 minors)
	const double b = beta[0][0] * beta[1][1] - beta[0][1] * beta[0][1]
		+ beta[0][0] * beta[2][2] - beta[0][2] * beta[0][2]
		+ beta[1][1] * beta[2][2] - beta[1][2] * beta[1][2];
	const double tr = beta[0][0] + beta[1][1] + beta[2][2];
	// 0 for a vanishing gradient and below the round-off floor: B/(tr beta)^2 lies in [0, 1/3];
	// rank-1 gradients give B = 0 exactly (a select, so that the grid loop vectorises)
	const double nut = c * std::sqrt(b / aa);
	return aa > 0.0 && b > 1e-12 * tr * tr ? nut : 0.0;
}

// WALE's nu_t from g and cw2d2 = (Cw Delta)^2
inline double waleCore(const Gradient3& g, double cw2d2)
{
	// g2 = g g; Sd = sym(g2) - tr(g2)/3 I; S = sym(g)
	double g2[3][3];
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j)
			g2[i][j] = g[i][0] * g[0][j] + g[i][1] * g[1][j] + g[i][2] * g[2][j];
	const double tr3 = (g2[0][0] + g2[1][1] + g2[2][2]) / 3.0;
	double sdsd = 0.0, ss = 0.0;
	for (int i = 0; i < 3; ++i)
	{
		for (int j = 0; j < 3; ++j)
		{
			const double sd = 0.5 * (g2[i][j] + g2[j][i]) - (i == j ? tr3 : 0.0);
			const double s = 0.5 * (g[i][j] + g[j][i]);
			sdsd += sd * sd;
			ss += s * s;
		}
	}
	// the powers by square roots (std::pow costs ~5x more in this hot loop)
	const double rs = std::sqrt(sdsd);
	const double den = ss * ss * std::sqrt(ss) + sdsd * std::sqrt(rs);
	// Nicoud & Ducros (1999) Eq. 13; 0 where both invariants vanish (a select: the loop vectorises)
	const double nut = cw2d2 * sdsd * rs / den;
	return den > 0.0 ? nut : 0.0;
}

}  // namespace

double vremanViscosity(const Gradient3& g, double dx, double dy, double dz, double c)
{
	const double d2[3] = {dx * dx, dy * dy, dz * dz};
	return vremanCore(g, d2, c);
}

double waleViscosity(const Gradient3& g, double delta, double cw)
{
	return waleCore(g, cw * cw * delta * delta);
}

Gradient3 cellGradient(const Grid& grid, const Field& u, const Field& v, const Field& w,
	int i, int j, int k)
{
	Gradient3 g{};
	const double ix = 1.0 / grid.dx, iy = 1.0 / grid.dy;
	const double hx = 0.25 * ix, hy = 0.25 * iy;  // (1/2 for the face average) * (1/2 dx)
	// diagonal: exact divergence-consistent differences across the cell
	g[0][0] = (u(i + 1, j, k) - u(i, j, k)) * ix;
	g[1][1] = (v(i, j + 1, k) - v(i, j, k)) * iy;
	// off-diagonal: central differences of the face values averaged to cell centres
	g[0][1] = (u(i, j + 1, k) + u(i + 1, j + 1, k) - u(i, j - 1, k) - u(i + 1, j - 1, k)) * hy;
	g[1][0] = (v(i + 1, j, k) + v(i + 1, j + 1, k) - v(i - 1, j, k) - v(i - 1, j + 1, k)) * hx;
	if (grid.dim == 3)
	{
		const double iz = 1.0 / grid.dz, hz = 0.25 * iz;
		g[2][2] = (w(i, j, k + 1) - w(i, j, k)) * iz;
		g[0][2] = (u(i, j, k + 1) + u(i + 1, j, k + 1) - u(i, j, k - 1) - u(i + 1, j, k - 1)) * hz;
		g[1][2] = (v(i, j, k + 1) + v(i, j + 1, k + 1) - v(i, j, k - 1) - v(i, j + 1, k - 1)) * hz;
		g[2][0] = (w(i + 1, j, k) + w(i + 1, j, k + 1) - w(i - 1, j, k) - w(i - 1, j, k + 1)) * hx;
		g[2][1] = (w(i, j + 1, k) + w(i, j + 1, k + 1) - w(i, j - 1, k) - w(i, j - 1, k + 1)) * hy;
	}
	return g;
}

namespace {

// the constants of the grid loop
struct RowConstants
{
	std::ptrdiff_t sy, sz;
	double ix, iy, iz, hx, hy, hz;
	double d2[3];
	double cv, cw2d2;
};

// one row of nu_t (the same stencil as cellGradient); one version per instruction set
// (row_kernel.h)
template <SgsModel Model, bool is3d>
WB_FLUID_ROW_KERNEL void eddyViscosityRow(const double* U, const double* V, const double* W, double* out, int nx,
	const RowConstants& c)
{
	const std::ptrdiff_t sy = c.sy, sz = c.sz;
	const double ix = c.ix, iy = c.iy, iz = c.iz, hx = c.hx, hy = c.hy, hz = c.hz;
	// out never overlaps the velocities: no run-time alias checks, the loop vectorises
WB_IVDEP
	for (int i = 0; i < nx; ++i)
	{
		Gradient3 g{};
		g[0][0] = (U[i + 1] - U[i]) * ix;
		g[1][1] = (V[i + sy] - V[i]) * iy;
		g[0][1] = (U[i + sy] + U[i + 1 + sy] - U[i - sy] - U[i + 1 - sy]) * hy;
		g[1][0] = (V[i + 1] + V[i + 1 + sy] - V[i - 1] - V[i - 1 + sy]) * hx;
		if (is3d)
		{
			g[2][2] = (W[i + sz] - W[i]) * iz;
			g[0][2] = (U[i + sz] + U[i + 1 + sz] - U[i - sz] - U[i + 1 - sz]) * hz;
			g[1][2] = (V[i + sz] + V[i + sy + sz] - V[i - sz] - V[i + sy - sz]) * hz;
			g[2][0] = (W[i + 1] + W[i + 1 + sz] - W[i - 1] - W[i - 1 + sz]) * hx;
			g[2][1] = (W[i + sy] + W[i + sy + sz] - W[i - sy] - W[i - sy + sz]) * hy;
		}
		out[i] = Model == SgsModel::Vreman ? vremanCore(g, c.d2, c.cv) : waleCore(g, c.cw2d2);
	}
}

// the grid loop for one model, row by row
template <SgsModel Model, bool is3d>
void eddyViscosityLoop(const LesDef& def, const Grid& grid, const Field& u, const Field& v,
	const Field& w, Field& nu_t)
{
	const int nx = grid.nx, ny = grid.ny, nz = grid.nz;
	RowConstants c;
	c.sy = grid.sy;
	c.sz = is3d ? grid.sz : 0;
	c.ix = 1.0 / grid.dx;
	c.iy = 1.0 / grid.dy;
	c.iz = is3d ? 1.0 / grid.dz : 0.0;
	c.hx = 0.25 * c.ix;
	c.hy = 0.25 * c.iy;
	c.hz = 0.25 * c.iz;
	c.d2[0] = grid.dx * grid.dx;
	c.d2[1] = grid.dy * grid.dy;
	c.d2[2] = is3d ? grid.dz * grid.dz : 0.0;
	const double delta = is3d ? std::cbrt(grid.dx * grid.dy * grid.dz) : std::sqrt(grid.dx * grid.dy);
	c.cv = def.c_vreman;
	c.cw2d2 = def.c_wale * def.c_wale * delta * delta;
#pragma omp parallel for collapse(2) schedule(static)
	for (int k = 0; k < nz; ++k)
		for (int j = 0; j < ny; ++j)
		{
			// every field shares the grid's flat layout (grid.h)
			const std::ptrdiff_t row = grid.idx(0, j, k);
			eddyViscosityRow<Model, is3d>(u.data() + row, v.data() + row, w.data() + row, nu_t.data() + row, nx, c);
		}
}

}  // namespace

void computeEddyViscosity(const LesDef& def, const Grid& grid, const Field& u, const Field& v,
	const Field& w, Field& nu_t)
{
	const bool is3d = grid.dim == 3;
	switch (def.model)
	{
	case SgsModel::Vreman:
		is3d ? eddyViscosityLoop<SgsModel::Vreman, true>(def, grid, u, v, w, nu_t)
		     : eddyViscosityLoop<SgsModel::Vreman, false>(def, grid, u, v, w, nu_t);
		return;
	case SgsModel::Wale:
		is3d ? eddyViscosityLoop<SgsModel::Wale, true>(def, grid, u, v, w, nu_t)
		     : eddyViscosityLoop<SgsModel::Wale, false>(def, grid, u, v, w, nu_t);
		return;
	case SgsModel::None:
		break;
	}
	const int ny = grid.ny, nz = grid.nz, nx = grid.nx;
#pragma omp parallel for collapse(2) schedule(static)
	for (int k = 0; k < nz; ++k)
		for (int j = 0; j < ny; ++j)
			for (int i = 0; i < nx; ++i)
				nu_t(i, j, k) = 0.0;
}

EddyViscosityFn makeEddyViscosityHook(const LesDef& def)
{
	def.validate();
	return [def](const Solver& solver, const StageInfo&, Field& nu_t)
	{
		computeEddyViscosity(def, solver.grid(), solver.u(), solver.v(), solver.w(), nu_t);
	};
}

void attachLes(Solver& solver, const LesDef& def)
{
	solver.setEddyViscosity(makeEddyViscosityHook(def));
}

}  // namespace wb::fluid
