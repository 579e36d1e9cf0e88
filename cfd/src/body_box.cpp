// windborne cfd: the flow box of one body (see body_box.h, cfd_model.h, docs/models/cfd.md).
#include "body_box.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <sstream>

#include "windborne/cfd/aitken.h"
#include "windborne/errors.h"
#include "windborne/fluid/errors.h"

namespace wb::cfd {

namespace {

std::string num(double x)
{
	return shownNumber(x);
}

std::string vec(const btVector3& v)
{
	return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")";
}

fluid::Vec3 toVec3(const btVector3& v)
{
	return {v.x(), v.y(), v.z()};
}

double comp(const btVector3& v, int a)
{
	return a == 0 ? v.x() : (a == 1 ? v.y() : v.z());
}

// how many cells a box size of `lengths` reference lengths is at n cells per length; refuses a size
// that is not a whole number of cells
int wholeCells(const char* axis, double lengths, int n)
{
	const double cells = lengths * n;
	if (!(std::fabs(cells - std::round(cells)) <= 1e-6) || std::round(cells) < 2)
		throw InputError(std::string("--box = ") + num(lengths) + " (along " + axis + ", in body lengths) is out of range at " +
		                 "--cells-per-length = " + std::to_string(n) + ": must be a whole number of at least 2 cells (" +
		                 num(lengths) + " x " + std::to_string(n) + " = " + num(cells) + ")");
	return int(std::round(cells));
}

// The potential-flow added mass of the body's broadside translation [kg]: a sphere's rho V / 2;
// a plate or box as the strip of its two largest extents, chord b < span a, (pi/4) rho b^2 a (for a
// square plate about 1.6 times the exact value, so the estimate errs towards the implicit coupling)
double potentialAddedMass(const BodyShape& shape, double rho)
{
	if (shape.kind == ShapeKind::Sphere) return 0.5 * rho * shape.volume();
	double e[3] = {shape.extent_P.x(), shape.extent_P.y(), shape.extent_P.z()};
	std::sort(e, e + 3);
	return 0.25 * 3.14159265358979323846 * rho * e[1] * e[1] * e[2];
}

}  // namespace

CfdAeroModel::Box::Box(const CfdModelDef& d, const AeroBodyDef& b)
	: def(d), body(b), dim(d.dim), L(b.shape.referenceLength()), h(L / d.cells_per_length),
	  span(d.dim == 2 ? b.shape.extent_P.z() : 1.0)
{
	const btVector3& e = b.shape.extent_P;
	if (dim == 2 && b.shape.kind == ShapeKind::Sphere)
		throw InputError("--cfd-dim = 2 cannot hold " + b.name + ", a sphere: a 2D strip of a sphere does not exist "
		                 "(use --cfd-dim 3)");
	// the explicit coupling diverges where the fluid moving with the body outweighs it (section 2 of
	// docs/models/cfd.md): refused once the potential-flow added mass alone reaches the body's mass
	if (def.coupling == Coupling::Explicit && b.mass > 0)
	{
		const double ma = potentialAddedMass(b.shape, b.air_density);
		if (ma >= b.mass)
			throw InputError("--coupling = explicit is out of range for " + b.name + ": its added mass (about " + num(ma) +
			                 " kg) is " + num(ma / b.mass) + " times its mass (" + num(b.mass) +
			                 " kg), and the explicit coupling diverges from 1 on: use --coupling implicit");
	}
	// the body's bounding radius in the grid's plane(s), plus the markers' kernel and a cell
	radius = 0.5 * (dim == 3 ? e.length() : std::sqrt(e.x() * e.x() + e.y() * e.y()));
	t0 = b.t;
	wind = b.wind;
	lastV = b.state.v_WP;
	lastW = b.state.w_WP;
	gravity = b.gravity_W.length();

	const bool following = def.box_mode == BoxMode::Following;
	const btVector3 x0 = b.state.x_WP;
	// the wind at the start and the reference speed of the tracking
	btVector3 U0(0, 0, 0);
	if (wind) U0 = wind->velocityAt(t0, x0);
	const double g0 = b.gravity_W.length();
	const btVector3 V0 = following && !def.box_starts_at_rest ? b.state.v_WP : btVector3(0, 0, 0);
	// the wind relative to the body (what the box sees once it follows the body)
	const btVector3 rel = U0 - b.state.v_WP;

	// the outflow face: downstream of the relative wind, x-max unless the body falls through still
	// air (then y-max); the body starts a third of the box from the inflow face, centred across
	outflowAxis = rel.x() > 0 && rel.x() >= 0.5 * std::sqrt(g0 * L) ? 0 : 1;
	if (def.anchor)
		anchor = *def.anchor * L;
	else
	{
		anchor = 0.5 * def.box * L;
		anchor[outflowAxis] = def.box[outflowAxis] * L / 3.0;
	}
	// the grid: the frame origin at the anchor
	fluid::GridDef& g = sdef.grid;
	g.dim = dim;
	const int n = d.cells_per_length;
	g.nx = wholeCells("x", d.box.x(), n);
	g.ny = wholeCells("y", d.box.y(), n);
	g.lx = d.box.x() * L;
	g.ly = d.box.y() * L;
	if (dim == 3)
	{
		g.nz = wholeCells("z", d.box.z(), n);
		g.lz = d.box.z() * L;
	}
	else
	{
		g.nz = 1;
		g.lz = 1.0;  // per unit span
	}
	g.origin_F = following ? fluid::Vec3{-anchor.x(), -anchor.y(), dim == 3 ? -anchor.z() : 0.0} : fluid::Vec3{0, 0, 0};
	sdef.nu = def.kinematic_viscosity;
	sdef.rho = b.air_density;  // the loads of a substep are scaled by its air density relative to this
	sdef.advection = def.advection;
	sdef.implicit_viscosity = def.implicit_viscosity;
	sdef.cfl = def.cfl;
	sdef.threads = def.threads;
	sdef.fft_measure = def.fft_measure;

	if (following)
	{
		for (int a = 0; a < dim; ++a)
		{
			const double lo = comp(anchor, a), hi = comp(def.box, a) * L - lo;
			if (!(lo - radius - 2.5 * h > 0 && hi - radius - 2.5 * h > 0))
				throw InputError("--box = " + vec(def.box) + " (body lengths) is out of range for " + b.name + ": along " +
				                 std::string(1, "xyz"[a]) + " the body (bounding radius " + num(radius) +
				                 " m) and its markers' kernel (2.5 cells) do not fit between the anchor and the box faces (" +
				                 num(lo) + " m and " + num(hi) + " m): enlarge the box or move the anchor");
		}
		const double uRef = std::max({U0.length(), rel.length(), std::sqrt(g0 * L)});
		follow.follow_time = def.follow_time > 0 ? def.follow_time : (uRef > 0 ? L / uRef : 1.0);
		follow.dim = dim;
		follow.ground = def.ground;
		follow.brake_height = 0.5 * anchor.y();
		// a grounded box lifts off only when the body climbs halfway from its anchor to the box's top
		follow.liftoff_height = 0.5 * (def.box.y() * L - anchor.y());
		sdef.frame.velocity_W = toVec3(V0);
		sdef.frame_position_W = {x0.x(), x0.y(), dim == 3 ? x0.z() : 0.0};
		if (def.ground)
		{
			if (x0.y() - radius - 2.5 * h <= 0)
				throw InputError(b.name + " starts at y = " + num(x0.y()) + " m: its bounding radius " + num(radius) +
				                 " m and the markers' kernel (2.5 cells) reach below the ground y = 0");
			if (x0.y() - anchor.y() <= 0)
			{
				// low start: the box stands on the ground from the beginning
				onGround = true;
				sdef.frame_position_W.y() = anchor.y();
				sdef.frame.velocity_W.y() = 0.0;
				if (x0.y() + radius + 2.5 * h >= def.box.y() * L)
					throw InputError("--box = " + vec(def.box) + " (body lengths) is out of range for " + b.name +
					                 ": standing on the ground, its height " + num(def.box.y() * L) + " m does not reach above the body at y = " +
					                 num(x0.y()) + " m with its bounding radius and kernel");
			}
		}
	}
	else
	{
		sdef.frame_position_W = toVec3(def.box_origin_W);
		if (dim == 2) sdef.frame_position_W.z() = 0.0;
	}

	// faces
	for (auto& bc : sdef.bc)
		bc.type = following ? fluid::BcType::FarField : fluid::BcType::Wall;
	if (following)
	{
		const int out = outflowAxis == 0 ? int(fluid::Face::XMax) : int(fluid::Face::YMax);
		const int in = outflowAxis == 0 ? int(fluid::Face::XMin) : int(fluid::Face::YMin);
		sdef.bc[out].type = fluid::BcType::Outflow;
		sdef.bc[in].type = fluid::BcType::Inflow;
		for (auto& bc : sdef.bc)
			if (bc.type == fluid::BcType::Inflow || bc.type == fluid::BcType::FarField)
				bc.inflow_plane = [this](fluid::InflowPlane& p) { fillPlane(p); };
		freeBottom = sdef.bc[int(fluid::Face::YMin)];
		if (onGround)
		{
			sdef.bc[int(fluid::Face::YMin)].type = fluid::BcType::Wall;
			sdef.bc[int(fluid::Face::YMin)].inflow_plane = nullptr;
		}
	}
	buildSolver();
	sampleInitialField();
}

void CfdAeroModel::Box::buildSolver()
{
	solver = std::make_unique<fluid::Solver>(sdef);
	if (def.les != fluid::SgsModel::None)
	{
		fluid::LesDef les;
		les.model = def.les;
		fluid::attachLes(*solver, les);
	}
	fluid::IbmParams ip;
	ip.iterations = def.ibm_iterations;
	ibm = std::make_unique<fluid::ImmersedBoundary>(fluid::makeImmersedBoundary(*solver, ip));
	fluid::BodyDef bd;
	bd.name = body.name;
	const btVector3& e = body.shape.extent_P;
	switch (body.shape.kind)
	{
	case ShapeKind::Plate:
		bd.shape.kind = fluid::ShapeKind::Plate;
		bd.shape.size = Eigen::Vector3d(e.x(), e.y(), dim == 3 ? e.z() : 1.0);
		break;
	case ShapeKind::Box:
		bd.shape.kind = fluid::ShapeKind::Box;
		bd.shape.size = Eigen::Vector3d(e.x(), e.y(), dim == 3 ? e.z() : 1.0);
		break;
	case ShapeKind::Sphere:
		bd.shape.kind = fluid::ShapeKind::Sphere;
		bd.shape.radius = body.shape.radius();
		break;
	}
	bd.shape.retraction = def.retraction * h;
	bd.shape.wall = def.wall;
	// a closed body at least one marker spacing (one cell) thick holds resolvable fluid
	const bool closed = body.shape.kind != ShapeKind::Plate || e.y() >= h;
	bd.internal = def.internal_fluid ? *def.internal_fluid
	                                 : (closed ? fluid::InternalFluid::Integrated : fluid::InternalFluid::Rigid);
	bd.state = rigidState(body.state, body.state.v_WP, body.state.w_WP);
	try
	{
		ibmId = ibm->addBody(bd);
	}
	catch (const fluid::InputError& err)
	{
		throw InputError(body.name + " does not fit in its flow box: " + err.what());
	}
	fluid::attachToSolver(*solver, *ibm);
}

void CfdAeroModel::Box::fillPlane(fluid::InflowPlane& p) const
{
	const int f = int(p.face), a = f / 2, side = f % 2;
	const int t1 = a == 0 ? 1 : 0, t2 = a == 2 ? 1 : 2;
	const fluid::GridDef& g = sdef.grid;
	// where the box is at the plane's time: constant acceleration from the start of the step (the
	// solver calls this from its constructor too, before `solver` is set: then t = 0 and the
	// definition's frame)
	const double ts = solver ? solver->time() : 0.0, tau = p.t - ts;
	const fluid::FrameMotion m = solver ? solver->frameMotion(ts) : sdef.frame;
	const fluid::Vec3 X0 = solver ? solver->framePosition_W() : sdef.frame_position_W;
	const fluid::Vec3 X{X0.x() + m.velocity_W.x() * tau + 0.5 * m.acceleration_W.x() * tau * tau,
	                    X0.y() + m.velocity_W.y() * tau + 0.5 * m.acceleration_W.y() * tau * tau,
	                    X0.z() + m.velocity_W.z() * tau + 0.5 * m.acceleration_W.z() * tau * tau};
	const double lo[3] = {g.origin_F.x(), g.origin_F.y(), g.origin_F.z()}, len[3] = {g.lx, g.ly, g.lz};
	const double normal = lo[a] + side * len[a];
	const std::size_t np = std::size_t(p.n1) * p.n2;
	if (!wind)
	{
		std::fill(p.un, p.un + np, 0.0);
		std::fill(p.ut1, p.ut1 + np, 0.0);
		std::fill(p.ut2, p.ut2 + np, 0.0);
		return;
	}
	thread_local std::vector<btVector3> xs, us;
	xs.resize(np);
	us.resize(np);
	const double Xw[3] = {X.x(), X.y(), X.z()};
	for (int q2 = 0; q2 < p.n2; ++q2)
		for (int q1 = 0; q1 < p.n1; ++q1)
		{
			double x[3];
			x[a] = normal;
			x[t1] = p.c1[q1];
			x[t2] = p.c2[q2];
			btVector3& w = xs[std::size_t(q1) + std::size_t(p.n1) * q2];
			w.setValue(Xw[0] + x[0], Xw[1] + x[1], dim == 3 ? Xw[2] + x[2] : 0.0);
		}
	wind->velocity(p.t + t0, xs.data(), us.data(), np);
	for (std::size_t q = 0; q < np; ++q)
	{
		p.un[q] = comp(us[q], a);
		p.ut1[q] = comp(us[q], t1);
		p.ut2[q] = comp(us[q], t2);
	}
}

void CfdAeroModel::Box::sampleInitialField()
{
	fluid::Solver& s = *solver;
	const fluid::Grid& g = s.grid();
	const fluid::Vec3 X = s.framePosition_W(), V = s.frameVelocity_W();
	const double Vc[3] = {V.x(), V.y(), V.z()};
	fluid::Field* comps[3] = {&s.u(), &s.v(), &s.w()};
	for (int c = 0; c < dim; ++c)
	{
		fluid::Field& F = *comps[c];
		if (!wind)
		{
			F.fill(-Vc[c]);
			continue;
		}
		// the component at its own face positions (the last face of an axis included)
		const int ni = g.nx + (c == 0), nj = g.ny + (c == 1), nk = g.nz + (c == 2 && dim == 3);
		std::vector<btVector3> xs(std::size_t(ni) * nj * nk), us(xs.size());
		std::size_t q = 0;
		for (int k = 0; k < nk; ++k)
			for (int j = 0; j < nj; ++j)
				for (int i = 0; i < ni; ++i)
				{
					const double x = c == 0 ? g.xf(i) : g.xc(i), y = c == 1 ? g.yf(j) : g.yc(j), z = c == 2 ? g.zf(k) : g.zc(k);
					xs[q++].setValue(X.x() + x, X.y() + y, dim == 3 ? X.z() + z : 0.0);
				}
		wind->velocity(t0, xs.data(), us.data(), xs.size());
		q = 0;
		for (int k = 0; k < nk; ++k)
			for (int j = 0; j < nj; ++j)
				for (int i = 0; i < ni; ++i)
					F(i, j, k) = comp(us[q++], c) - Vc[c];
	}
	s.applyBoundaryConditions();
	s.projectInitial();
}

void CfdAeroModel::Box::liftOff()
{
	solver->setBoundary(fluid::Face::YMin, freeBottom);
}

void CfdAeroModel::Box::putGroundWall()
{
	fluid::BoundaryDef ground;
	ground.type = fluid::BcType::Wall;
	ground.wall_velocity_W = {0.0, 0.0, 0.0};
	solver->setBoundary(fluid::Face::YMin, ground);
}

fluid::RigidState CfdAeroModel::Box::rigidState(const BodyState& s, const btVector3& v, const btVector3& w) const
{
	fluid::RigidState r;
	const fluid::Vec3 X = solver ? solver->framePosition_W() : sdef.frame_position_W;
	r.p_GB = Eigen::Vector3d(s.x_WP.x() - X.x(), s.x_WP.y() - X.y(), dim == 3 ? s.x_WP.z() - X.z() : 0.0);
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j)
			r.R_WB(i, j) = s.R_WP[i][j];
	r.v_WB = Eigen::Vector3d(v.x(), v.y(), dim == 3 ? v.z() : 0.0);
	r.w_WB = dim == 3 ? Eigen::Vector3d(w.x(), w.y(), w.z()) : Eigen::Vector3d(0.0, 0.0, w.z());
	if (dim == 2)
	{
		// a planar body turns about +Z only: clear the round-off Bullet's integration may leave
		r.R_WB(2, 0) = r.R_WB(2, 1) = r.R_WB(0, 2) = r.R_WB(1, 2) = 0.0;
		r.R_WB(2, 2) = 1.0;
	}
	return r;
}

std::string CfdAeroModel::Box::where(double t) const
{
	const fluid::Grid& g = solver->grid();
	const fluid::Vec3 X = solver->framePosition_W();
	const btVector3 lo(X.x() + g.origin_F.x(), X.y() + g.origin_F.y(), X.z() + g.origin_F.z());
	const btVector3 hi = lo + btVector3(g.lx, g.ly, dim == 3 ? g.lz : 0.0);
	return body.name + " at t = " + num(t) + " s, flow box [" + num(lo.x()) + ", " + num(hi.x()) + "] x [" + num(lo.y()) +
	       ", " + num(hi.y()) + "]" + (dim == 3 ? " x [" + num(lo.z()) + ", " + num(hi.z()) + "]" : std::string()) + " m";
}

void CfdAeroModel::Box::checkInside(const BodyState& s, double t) const
{
	const fluid::Grid& g = solver->grid();
	const fluid::Vec3 X = solver->framePosition_W();
	const double lo[3] = {X.x() + g.origin_F.x(), X.y() + g.origin_F.y(), X.z() + g.origin_F.z()};
	const double len[3] = {g.lx, g.ly, g.lz};
	const btVector3 half = 0.5 * body.shape.extent_P;
	for (int a = 0; a < dim; ++a)
	{
		// the body's half-size along the axis at its orientation, and the room its markers' kernel
		// needs at an open face (none at a wall: the body may touch the ground or a container)
		double d = body.shape.radius();
		if (body.shape.kind != ShapeKind::Sphere)
			d = half.x() * std::fabs(s.R_WP[a][0]) + half.y() * std::fabs(s.R_WP[a][1]) +
			    (dim == 3 ? half.z() * std::fabs(s.R_WP[a][2]) : 0.0);
		const auto open = [&](int face) { return solver->def().bc[face].type != fluid::BcType::Wall; };
		double mLo = open(2 * a) ? 2.5 * h : 0.0;
		const double mHi = open(2 * a + 1) ? 2.5 * h : 0.0;
		// a box within a few cells of the ground is landing or has just lifted off: below its bottom
		// lies the ground, which Bullet's contact keeps the body above, so the bottom is as good as
		// the wall; and Bullet finds a contact only after the body has crossed the ground plane (by
		// up to one step of its motion), so the body may reach half a cell below it
		double below = 0.0;
		if (a == 1 && follow.ground && def.box_mode == BoxMode::Following && lo[1] < 3.0 * h)
		{
			mLo = 0.0;
			below = 0.5 * h;
		}
		const double x = comp(s.x_WP, a);
		if (x - d - mLo < lo[a] - below || x + d + mHi > lo[a] + len[a])
			throw SimulationError(where(t) + ": the body (centroid " + vec(s.x_WP) + " m, half-size " + num(d) + " m along " +
			                      std::string(1, "xyz"[a]) + ", with its markers' kernel of 2.5 cells at an open face) leaves the box" +
			                      (def.box_mode == BoxMode::Following
			                           ? ", and the box cannot follow it there (against the ground, or faster than its tracking "
			                             "time of " + num(follow.follow_time) + " s): enlarge the box"
			                           : ": the flow box is fixed; enlarge it"));
	}
}

AeroLoad CfdAeroModel::Box::stepFluid(const AeroContext& ctx, const BodyState& s, const btVector3& v, const btVector3& w,
                                      const fluid::FrameMotion& motion, CfdStats& stats)
{
	fluid::Solver& sv = *solver;
	sv.setFrameMotion(motion);
	try
	{
		ibm->updateBody(ibmId, rigidState(s, v, w));
	}
	catch (const fluid::InputError& e)
	{
		throw SimulationError(where(ctx.t) + ": " + e.what());
	}
	// sub-cycles: equal fluid steps no longer than the fluid's step at the CFL number
	const double stable = sv.adaptiveDt();
	const int k = std::max(1, int(std::ceil(ctx.dt / stable * (1.0 - 1e-12))));
	const double dtf = ctx.dt / k;
	Eigen::Vector3d F = Eigen::Vector3d::Zero(), M = Eigen::Vector3d::Zero();
	for (int j = 0; j < k; ++j)
	{
		try
		{
			sv.step(dtf);
		}
		catch (const fluid::SolverError& e)
		{
			throw SimulationError(where(ctx.t) + ": the flow solver stopped: " + e.what());
		}
		catch (const fluid::InputError& e)
		{
			throw SimulationError(where(ctx.t) + ": the flow step of " + num(dtf) + " s was refused: " + e.what() +
			                      " (reduce the time step)");
		}
		const fluid::BodyLoads& Ld = ibm->loads(ibmId);
		F += Ld.F_W * dtf;
		M += Ld.M_W * dtf;
		++stats.fluid_steps;
		stats.cell_steps += double(sv.grid().cells());
	}
	// step-mean load, scaled by the air density and (2D) the span; plus the buoyancy
	const double scale = ctx.air_density / sdef.rho * span / ctx.dt;
	AeroLoad out;
	out.F_W = btVector3(F.x(), F.y(), F.z()) * scale - ctx.air_density * body.shape.volume() * ctx.gravity_W;
	out.M_W = btVector3(M.x(), M.y(), M.z()) * scale;
	if (dim == 2)
	{
		out.F_W.setZ(0.0);
		out.M_W.setX(0.0);
		out.M_W.setY(0.0);
	}
	return out;
}

AeroLoad CfdAeroModel::Box::advance(const AeroContext& ctx, const AeroBody& b, CfdStats& stats)
{
	fluid::Solver& sv = *solver;
	wind = ctx.wind;
	const double tFluid = sv.time() + t0;
	if (!(std::fabs(tFluid - ctx.t) <= 1e-9 * std::max(1.0, std::fabs(ctx.t))))
		throw SimulationError(body.name + ": the substep starts at t = " + num(ctx.t) + " s but its flow is at t = " +
		                      num(tFluid) + " s (every substep of the world must reach the model, in order)");
	const BodyState& s = b.state;
	checkInside(s, ctx.t);
	lastV = s.v_WP;
	lastW = s.w_WP;
	gravity = ctx.gravity_W.length();

	// the box's motion over the substep
	fluid::FrameMotion motion = sv.frameMotion(sv.time());
	bool land = false;
	if (def.box_mode == BoxMode::Following)
	{
		const fluid::Grid& g = sv.grid();
		const fluid::Vec3 X = sv.framePosition_W(), V = motion.velocity_W;
		FollowerVec e{s.x_WP.x() - X.x(), s.x_WP.y() - X.y(), dim == 3 ? s.x_WP.z() - X.z() : 0.0};
		const FollowerVec vb{s.v_WP.x(), s.v_WP.y(), dim == 3 ? s.v_WP.z() : 0.0};
		const FollowerVec Vv{V.x(), V.y(), V.z()};
		const double Y = X.y() + g.origin_F.y();
		const FollowPlan plan = planFollow(follow, e, vb, Vv, Y, braking, onGround, ctx.dt);
		motion.acceleration_W = {plan.acceleration.x, plan.acceleration.y, plan.acceleration.z};
		if (plan.liftoff)
		{
			// the body climbs away from the ground: the bottom is a far-field face again
			onGround = false;
			liftOff();
		}
		if (onGround) motion.velocity_W.y() = 0.0;
		land = plan.land;
	}

	AeroLoad load;
	if (def.coupling == Coupling::Explicit)
		load = stepFluid(ctx, s, s.v_WP, s.w_WP, motion, stats);
	else
	{
		// sub-iterations from a snapshot: the body moves at its predicted end-of-substep velocities
		const std::string snap = sv.saveState();
		Aitken<6> aitken(def.relaxation);
		std::array<double, 6> x = {lastF.x(), lastF.y(), lastF.z(), lastM.x() / L, lastM.y() / L, lastM.z() / L};
		const double mg = (b.mass.inv_mass > 0 ? 1.0 / b.mass.inv_mass : 0.0) * ctx.gravity_W.length();
		bool converged = false;
		double rel = 0.0;
		int it = 0;
		for (; it < def.max_iterations && !converged; ++it)
		{
			if (it > 0) sv.restoreState(snap);
			const btVector3 Fk(x[0], x[1], x[2]), Mk(x[3] * L, x[4] * L, x[5] * L);
			btVector3 v1, w1;
			predictFreeVelocities(s.v_WP, s.w_WP, s.R_WP, b.mass, Fk, Mk, ctx.gravity_W, ctx.dt, v1, w1);
			load = stepFluid(ctx, s, v1, w1, motion, stats);
			const std::array<double, 6> g = {load.F_W.x(), load.F_W.y(), load.F_W.z(),
			                                 load.M_W.x() / L, load.M_W.y() / L, load.M_W.z() / L};
			std::array<double, 6> r;
			double rn = 0.0, gn = 0.0;
			for (int q = 0; q < 6; ++q)
			{
				r[q] = g[q] - x[q];
				rn += r[q] * r[q];
				gn += g[q] * g[q];
			}
			rel = std::sqrt(rn) / (std::sqrt(gn) + mg + 1e-300);
			converged = rel <= def.tolerance;
			if (!converged) x = aitken.next(x, r);
		}
		stats.iterations += it;
		stats.max_iterations_used = std::max(stats.max_iterations_used, it);
		if (!converged)
			throw SimulationError(where(ctx.t) + ": the implicit coupling did not converge in " + std::to_string(it) +
			                      " sub-iterations (relative load change " + num(rel) + " > tolerance " + num(def.tolerance) +
			                      "): reduce the time step or raise the iterations");
	}
	lastF = load.F_W;
	lastM = load.M_W;
	if (land)
	{
		// the box is on the ground: bottom exactly at y = 0, at rest vertically, the bottom a wall
		fluid::Vec3 X = sv.framePosition_W();
		X.y() = -sv.grid().origin_F.y();
		sv.setFramePosition(X);
		fluid::FrameMotion m = sv.frameMotion(sv.time());
		m.velocity_W.y() = 0.0;
		m.acceleration_W.y() = 0.0;
		sv.setFrameMotion(m);
		onGround = true;
		braking = false;
		putGroundWall();
	}
	return load;
}

double CfdAeroModel::Box::preferredStep() const
{
	// the flow's CFL step, the step in which the body's surface moves by at most cfl cells relative
	// to the box, and the step in which gravity alone would move it by that much from rest (a body
	// at rest in still fluid gets a finite first step)
	const fluid::Vec3 V = solver->frameVelocity_W();
	const btVector3 vRel = lastV - btVector3(V.x(), V.y(), V.z());
	const double speed = vRel.length() + lastW.length() * radius;
	double dt = solver->adaptiveDt();
	if (speed > 0) dt = std::min(dt, def.cfl * h / speed);
	if (gravity > 0) dt = std::min(dt, std::sqrt(2.0 * def.cfl * h / gravity));
	return dt;
}

namespace {
template <class T>
void put(std::string& s, const T& v)
{
	s.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
T get(const std::string& s, std::size_t& pos, const std::string& what)
{
	if (pos + sizeof(T) > s.size()) throw InputError(what + " is truncated");
	T v;
	std::memcpy(&v, s.data() + pos, sizeof(T));
	pos += sizeof(T);
	return v;
}
}  // namespace

std::string CfdAeroModel::Box::save() const
{
	std::string s;
	put<std::uint8_t>(s, braking ? 1 : 0);
	put<std::uint8_t>(s, onGround ? 1 : 0);
	put<std::int32_t>(s, outflowAxis);
	for (int q = 0; q < 3; ++q) put(s, lastF[q]);
	for (int q = 0; q < 3; ++q) put(s, lastM[q]);
	for (int q = 0; q < 3; ++q) put(s, lastV[q]);
	for (int q = 0; q < 3; ++q) put(s, lastW[q]);
	put(s, gravity);
	put(s, t0);
	s += solver->saveState();
	return s;
}

void CfdAeroModel::Box::load(const std::string& bytes)
{
	const std::string what = "the cfd state of " + body.name;
	std::size_t pos = 0;
	const bool br = get<std::uint8_t>(bytes, pos, what) != 0;
	const bool og = get<std::uint8_t>(bytes, pos, what) != 0;
	const int axis = get<std::int32_t>(bytes, pos, what);
	if (axis != outflowAxis)
		throw InputError(what + " has its outflow on the " + std::string(axis == 0 ? "x" : "y") +
		                 "-max face, this set-up on the " + std::string(outflowAxis == 0 ? "x" : "y") +
		                 "-max face: restart with the set-up of the first run");
	btVector3 F, M;
	for (int q = 0; q < 3; ++q) F[q] = get<double>(bytes, pos, what);
	for (int q = 0; q < 3; ++q) M[q] = get<double>(bytes, pos, what);
	btVector3 v, w;
	for (int q = 0; q < 3; ++q) v[q] = get<double>(bytes, pos, what);
	for (int q = 0; q < 3; ++q) w[q] = get<double>(bytes, pos, what);
	const double g = get<double>(bytes, pos, what);
	const double tStart = get<double>(bytes, pos, what);
	if (og && !onGround) putGroundWall();
	if (!og && onGround) liftOff();
	try
	{
		solver->restoreState(bytes.substr(pos), what);
	}
	catch (const fluid::InputError& e)
	{
		throw InputError(std::string(e.what()) + ": restart with the set-up of the first run");
	}
	braking = br;
	onGround = og;
	lastF = F;
	lastM = M;
	lastV = v;
	lastW = w;
	gravity = g;
	t0 = tStart;
}

CfdBox CfdAeroModel::Box::info() const
{
	CfdBox b;
	b.id = body.id;
	b.solver = solver.get();
	b.ibm = ibm.get();
	b.ibm_body = ibmId;
	b.reference_length = L;
	b.span = span;
	b.ground = onGround || def.box_mode == BoxMode::Fixed;
	return b;
}

}  // namespace wb::cfd
