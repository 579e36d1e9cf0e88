// windborne fluid: boundary conditions and ghost cells (docs/fluid-design.md section 2).
#include "windborne/fluid/solver.h"

#include "solver_impl.h"

#include <algorithm>
#include <cmath>

namespace wb::fluid {

namespace {

// axis geometry for the ghost passes
struct AxisLoop
{
	std::ptrdiff_t sa = 1, sb = 0, sc = 0;  // strides of the axis and the two others
	int na = 0;
	int b0 = 0, b1 = 0, c0 = 0, c1 = 0;     // ranges of the two other axes [b0, b1) x [c0, c1)
};

AxisLoop axisLoop(const Grid& g, int a)
{
	const int G = Grid::kGhost;
	AxisLoop L;
	if (a == 0)
	{
		L.sa = 1; L.sb = g.sy; L.sc = g.sz; L.na = g.nx;
		L.b0 = 0; L.b1 = g.ny; L.c0 = 0; L.c1 = g.nz;
	}
	else if (a == 1)
	{
		L.sa = g.sy; L.sb = 1; L.sc = g.sz; L.na = g.ny;
		L.b0 = -G; L.b1 = g.nx + G; L.c0 = 0; L.c1 = g.nz;
	}
	else
	{
		L.sa = g.sz; L.sb = 1; L.sc = g.sy; L.na = g.nz;
		L.b0 = -G; L.b1 = g.nx + G; L.c0 = -G; L.c1 = g.ny + G;
	}
	return L;
}

inline int clampi(int q, int n) { return q < 0 ? 0 : (q >= n ? n - 1 : q); }

}  // namespace

// Evaluates the inflow data at time t (calls the plane callbacks once per inflow face) and stores
// relative boundary values at the staggered positions.
void Solver::evaluateInflow(double t)
{
	Impl& I = *m_impl;
	const Grid& g = m_grid;
	const Vec3 V = frameMotion(t).velocity_W;
	for (int f = 0; f < 2 * g.dim; ++f)
	{
		const BoundaryDef& b = m_def.bc[f];
		if (b.type != BcType::Inflow && b.type != BcType::FarField)
			continue;
		const int a = f / 2;
		const int t1 = a == 0 ? 1 : 0, t2 = a == 2 ? 1 : 2;
		const int n1 = I.n1[f], n2 = I.n2[f];
		const std::size_t np = std::size_t(n1) * n2;
		if (b.inflow_plane)
		{
			InflowPlane pl;
			pl.face = Face(f);
			pl.t = t;
			pl.n1 = n1;
			pl.n2 = n2;
			pl.c1 = I.planeC1[f].data();
			pl.c2 = I.planeC2[f].data();
			pl.un = I.wun[f].data();
			pl.ut1 = I.wut1[f].data();
			pl.ut2 = I.wut2[f].data();
			b.inflow_plane(pl);
		}
		else
		{
			std::fill(I.wun[f].begin(), I.wun[f].end(), b.inflow_velocity_W[a]);
			std::fill(I.wut1[f].begin(), I.wut1[f].end(), b.inflow_velocity_W[t1]);
			std::fill(I.wut2[f].begin(), I.wut2[f].end(), b.inflow_velocity_W[t2]);
		}
		for (std::size_t q = 0; q < np; ++q)
			if (!(std::isfinite(I.wun[f][q]) && std::isfinite(I.wut1[f][q]) && std::isfinite(I.wut2[f][q])))
				throw InputError(std::string("inflow velocity on face ") + std::to_string(f) + " at t = "
					+ std::to_string(t) + " s is not finite: the inflow callback must return finite m/s");
		const double Vn = V[a], V1 = V[t1], V2 = V[t2];
		const bool p1 = I.periodic[t1], p2 = I.periodic[t2];
		for (int q2 = 0; q2 < n2; ++q2)
			for (int q1 = 0; q1 < n1; ++q1)
			{
				const std::size_t q = std::size_t(q1) + std::size_t(n1) * q2;
				I.bn[f][q] = I.wun[f][q] - Vn;
				// tangential components sit on the faces between plane cells q-1 and q
				const int m1 = q1 > 0 ? q1 - 1 : (p1 ? n1 - 1 : 0);
				const int m2 = q2 > 0 ? q2 - 1 : (p2 ? n2 - 1 : 0);
				I.bt1[f][q] = 0.5 * (I.wut1[f][std::size_t(m1) + std::size_t(n1) * q2] + I.wut1[f][q]) - V1;
				I.bt2[f][q] = g.dim == 3
					? 0.5 * (I.wut2[f][std::size_t(q1) + std::size_t(n1) * m2] + I.wut2[f][q]) - V2
					: 0.0;
			}
	}
}

// Convective outflow du/dt + U_c du/dn = 0 (and -dV/dt of the frame) for the normal component,
// advanced over one stage from the current state.
void Solver::advanceOutflow(double alphaDt, const Vec3& dV)
{
	Impl& I = *m_impl;
	const Grid& g = m_grid;
	for (int f = 0; f < 2 * g.dim; ++f)
	{
		if (m_def.bc[f].type != BcType::Outflow)
			continue;
		const int a = f / 2, side = f % 2;
		const AxisLoop L = axisLoop(g, a);
		const Field& F = a == 0 ? m_u : (a == 1 ? m_v : m_w);
		const double h = a == 0 ? g.dx : (a == 1 ? g.dy : g.dz);
		const int ib = side == 0 ? 0 : L.na;        // boundary face
		const int ii = side == 0 ? 1 : L.na - 1;    // first interior face
		const int n1 = I.n1[f], n2 = I.n2[f];
		const double sgn = side == 0 ? -1.0 : 1.0;
		double uc = m_def.bc[f].convective_velocity;
		if (uc == 0.0)
		{
			double sum = 0.0;
			for (int q2 = 0; q2 < n2; ++q2)
				for (int q1 = 0; q1 < n1; ++q1)
				{
					const std::ptrdiff_t c = (a == 0) ? g.idx(ib, q1, q2) : (a == 1 ? g.idx(q1, ib, q2) : g.idx(q1, q2, ib));
					sum += sgn * F.data()[c];
				}
			uc = std::max(0.0, sum / (double(n1) * n2));
		}
		const double dVa = dV[a];
		for (int q2 = 0; q2 < n2; ++q2)
			for (int q1 = 0; q1 < n1; ++q1)
			{
				const std::ptrdiff_t c = (a == 0) ? g.idx(ib, q1, q2) : (a == 1 ? g.idx(q1, ib, q2) : g.idx(q1, q2, ib));
				const double ub = F.data()[c];
				const double ui = F.data()[c + (ii - ib) * L.sa];
				I.bn[f][std::size_t(q1) + std::size_t(n1) * q2] = ub - alphaDt * uc * (ub - ui) / h - dVa;
			}
	}
}

// Shifts the outflow boundary velocities uniformly so that the net flux out of the box is zero.
void Solver::correctOutflowFlux()
{
	Impl& I = *m_impl;
	const Grid& g = m_grid;
	double net = 0.0, areaOut = 0.0;
	for (int f = 0; f < 2 * g.dim; ++f)
	{
		const BcType t = m_def.bc[f].type;
		if (t != BcType::Inflow && t != BcType::FarField && t != BcType::Outflow)
			continue;
		const int a = f / 2;
		const double dA = a == 0 ? g.dy * g.dz : (a == 1 ? g.dx * g.dz : g.dx * g.dy);
		const double sgn = f % 2 == 0 ? -1.0 : 1.0;
		double s = 0.0;
		for (double x : I.bn[f])
			s += x;
		net += sgn * s * dA;
		if (t == BcType::Outflow)
			areaOut += dA * double(I.bn[f].size());
	}
	if (areaOut <= 0.0)
		return;
	const double delta = -net / areaOut;  // outward velocity added on every outflow face
	for (int f = 0; f < 2 * g.dim; ++f)
		if (m_def.bc[f].type == BcType::Outflow)
		{
			const double d = f % 2 == 0 ? -delta : delta;
			for (double& x : I.bn[f])
				x += d;
		}
}

namespace {

// what one face of the box imposes on one velocity component
struct GhostRule
{
	double* F = nullptr;         // the component's field at (0, 0, 0)
	BcType type = BcType::Wall;
	bool normal = false;         // the component is normal to the face
	const double* bn = nullptr;  // boundary data on the face plane (relative to the frame)
	const double* bt = nullptr;
	double uw = 0.0;             // relative wall velocity of the component
	int side = 0;
};

// the boundary face and the ghost cells of one line across the face (P: the line's first
// interior cell, sa its stride, na its cells, q the plane index of the boundary data)
inline void fillLine(const GhostRule& r, double* P, std::ptrdiff_t sa, int na, std::size_t q)
{
	const int G = Grid::kGhost;
	const BcType type = r.type;
	if (type == BcType::Periodic)
	{
		if (r.side == 0)
			for (int m = 1; m <= G; ++m)
				P[-m * sa] = P[(na - m) * sa];
		else
			for (int m = 1; m <= G; ++m)
				P[(na - 1 + m) * sa] = P[(m - 1) * sa];
	}
	else if (r.normal)
	{
		// walls and far-field faces mirror the normal component oddly about the face value
		// (FarField with a zero normal velocity is FreeSlip); inflow and outflow faces extend it
		const bool wall = type == BcType::Wall || type == BcType::FreeSlip;
		const bool mirror = type == BcType::FarField;
		const double vb = wall ? 0.0 : r.bn[q];
		if (r.side == 0)
		{
			P[0] = vb;
			for (int m = 1; m <= G; ++m)
				P[-m * sa] = wall ? -P[m * sa] : (mirror ? 2.0 * vb - P[m * sa] : vb);
		}
		else
		{
			P[na * sa] = vb;
			P[(na + 1) * sa] = wall ? -P[(na - 1) * sa] : (mirror ? 2.0 * vb - P[(na - 1) * sa] : vb);
		}
	}
	else
	{
		const bool dir = type == BcType::Wall || type == BcType::Inflow;
		const double vb = type == BcType::Wall ? r.uw : (type == BcType::Inflow ? r.bt[q] : 0.0);
		if (r.side == 0)
			for (int m = 1; m <= G; ++m)
				P[-m * sa] = dir ? 2.0 * vb - P[(m - 1) * sa] : P[(m - 1) * sa];
		else
			for (int m = 1; m <= G; ++m)
				P[(na - 1 + m) * sa] = dir ? 2.0 * vb - P[(na - m) * sa] : P[(na - m) * sa];
	}
}

}  // namespace

// Boundary faces and ghost cells of u, v, w at time t (inflow/outflow data already evaluated).
// Axis by axis (edge and corner ghosts consistent, docs/fluid-design.md section 2), in one
// parallel region: per axis a loop over the lines across it, each line doing both faces of every
// component (their cells are disjoint, so the order does not matter).
void Solver::fillVelocityGhosts(double t)
{
	Impl& I = *m_impl;
	const Grid& g = m_grid;
	const Vec3 V = frameMotion(t).velocity_W;
	Field* comps[3] = {&m_u, &m_v, &m_w};
#pragma omp parallel if (I.parallel)
	for (int a = 0; a < g.dim; ++a)
	{
		const AxisLoop L = axisLoop(g, a);
		const int t1 = a == 0 ? 1 : 0;
		GhostRule rules[6];
		const int nr = 2 * g.dim;
		for (int cAx = 0; cAx < g.dim; ++cAx)
			for (int side = 0; side < 2; ++side)
			{
				const int f = 2 * a + side;
				const BoundaryDef& bd = m_def.bc[f];
				GhostRule& r = rules[2 * cAx + side];
				r.F = comps[cAx]->data() + g.idx(0, 0, 0);
				r.type = bd.type;
				r.normal = cAx == a;
				r.bn = I.bn[f].data();
				r.bt = cAx == t1 ? I.bt1[f].data() : I.bt2[f].data();
				r.uw = bd.wall_velocity_W[cAx] - V[cAx];
				r.side = side;
			}
		const int n1 = I.n1[2 * a], n2 = I.n2[2 * a];
		const bool twoD = g.dim == 2;
#pragma omp for collapse(2) schedule(static)
		for (int oc = L.c0; oc < L.c1; ++oc)
			for (int ob = L.b0; ob < L.b1; ++ob)
			{
				// plane index of the boundary data
				int q1, q2;
				if (a == 0) { q1 = ob; q2 = oc; }
				else { q1 = clampi(ob, n1); q2 = a == 1 ? oc : clampi(oc, n2); }
				if (twoD)
					q2 = 0;
				const std::size_t q = std::size_t(q1) + std::size_t(n1) * q2;
				const std::ptrdiff_t line = ob * L.sb + oc * L.sc;
				for (int r = 0; r < nr; ++r)
					fillLine(rules[r], rules[r].F + line, L.sa, L.na, q);
			}
	}
}

// Ghost cells of a cell-centred scalar (p, nu_t): periodic copy or even mirror (Neumann); axis
// by axis in one parallel region.
void Solver::fillScalarGhosts(Field& fld)
{
	const Grid& g = m_grid;
	const int G = Grid::kGhost;
	double* F = fld.data() + g.idx(0, 0, 0);
#pragma omp parallel if (m_impl->parallel)
	for (int a = 0; a < g.dim; ++a)
	{
		const AxisLoop L = axisLoop(g, a);
		const bool per = m_impl->periodic[a];
		const int na = L.na;
#pragma omp for collapse(2) schedule(static)
		for (int oc = L.c0; oc < L.c1; ++oc)
			for (int ob = L.b0; ob < L.b1; ++ob)
			{
				double* P = F + ob * L.sb + oc * L.sc;
				const std::ptrdiff_t sa = L.sa;
				for (int m = 1; m <= G; ++m)
				{
					P[-m * sa] = per ? P[(na - m) * sa] : P[(m - 1) * sa];
					P[(na - 1 + m) * sa] = per ? P[(m - 1) * sa] : P[(na - m) * sa];
				}
			}
	}
}

void Solver::applyBoundaryConditions(double t)
{
	evaluateInflow(t);
	if (m_impl->hasOutflow)
	{
		// outflow boundary values as they are in the field now
		const Grid& g = m_grid;
		for (int f = 0; f < 2 * g.dim; ++f)
			if (m_def.bc[f].type == BcType::Outflow)
			{
				const int a = f / 2, ib = f % 2 == 0 ? 0 : (a == 0 ? g.nx : (a == 1 ? g.ny : g.nz));
				const Field& F = a == 0 ? m_u : (a == 1 ? m_v : m_w);
				for (int q2 = 0; q2 < m_impl->n2[f]; ++q2)
					for (int q1 = 0; q1 < m_impl->n1[f]; ++q1)
					{
						const std::ptrdiff_t c = (a == 0) ? g.idx(ib, q1, q2) : (a == 1 ? g.idx(q1, ib, q2) : g.idx(q1, q2, ib));
						m_impl->bn[f][std::size_t(q1) + std::size_t(m_impl->n1[f]) * q2] = F.data()[c];
					}
			}
		correctOutflowFlux();
	}
	fillVelocityGhosts(t);
	fillScalarGhosts(m_p);
	fillScalarGhosts(m_nuT);
}

}  // namespace wb::fluid
