// windborne fluid: grid validation and field storage.
#include "windborne/fluid/grid.h"
#include "windborne/fluid/errors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace wb::fluid {

namespace {

void requireCells(const char* name, int n)
{
	if (n < 2)
	{
		std::ostringstream os;
		os << "grid." << name << " = " << n << " is out of range: must be >= 2 cells";
		throw InputError(os.str());
	}
}

void requireLength(const char* name, double l)
{
	if (!(std::isfinite(l) && l > 0.0))
	{
		std::ostringstream os;
		os << "grid." << name << " = " << l << " m is out of range: must be finite and > 0 m";
		throw InputError(os.str());
	}
}

}  // namespace

Grid::Grid(const GridDef& def)
{
	if (def.dim != 2 && def.dim != 3)
		throw InputError("grid.dim = " + std::to_string(def.dim) + " is out of range: must be 2 or 3");
	dim = def.dim;
	requireCells("nx", def.nx);
	requireCells("ny", def.ny);
	if (dim == 3)
		requireCells("nz", def.nz);
	requireLength("lx", def.lx);
	requireLength("ly", def.ly);
	requireLength("lz", def.lz);
	const double st[3] = {def.stretch.x(), def.stretch.y(), def.stretch.z()};
	const char* stn[3] = {"x", "y", "z"};
	for (int a = 0; a < 3; ++a)
		if (st[a] != 1.0)
		{
			std::ostringstream os;
			os << "grid.stretch." << stn[a] << " = " << st[a]
			   << " is not supported: only uniform spacing (1) is accepted by the FFT Poisson solver";
			throw InputError(os.str());
		}
	if (!(std::isfinite(def.origin_F.x()) && std::isfinite(def.origin_F.y()) && std::isfinite(def.origin_F.z())))
		throw InputError("grid.origin_F is not finite: each component must be a finite length in m");
	nx = def.nx;
	ny = def.ny;
	nz = dim == 3 ? def.nz : 1;
	gz = dim == 3 ? kGhost : 0;
	lx = def.lx;
	ly = def.ly;
	lz = def.lz;
	dx = lx / nx;
	dy = ly / ny;
	dz = lz / nz;
	origin_F = def.origin_F;
	sy = nx + 2 * kGhost;
	sz = sy * (ny + 2 * kGhost);
	const double total = double(sz) * double(nz + 2 * gz);
	if (total > 4.0e9)
	{
		std::ostringstream os;
		os << "grid cells = " << nx << " x " << ny << " x " << nz << " is out of range: at most 4e9 values per field";
		throw InputError(os.str());
	}
	size = std::size_t(sz) * std::size_t(nz + 2 * gz);
}

double& Field::at(int i, int j, int k)
{
	const int G = Grid::kGhost;
	if (i < -G || i >= m_g.nx + G || j < -G || j >= m_g.ny + G || k < -m_g.gz || k >= m_g.nz + m_g.gz)
	{
		std::ostringstream os;
		os << "field index (" << i << ", " << j << ", " << k << ") is out of range: i in [" << -G << ", "
		   << m_g.nx + G << "), j in [" << -G << ", " << m_g.ny + G << "), k in [" << -m_g.gz << ", "
		   << m_g.nz + m_g.gz << ")";
		throw InputError(os.str());
	}
	return (*this)(i, j, k);
}

double Field::at(int i, int j, int k) const
{
	return const_cast<Field*>(this)->at(i, j, k);
}

void Field::fill(double value)
{
	std::fill(m_data.begin(), m_data.end(), value);
}

}  // namespace wb::fluid
