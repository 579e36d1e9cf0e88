#include "windborne/cfd/building_wake.h"

#include <cmath>
#include <limits>
#include <vector>

#include "windborne/errors.h"
#include "windborne/fluid/errors.h"
#include "windborne/fluid/les.h"

namespace wb::cfd {

BuildingWake::BuildingWake(const BuildingWakeDef& def) : m_def(def), m_inflow(def.inflow)
{
	// validation, one place
	requireFinite("building_x", def.building_x, "m");
	requirePositive("building_length", def.building_length, "m");
	requirePositive("building_height", def.building_height, "m");
	requireOpen("cell", def.cell, 0.0, std::min(def.building_length, def.building_height) / 4.0 * (1 + 1e-12), "m");
	requireClosed("upstream", def.upstream, 1.0, 1e3);
	requireClosed("downstream", def.downstream, 2.0, 1e3);
	requireClosed("top", def.top, 2.0, 1e3);
	requirePositive("spin_up", def.spin_up);
	requirePositive("average", def.average);
	requireOpen("cfl", def.cfl, 0.0, 1.0 + 1e-12);
	requireClosed("threads", def.threads, 1, 1024);
	if (m_inflow.def().direction != btVector3(1, 0, 0))
		throw InputError("inflow.direction is out of range: the building's wake is computed for a wind along +X");
	const double H = def.building_height, h = def.cell, U = m_inflow.speed(H);
	if (!(U > 0)) throw InputError("inflow: the mean speed at the building height is 0 m/s: must be > 0");

	// the box
	fluid::SolverDef sd;
	sd.grid.dim = 2;
	m_x0 = def.building_x - def.upstream * H;
	m_x1 = def.building_x + def.building_length + def.downstream * H;
	m_y1 = def.top * H;
	sd.grid.nx = int(std::lround((m_x1 - m_x0) / h));
	sd.grid.ny = int(std::lround(m_y1 / h));
	sd.grid.lx = sd.grid.nx * h;
	sd.grid.ly = sd.grid.ny * h;
	m_x1 = m_x0 + sd.grid.lx;
	m_y1 = sd.grid.ly;
	sd.grid.origin_F = {m_x0, 0.0, 0.0};
	sd.advection = fluid::Advection::Quick;
	sd.body_force = true;
	sd.threads = def.threads;
	sd.fft_measure = false;
	for (auto& bc : sd.bc) bc.type = fluid::BcType::FreeSlip;
	sd.bc[int(fluid::Face::XMin)].type = fluid::BcType::Inflow;
	const WindProfile profile = m_inflow;
	sd.bc[int(fluid::Face::XMin)].inflow_plane = [profile](fluid::InflowPlane& p) {
		for (int a = 0; a < p.n1; ++a)
		{
			p.un[a] = profile.speed(p.c1[a]);
			p.ut1[a] = 0.0;
			if (p.ut2) p.ut2[a] = 0.0;
		}
	};
	sd.bc[int(fluid::Face::XMax)].type = fluid::BcType::Outflow;
	sd.bc[int(fluid::Face::YMin)].type = fluid::BcType::Wall;
	try
	{
		m_solver = std::make_unique<fluid::Solver>(sd);
		fluid::Solver& s = *m_solver;
		fluid::attachLes(s, fluid::LesDef{});  // Vreman's subgrid viscosity
		const fluid::Grid& g = s.grid();
		// start from the inflow profile everywhere
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i <= g.nx; ++i) s.u()(i, j, 0) = profile.speed(g.yc(j));
		s.projectInitial();
		const double umax = m_inflow.speed(m_y1);
		const double dt = def.cfl * h / std::max(umax, U);
		// faces inside the building: u at (xf(i), yc(j)), v at (xc(i), yf(j))
		const double bx0 = def.building_x, bx1 = def.building_x + def.building_length;
		auto insideU = [&](int i, int j) { return g.xf(i) >= bx0 && g.xf(i) <= bx1 && g.yc(j) < H; };
		auto insideV = [&](int i, int j) { return g.xc(i) > bx0 && g.xc(i) < bx1 && g.yf(j) <= H; };
		auto penalise = [&]() {
			for (int j = 0; j < g.ny; ++j)
				for (int i = 0; i <= g.nx; ++i) s.fx()(i, j, 0) = insideU(i, j) ? -s.u()(i, j, 0) / dt : 0.0;
			for (int j = 0; j <= g.ny; ++j)
				for (int i = 0; i < g.nx; ++i) s.fy()(i, j, 0) = insideV(i, j) ? -s.v()(i, j, 0) / dt : 0.0;
		};
		const long spinSteps = long(std::ceil(def.spin_up * H / U / dt));
		const long averageSteps = long(std::ceil(def.average * H / U / dt));
		for (long n = 0; n < spinSteps; ++n)
		{
			penalise();
			s.step(dt);
		}
		std::vector<double> uMean(s.u().size(), 0.0), vMean(s.v().size(), 0.0);
		for (long n = 0; n < averageSteps; ++n)
		{
			penalise();
			s.step(dt);
			const std::vector<double>& u = s.u().raw();
			const std::vector<double>& v = s.v().raw();
			for (std::size_t q = 0; q < u.size(); ++q) uMean[q] += u[q] / double(averageSteps);
			for (std::size_t q = 0; q < v.size(); ++q) vMean[q] += v[q] / double(averageSteps);
		}
		// freeze the mean
		s.u().raw() = uMean;
		s.v().raw() = vMean;
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i <= g.nx; ++i)
				if (insideU(i, j)) m_inside = std::max(m_inside, std::fabs(s.u()(i, j, 0)));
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
	for (std::size_t i = 0; i < n; ++i)
	{
		const btVector3& x = x_W[i];
		if (x.x() > m_x0 && x.x() < m_x1 && x.y() > 0 && x.y() < m_y1)
		{
			btVector3 p(x.x(), x.y(), 0.0);
			m_field->velocity(m_solver->time(), &p, &u_air_W[i], 1);
			u_air_W[i].setZ(0);
		}
		else
			u_air_W[i] = m_inflow.velocity(x.y());
	}
}

}  // namespace wb::cfd
