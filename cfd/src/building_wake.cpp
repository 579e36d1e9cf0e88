#include "windborne/cfd/building_wake.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "windborne/errors.h"
#include "windborne/fluid/errors.h"
#include "windborne/fluid/les.h"

namespace wb::cfd {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

BuildingWake::BuildingWake(const BuildingWakeDef& def) : m_def(def), m_inflow(def.inflow)
{
	// validation, one place
	if (def.dim != 2 && def.dim != 3) throw InputError("dim = " + std::to_string(def.dim) + " is out of range: must be 2 or 3");
	requireFinite("building_x", def.building_x, "m");
	requirePositive("building_length", def.building_length, "m");
	requirePositive("building_height", def.building_height, "m");
	requireFinite("building_z", def.building_z, "m");
	double smallest = std::min(def.building_length, def.building_height);
	if (def.dim == 3)
	{
		requirePositive("building_width", def.building_width, "m");
		smallest = std::min(smallest, def.building_width);
	}
	requireOpen("cell", def.cell, 0.0, smallest / 4.0 * (1 + 1e-12), "m");
	requireClosed("upstream", def.upstream, 1.0, 1e3);
	requireClosed("downstream", def.downstream, 2.0, 1e3);
	requireClosed("top", def.top, 2.0, 1e3);
	requireClosed("side", def.side, 1.0, 1e3);
	requireClosed("fringe", def.fringe, 1.0, 1e3);
	requirePositive("spin_up", def.spin_up);
	requirePositive("average", def.average);
	requireOpen("cfl", def.cfl, 0.0, 1.0 + 1e-12);
	requireClosed("threads", def.threads, 1, 1024);
	if (m_inflow.def().direction != btVector3(1, 0, 0))
		throw InputError("inflow.direction is out of range: the building's wake is computed for a wind along +X");
	const double H = def.building_height, h = def.cell, U = m_inflow.speed(H);
	if (!(U > 0)) throw InputError("inflow: the mean speed at the building height is 0 m/s: must be > 0");
	const bool is3d = def.dim == 3;

	// the box
	fluid::SolverDef sd;
	sd.grid.dim = def.dim;
	m_x0 = def.building_x - def.upstream * H;
	m_x1 = def.building_x + def.building_length + def.downstream * H;
	m_y1 = def.top * H;
	// the fringe lies beyond m_x1, before the outflow face
	sd.grid.nx = int(std::lround((m_x1 + def.fringe * H - m_x0) / h));
	sd.grid.ny = int(std::lround(m_y1 / h));
	sd.grid.lx = sd.grid.nx * h;
	sd.grid.ly = sd.grid.ny * h;
	const double xOut = m_x0 + sd.grid.lx;
	m_y1 = sd.grid.ly;
	if (is3d)
	{
		// symmetric about the building's centre
		sd.grid.nz = int(std::lround((def.building_width + 2 * def.side * H) / h));
		sd.grid.lz = sd.grid.nz * h;
		m_z0 = def.building_z - 0.5 * sd.grid.lz;
		m_z1 = def.building_z + 0.5 * sd.grid.lz;
	}
	sd.grid.origin_F = {m_x0, 0.0, m_z0};
	sd.advection = fluid::Advection::Quick;
	sd.body_force = true;
	sd.threads = def.threads;
	sd.fft_measure = false;
	for (auto& bc : sd.bc) bc.type = fluid::BcType::FreeSlip;
	sd.bc[int(fluid::Face::XMin)].type = fluid::BcType::Inflow;
	const WindProfile profile = m_inflow;
	sd.bc[int(fluid::Face::XMin)].inflow_plane = [profile](fluid::InflowPlane& p) {
		for (int b = 0; b < p.n2; ++b)
			for (int a = 0; a < p.n1; ++a)
			{
				p.un[a + p.n1 * b] = profile.speed(p.c1[a]);
				p.ut1[a + p.n1 * b] = 0.0;
				if (p.ut2) p.ut2[a + p.n1 * b] = 0.0;
			}
	};
	sd.bc[int(fluid::Face::XMax)].type = fluid::BcType::Outflow;
	// the ground: free-slip for the solver, its stress from the rough-wall log law (below)
	try
	{
		m_solver = std::make_unique<fluid::Solver>(sd);
		fluid::Solver& s = *m_solver;
		fluid::attachLes(s, fluid::LesDef{});  // Vreman's subgrid viscosity
		const fluid::Grid& g = s.grid();
		// start from the inflow profile everywhere
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i <= g.nx; ++i) s.u()(i, j, k) = profile.speed(g.yc(j));
		s.projectInitial();
		const double umax = m_inflow.speed(m_y1);
		const double dt = def.cfl * h / std::max(umax, U);
		// faces inside the building: u at (xf, yc, zc), v at (xc, yf, zc), w at (xc, yc, zf)
		const double bx0 = def.building_x, bx1 = def.building_x + def.building_length;
		const double bz0 = def.building_z - 0.5 * def.building_width, bz1 = def.building_z + 0.5 * def.building_width;
		auto inZ = [&](double z, bool closed) { return !is3d || (closed ? (z >= bz0 && z <= bz1) : (z > bz0 && z < bz1)); };
		auto insideU = [&](int i, int j, int k) { return g.xf(i) >= bx0 && g.xf(i) <= bx1 && g.yc(j) < H && inZ(g.zc(k), false); };
		auto insideV = [&](int i, int j, int k) { return g.xc(i) > bx0 && g.xc(i) < bx1 && g.yf(j) <= H && inZ(g.zc(k), false); };
		auto insideW = [&](int i, int j, int k) { return g.xc(i) > bx0 && g.xc(i) < bx1 && g.yc(j) < H && inZ(g.zf(k), true); };
		// fringe: relaxation rate sigma(x) / dt towards the inflow profile, sigma rising as sin^2
		// from 0 at m_x1 to 1/2 at the outflow face (so no backflow enters there)
		const double fringeLength = xOut - m_x1;
		auto sigma = [&](double x) {
			if (x <= m_x1) return 0.0;
			const double r = std::sin(0.5 * kPi * std::min(1.0, (x - m_x1) / fringeLength));
			return 0.5 * r * r / dt;
		};
		// ground stress on the first row of cells: tau / rho = Cd |u| u with Cd = (kappa / ln(y1 / z0))^2,
		// the equilibrium log law of roughness z0 at y1 = h / 2, as a force per unit mass tau / (rho h)
		const double kappa = 0.41, y1 = g.yc(0), z0 = std::min(m_inflow.def().z0, 0.5 * y1);
		const double cdOverH = std::pow(kappa / std::log(y1 / z0), 2) / h;
		auto groundU = [&](int i, int k) {
			const double u = s.u()(i, 0, k);
			double w = 0.0;
			if (is3d)
			{
				const int i0 = std::max(i - 1, 0), i1 = std::min(i, g.nx - 1);
				w = 0.25 * (s.w()(i0, 0, k) + s.w()(i1, 0, k) + s.w()(i0, 0, k + 1) + s.w()(i1, 0, k + 1));
			}
			return -cdOverH * std::sqrt(u * u + w * w) * u;
		};
		auto groundW = [&](int i, int k) {
			const double w = s.w()(i, 0, k);
			const int k0 = std::max(k - 1, 0), k1 = std::min(k, g.nz - 1);
			const double u = 0.25 * (s.u()(i, 0, k0) + s.u()(i + 1, 0, k0) + s.u()(i, 0, k1) + s.u()(i + 1, 0, k1));
			return -cdOverH * std::sqrt(u * u + w * w) * w;
		};
		auto penalise = [&]() {
			for (int k = 0; k < g.nz; ++k)
			{
				for (int j = 0; j < g.ny; ++j)
					for (int i = 0; i <= g.nx; ++i)
						s.fx()(i, j, k) = insideU(i, j, k) ? -s.u()(i, j, k) / dt
						                                   : -sigma(g.xf(i)) * (s.u()(i, j, k) - profile.speed(g.yc(j))) +
						                                         (j == 0 ? groundU(i, k) : 0.0);
				for (int j = 0; j <= g.ny; ++j)
					for (int i = 0; i < g.nx; ++i)
						s.fy()(i, j, k) = insideV(i, j, k) ? -s.v()(i, j, k) / dt : -sigma(g.xc(i)) * s.v()(i, j, k);
			}
			if (is3d)
				for (int k = 0; k <= g.nz; ++k)
					for (int j = 0; j < g.ny; ++j)
						for (int i = 0; i < g.nx; ++i)
							s.fz()(i, j, k) = insideW(i, j, k) ? -s.w()(i, j, k) / dt
							                                   : -sigma(g.xc(i)) * s.w()(i, j, k) + (j == 0 ? groundW(i, k) : 0.0);
		};
		const long spinSteps = long(std::ceil(def.spin_up * H / U / dt));
		const long averageSteps = long(std::ceil(def.average * H / U / dt));
		for (long n = 0; n < spinSteps; ++n)
		{
			penalise();
			s.step(dt);
		}
		std::vector<double> uMean(s.u().size(), 0.0), vMean(s.v().size(), 0.0), wMean(s.w().size(), 0.0);
		auto accumulate = [&](const std::vector<double>& f, std::vector<double>& mean) {
			for (std::size_t q = 0; q < f.size(); ++q) mean[q] += f[q] / double(averageSteps);
		};
		for (long n = 0; n < averageSteps; ++n)
		{
			penalise();
			s.step(dt);
			accumulate(s.u().raw(), uMean);
			accumulate(s.v().raw(), vMean);
			if (is3d) accumulate(s.w().raw(), wMean);
		}
		// freeze the mean
		s.u().raw() = uMean;
		s.v().raw() = vMean;
		if (is3d) s.w().raw() = wMean;
		for (int k = 0; k < g.nz; ++k)
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i <= g.nx; ++i)
					if (insideU(i, j, k)) m_inside = std::max(m_inside, std::fabs(s.u()(i, j, k)));
	}
	catch (const fluid::InputError& e)
	{
		throw InputError(e.what());
	}
	m_field = std::make_unique<FluidWindField>(*m_solver, std::numeric_limits<double>::max());
}

BuildingWake::~BuildingWake() = default;

void BuildingWake::velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const
{
	// the solver's box through FluidWindField (at its own time: the mean field is steady), the
	// inflow profile outside
	const bool is3d = m_def.dim == 3;
	for (std::size_t i = 0; i < n; ++i)
	{
		const btVector3& x = x_W[i];
		const bool inZ = !is3d || (x.z() > m_z0 && x.z() < m_z1);
		if (x.x() > m_x0 && x.x() < m_x1 && x.y() > 0 && x.y() < m_y1 && inZ)
		{
			btVector3 p(x.x(), x.y(), is3d ? x.z() : 0.0);
			m_field->velocity(m_solver->time(), &p, &u_air_W[i], 1);
			if (!is3d) u_air_W[i].setZ(0);
		}
		else
			u_air_W[i] = m_inflow.velocity(x.y());
	}
}

double BuildingWake::blockage() const
{
	const double H = m_def.building_height;
	if (m_def.dim == 2) return H / m_y1;
	return H * m_def.building_width / (m_y1 * (m_z1 - m_z0));
}

double BuildingWake::sampleU(double x, double y) const
{
	const double xyz[3] = {x, y, m_def.dim == 3 ? m_def.building_z : 0.0};
	double uvw[3];
	m_solver->sampleVelocity(xyz, uvw, 1);
	return uvw[0];
}

double BuildingWake::reattachmentLength() const
{
	// the most downstream change from reverse to forward flow, scanning from half a cell behind
	// the lee wall (the first face outside the building)
	const double h = m_def.cell, lee = m_def.building_x + m_def.building_length, y = 0.5 * h;
	const double step = 0.25 * h;
	double xPrev = lee + 0.5 * h, uPrev = sampleU(xPrev, y), reattach = 0.0;
	bool reverse = uPrev < 0;
	for (double x = xPrev + step; x < m_x1; x += step)
	{
		const double u = sampleU(x, y);
		if (uPrev < 0 && u >= 0) reattach = xPrev + step * uPrev / (uPrev - u) - lee;
		reverse = u < 0;
		xPrev = x;
		uPrev = u;
	}
	return reverse ? m_x1 - lee : reattach;
}

double BuildingWake::maxReverseSpeed() const
{
	const double h = m_def.cell, lee = m_def.building_x + m_def.building_length, H = m_def.building_height;
	double reverse = 0.0;
	for (double y = 0.5 * h; y < H; y += 0.5 * h)
		for (double x = lee + 0.5 * h; x < m_x1; x += 0.25 * h) reverse = std::max(reverse, -sampleU(x, y));
	return reverse;
}

}  // namespace wb::cfd
