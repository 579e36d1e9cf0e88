// Tests of fluid/src/ibm.cpp and fluid/src/bodies.cpp that need no flow solver: delta kernels,
// marker sets, rigid kinematics, and the forcing operator on hand-made staggered fields.
#include "windborne/fluid/ibm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using namespace wb::fluid;

namespace {

const double kPi = 3.14159265358979323846;

// a periodic 3D (or 2D) MAC-like scalar array per component, for driving the forcing directly
struct Box
{
	int dim, n[3];
	double h;
	std::vector<double> comp[3];
	std::array<ComponentView, 3> views;

	Box(int dim_, int nx, int ny, int nz, double h_) : dim(dim_), n{nx, ny, dim_ == 3 ? nz : 1}, h(h_)
	{
		for (int c = 0; c < 3; ++c)
		{
			comp[c].assign(std::size_t(n[0]) * n[1] * n[2], 0.0);
			ComponentView& v = views[c];
			v.data = comp[c].data();
			v.stride = {1, n[0], long(n[0]) * n[1]};
			for (int d = 0; d < 3; ++d)
			{
				v.lo[d] = 0;
				v.hi[d] = n[d];
				v.periodic[d] = d < dim;
				v.x0[d] = (d == c ? 0.0 : 0.5) * h;
			}
		}
	}
	ImmersedBoundary ibm(const IbmParams& p = IbmParams()) const
	{
		return ImmersedBoundary(dim, Eigen::Vector3d::Constant(h), Eigen::Vector3d::Zero(),
		                        Eigen::Vector3d(n[0] * h, n[1] * h, n[2] * h), {true, true, dim == 3}, p);
	}
	double momentum(int c) const
	{
		double s = 0.0;
		for (double x : comp[c])
			s += x;
		return s * std::pow(h, dim);
	}
};

}  // namespace

// Roma et al. (1999), Peskin (2002) and hat kernels: discrete partition of unity, zero first
// moment and the sum-of-squares condition (1/2 for Roma, 3/8 for Peskin 4-point; the hat kernel
// has (1 - f)^2 + f^2 at fractional offset f, which is why it is not translation invariant).
TEST(DeltaKernel, PartitionOfUnityAndFirstMoment)
{
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> uni(-3.0, 3.0);
	for (DeltaKernel k : {DeltaKernel::Roma3, DeltaKernel::Peskin4, DeltaKernel::Hat2})
		for (int trial = 0; trial < 200; ++trial)
		{
			const double r = uni(rng);
			double s0 = 0.0, s1 = 0.0, s2 = 0.0;
			for (int j = -6; j <= 6; ++j)
			{
				const double phi = deltaKernel1d(k, r - j);
				EXPECT_GE(phi, 0.0);
				s0 += phi;
				s1 += (r - j) * phi;
				s2 += phi * phi;
			}
			EXPECT_NEAR(s0, 1.0, 1e-14);
			EXPECT_NEAR(s1, 0.0, 1e-14);
			// Roma: sum phi^2 = 1/2 (Roma et al. 1999 Eq. 3.7); Peskin 4-point: 3/8
			const double f = r - std::floor(r);
			const double s2Expected =
			    k == DeltaKernel::Roma3 ? 0.5 : (k == DeltaKernel::Peskin4 ? 0.375 : (1.0 - f) * (1.0 - f) + f * f);
			EXPECT_NEAR(s2, s2Expected, 1e-13);
		}
	EXPECT_DOUBLE_EQ(kernelSupport(DeltaKernel::Hat2), 1.0);
	EXPECT_DOUBLE_EQ(deltaKernel1d(DeltaKernel::Hat2, 1.0), 0.0);
	EXPECT_DOUBLE_EQ(deltaKernel1d(DeltaKernel::Hat2, -0.25), 0.75);
	EXPECT_DOUBLE_EQ(deltaKernel1d(DeltaKernel::Roma3, 1.5), 0.0);
	EXPECT_DOUBLE_EQ(deltaKernel1d(DeltaKernel::Peskin4, 2.0), 0.0);
	EXPECT_DOUBLE_EQ(deltaKernel1d(DeltaKernel::Roma3, 0.0), 2.0 / 3.0);
	EXPECT_DOUBLE_EQ(deltaKernel1d(DeltaKernel::Peskin4, 0.0), 0.5);
}

// marker volumes add up to area * h, marker centroid at the body centre, markers on the surface
TEST(Markers, SurfaceAreasAndPlacement)
{
	const double h = 0.05;
	ShapeDef sphere;
	sphere.kind = ShapeKind::Sphere;
	sphere.radius = 0.4;
	auto ms = generateMarkers(sphere, 3, h, h);
	double vol = 0.0;
	Eigen::Vector3d c = Eigen::Vector3d::Zero();
	for (const Marker& m : ms)
	{
		EXPECT_NEAR(m.r_B.norm(), 0.4, 1e-12);
		vol += m.volume;
		c += m.r_B;
	}
	EXPECT_NEAR(vol, 4.0 * kPi * 0.16 * h, 1e-12);
	EXPECT_LT(c.norm() / ms.size(), 1e-3);
	EXPECT_NEAR(double(ms.size()), 4.0 * kPi * 0.16 / (h * h), 1.0);

	ShapeDef plate;  // zero-thickness 1 x 0.5 m plate: one sheet in the body xz plane
	plate.size = Eigen::Vector3d(1.0, 0.0, 0.5);
	auto mp = generateMarkers(plate, 3, h, h);
	EXPECT_EQ(mp.size(), 20u * 10u);
	vol = 0.0;
	for (const Marker& m : mp)
	{
		EXPECT_EQ(m.r_B.y(), 0.0);
		EXPECT_LT(std::fabs(m.r_B.x()), 0.5);
		EXPECT_LT(std::fabs(m.r_B.z()), 0.25);
		vol += m.volume;
	}
	EXPECT_NEAR(vol, 0.5 * h, 1e-12);

	plate.retraction = 0.3 * h;  // a sheet pulls its edges in by the retraction
	auto mr = generateMarkers(plate, 3, h, h);
	double xmax = 0.0, zmax = 0.0;
	vol = 0.0;
	for (const Marker& m : mr)
	{
		xmax = std::max(xmax, std::fabs(m.r_B.x()));
		zmax = std::max(zmax, std::fabs(m.r_B.z()));
		vol += m.volume;
	}
	EXPECT_LT(xmax, 0.5 - 0.3 * h);
	EXPECT_LT(zmax, 0.25 - 0.3 * h);
	EXPECT_NEAR(vol, (1.0 - 0.6 * h) * (0.5 - 0.6 * h) * h, 1e-12);
	plate.retraction = 0.0;

	plate.size.y() = 0.2;  // resolved thickness: a closed box, area 2(0.5 + 0.2 + 0.1)
	auto mb = generateMarkers(plate, 3, h, h);
	vol = 0.0;
	for (const Marker& m : mb)
		vol += m.volume;
	EXPECT_NEAR(vol, 2.0 * (0.5 + 0.2 + 0.1) * h, 1e-12);

	ShapeDef circle;
	circle.kind = ShapeKind::Circle;
	circle.radius = 0.5;
	circle.retraction = 0.3 * h;
	auto mc = generateMarkers(circle, 2, h, h);
	vol = 0.0;
	for (const Marker& m : mc)
	{
		EXPECT_NEAR(m.r_B.norm(), 0.5 - 0.3 * h, 1e-12);
		vol += m.volume;
	}
	EXPECT_NEAR(vol, 2.0 * kPi * (0.5 - 0.3 * h) * h, 1e-12);

	ShapeDef strip;  // 2D zero-thickness strip of chord 1
	strip.size = Eigen::Vector3d(1.0, 0.0, 1.0);
	auto mst = generateMarkers(strip, 2, h, h);
	EXPECT_EQ(mst.size(), 20u);
}

// every marker carries the unit normal of the surface it sits on: radial on spheres and circles,
// the sheet normal (body y) on a zero-thickness plate, the face normal on a box, whose markers
// then lie on the face that normal points to
TEST(Markers, NormalsAreUnitAndNormalToTheirSurface)
{
	const double h = 0.05;
	ShapeDef sphere;
	sphere.kind = ShapeKind::Sphere;
	sphere.radius = 0.4;
	for (const Marker& m : generateMarkers(sphere, 3, h, h))
		EXPECT_NEAR((m.n_B - m.r_B / 0.4).norm(), 0.0, 1e-12);
	ShapeDef circle;
	circle.kind = ShapeKind::Circle;
	circle.radius = 0.5;
	for (const Marker& m : generateMarkers(circle, 2, h, h))
		EXPECT_NEAR((m.n_B - m.r_B / 0.5).norm(), 0.0, 1e-12);
	ShapeDef plate;
	plate.size = Eigen::Vector3d(1.0, 0.0, 0.5);
	for (int dim : {2, 3})
		for (const Marker& m : generateMarkers(plate, dim, h, h))
			EXPECT_NEAR(std::fabs(m.n_B.y()), 1.0, 1e-15);
	ShapeDef box;
	box.kind = ShapeKind::Box;
	box.size = Eigen::Vector3d(0.6, 0.4, 0.3);
	for (int dim : {2, 3})
	{
		std::size_t count[3] = {0, 0, 0};
		for (const Marker& m : generateMarkers(box, dim, h, h))
		{
			EXPECT_NEAR(m.n_B.norm(), 1.0, 1e-15);
			int axis = 0;
			m.n_B.cwiseAbs().maxCoeff(&axis);
			EXPECT_NEAR(std::fabs(m.n_B[axis]), 1.0, 1e-15);
			EXPECT_NEAR(std::fabs(m.r_B[axis]), 0.5 * box.size[axis], 1e-12);
			++count[axis];
		}
		// 2D: the four edges of the 0.6 x 0.4 rectangle; 3D: the six faces
		EXPECT_EQ(count[0], dim == 2 ? 2u * 8u : 2u * 8u * 6u);
		EXPECT_EQ(count[1], dim == 2 ? 2u * 12u : 2u * 12u * 6u);
		EXPECT_EQ(count[2], dim == 2 ? 0u : 2u * 12u * 8u);
	}
}

TEST(Markers, BadShapesAreRejected)
{
	ShapeDef s;
	s.kind = ShapeKind::Sphere;
	EXPECT_THROW(generateMarkers(s, 2, 0.1, 0.1), InputError);
	s.kind = ShapeKind::Circle;
	EXPECT_THROW(generateMarkers(s, 3, 0.1, 0.1), InputError);
	s.radius = -1.0;
	EXPECT_THROW(generateMarkers(s, 2, 0.1, 0.1), InputError);
	s.radius = 0.5;
	s.retraction = 0.6;
	EXPECT_THROW(generateMarkers(s, 2, 0.1, 0.1), InputError);
	ShapeDef p;
	p.size.x() = std::nan("");
	EXPECT_THROW(generateMarkers(p, 3, 0.1, 0.1), InputError);
	try
	{
		ShapeDef q;
		q.size.z() = 0.0;
		generateMarkers(q, 3, 0.1, 0.1);
		FAIL();
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("span"), std::string::npos);
	}
}

// constant-velocity rigid motion: exact rotation about a fixed axis and translation relative to
// the frame; quaternion conversion normalises
TEST(RigidKinematics, AdvanceIsExact)
{
	RigidState s;
	s.p_GB = Eigen::Vector3d(1.0, 2.0, 3.0);
	s.v_WB = Eigen::Vector3d(4.0, 0.0, -1.0);
	s.w_WB = Eigen::Vector3d(0.0, 0.0, 2.0);
	const Eigen::Vector3d V(1.0, 0.0, 0.0);
	const RigidState a = advanceRigid(s, V, 0.25);
	EXPECT_NEAR((a.p_GB - Eigen::Vector3d(1.75, 2.0, 2.75)).norm(), 0.0, 1e-15);
	// rotation by 0.5 rad about +Z maps body x to (cos 0.5, sin 0.5, 0)
	EXPECT_NEAR(a.R_WB(0, 0), std::cos(0.5), 1e-15);
	EXPECT_NEAR(a.R_WB(1, 0), std::sin(0.5), 1e-15);
	const RigidState b = advanceRigid(advanceRigid(s, V, 0.1), V, 0.15);
	EXPECT_NEAR((b.R_WB - a.R_WB).norm(), 0.0, 1e-14);
	const Eigen::Matrix3d R = rotationFromQuaternion(2.0, 0.0, 0.0, 0.0);
	EXPECT_NEAR((R - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
	EXPECT_THROW(rotationFromQuaternion(0.0, 0.0, 0.0, 0.0), InputError);
}

// The multidirect iterations drive the slip at the markers down (here on a field without a
// projection: the forcing alone), and the momentum put into the field equals sum du dV exactly
// (partition of unity), so the reported force is the momentum the fluid received.
TEST(Forcing, MultidirectSlipDecreasesAndMomentumIsExact)
{
	for (DeltaKernel k : {DeltaKernel::Roma3, DeltaKernel::Peskin4, DeltaKernel::Hat2})
	{
		Box box(3, 24, 24, 24, 1.0 / 24.0);
		for (double& x : box.comp[0])
			x = 1.0;  // uniform wind U = 1 m/s along x
		std::vector<double> slips;
		for (int iters : {1, 2, 4})
		{
			for (int c = 0; c < 3; ++c)
				for (double& x : box.comp[c])
					x = c == 0 ? 1.0 : 0.0;
			IbmParams p;
			p.kernel = k;
			p.iterations = iters;
			p.density = 2.0;
			ImmersedBoundary ibm = box.ibm(p);
			BodyDef def;
			def.shape.kind = ShapeKind::Sphere;
			def.shape.radius = 0.2;
			def.state.p_GB = Eigen::Vector3d(0.5, 0.5, 0.5);
			const int id = ibm.addBody(def);
			const double m0 = box.momentum(0);
			ibm.beginStep(0.0, 0.01);
			ibm.force(box.views, 0.01, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
			const double slip = ibm.loads(id).slipAfter;
			ibm.endStep(Eigen::Vector3d::Zero());
			slips.push_back(slip);
			EXPECT_NEAR(ibm.loads(id).slipBefore, 1.0, 1e-12);  // the body is at rest in U = 1
			// F = -rho * (momentum change of the field) / dt, to round-off
			const double dm = box.momentum(0) - m0;
			EXPECT_NEAR(ibm.loads(id).F_W.x(), -2.0 * dm / 0.01, 1e-9 * std::fabs(dm / 0.01));
			EXPECT_GT(ibm.loads(id).F_W.x(), 0.0);  // drag along the wind
			// symmetric body, symmetric flow: no lift, no side force, no torque
			EXPECT_NEAR(ibm.loads(id).F_W.y(), 0.0, 1e-10 * ibm.loads(id).F_W.x());
			EXPECT_NEAR(ibm.loads(id).F_W.z(), 0.0, 1e-10 * ibm.loads(id).F_W.x());
			EXPECT_LT(ibm.loads(id).M_W.norm(), 1e-2 * ibm.loads(id).F_W.x());
		}
		// every extra iteration reduces the slip, and 4 iterations beat 1 by a factor >= 3 (the hat
		// kernel: >= 2; measured 2.6, its self-weight sum phi^2 drops to 1/8 for markers between
		// nodes, and those converge slowly)
		EXPECT_LT(slips[1], slips[0]);
		EXPECT_LT(slips[2], slips[1]);
		EXPECT_LT(slips[2], slips[0] / (k == DeltaKernel::Hat2 ? 2.0 : 3.0));
	}
}

// a moving body in fluid at rest, and a body at rest in a wind, give opposite velocity defects:
// F(body moving at -U in still air) == F(body at rest in wind U) on the same field, to round-off
TEST(Forcing, MovingBodyInStillAirEqualsStaticBodyInWind)
{
	auto run = [](double wind, double bodyVel, double frameVel)
	{
		Box box(2, 64, 48, 1, 1.0 / 16.0);
		for (double& x : box.comp[0])
			x = wind - frameVel;
		ImmersedBoundary ibm = box.ibm();
		BodyDef def;
		def.shape.kind = ShapeKind::Circle;
		def.shape.radius = 0.5;
		def.state.p_GB = Eigen::Vector3d(2.0, 1.5, 0.0);
		def.state.v_WB = Eigen::Vector3d(bodyVel, 0.0, 0.0);
		const int id = ibm.addBody(def);
		const Eigen::Vector3d V(frameVel, 0.0, 0.0);
		ibm.beginStep(0.0, 0.02);
		ibm.force(box.views, 0.02, V, V);
		ibm.endStep(V);
		return ibm.loads(id).F_W;
	};
	const Eigen::Vector3d a = run(1.0, 0.0, 0.0);    // at rest in a wind of 1 m/s
	const Eigen::Vector3d b = run(0.0, -1.0, -1.0);  // moving at -1 m/s, body-following frame
	EXPECT_GT(a.x(), 0.0);
	EXPECT_NEAR((a - b).norm(), 0.0, 1e-13 * a.norm());
}

// a spinning circle gets a torque opposing the spin from still fluid, and the force stays zero
TEST(Forcing, SpinningCircleTorqueOpposesSpin)
{
	Box box(2, 48, 48, 1, 1.0 / 16.0);
	ImmersedBoundary ibm = box.ibm();
	BodyDef def;
	def.shape.kind = ShapeKind::Circle;
	def.shape.radius = 0.6;
	def.state.p_GB = Eigen::Vector3d(1.5, 1.5, 0.0);
	def.state.w_WB = Eigen::Vector3d(0.0, 0.0, 3.0);
	const int id = ibm.addBody(def);
	ibm.beginStep(0.0, 0.01);
	ibm.force(box.views, 0.01, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
	ibm.endStep(Eigen::Vector3d::Zero());
	EXPECT_LT(ibm.loads(id).M_W.z(), 0.0);
	EXPECT_LT(ibm.loads(id).F_W.norm(), 1e-8 * std::fabs(ibm.loads(id).M_W.z()));
	// the body turned by w dt about +Z during the step
	EXPECT_NEAR(ibm.state(id).R_WB(1, 0), std::sin(0.03), 1e-15);
}

// the internal-fluid term: a body whose velocity changes between updates gets rho V dv/dt
TEST(Forcing, InternalFluidTermIsRhoVolumeAcceleration)
{
	Box box(3, 16, 16, 16, 1.0 / 16.0);
	IbmParams p;
	p.density = 1.5;
	ImmersedBoundary ibm = box.ibm(p);
	BodyDef def;
	def.shape.kind = ShapeKind::Box;
	def.shape.size = Eigen::Vector3d(0.3, 0.2, 0.25);
	def.state.p_GB = Eigen::Vector3d(0.5, 0.5, 0.5);
	const int id = ibm.addBody(def);
	ibm.beginStep(0.0, 0.01);
	ibm.force(box.views, 0.01, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
	ibm.endStep(Eigen::Vector3d::Zero());
	EXPECT_EQ(ibm.loads(id).F_internal_W.norm(), 0.0);
	RigidState s = ibm.state(id);
	s.v_WB = Eigen::Vector3d(0.0, 0.2, 0.0);     // dv = 0.2 m/s over 0.01 s: 20 m/s^2
	s.w_WB = Eigen::Vector3d(0.0, 0.0, 1.0);     // dw = 1 rad/s over 0.01 s
	ibm.updateBody(id, s);
	ibm.beginStep(0.01, 0.01);
	ibm.endStep(Eigen::Vector3d::Zero());
	const double vol = 0.3 * 0.2 * 0.25;
	EXPECT_NEAR(ibm.loads(id).F_internal_W.y(), 1.5 * vol * 20.0, 1e-12);
	EXPECT_NEAR(ibm.loads(id).M_internal_W.z(), 1.5 * vol * (0.09 + 0.04) / 12.0 * 100.0, 1e-12);
	// counted once: the next step without an update has no internal term
	ibm.beginStep(0.02, 0.01);
	ibm.endStep(Eigen::Vector3d::Zero());
	EXPECT_EQ(ibm.loads(id).F_internal_W.norm(), 0.0);
}

TEST(Forcing, BodyOutsideTheDomainIsRejected)
{
	Eigen::Vector3d lo(0.0, 0.0, 0.0), hi(1.0, 1.0, 1.0);
	ImmersedBoundary ibm(3, Eigen::Vector3d::Constant(0.05), lo, hi, {false, false, false});
	BodyDef def;
	def.shape.kind = ShapeKind::Sphere;
	def.shape.radius = 0.2;
	def.state.p_GB = Eigen::Vector3d(0.9, 0.5, 0.5);
	EXPECT_THROW(ibm.addBody(def), InputError);
	def.state.p_GB.x() = 0.5;
	const int id = ibm.addBody(def);
	RigidState s = ibm.state(id);
	s.p_GB.y() = -0.1;
	EXPECT_THROW(ibm.updateBody(id, s), InputError);
	s.p_GB.y() = std::nan("");
	EXPECT_THROW(ibm.updateBody(id, s), InputError);
	EXPECT_THROW(ibm.removeBody(id + 1), InputError);
	ibm.removeBody(id);
	EXPECT_FALSE(ibm.hasBody(id));
}

// checkpoint data round trip restores states and loads exactly
// WallCondition::Slip forces the normal velocity only. A zero-thickness plate gliding along its
// own plane through still air (or held in a wind along it) meets no normal defect: no forcing, no
// load, the field untouched. Moving along its normal it is forced exactly as a no-slip plate,
// since then the whole defect is normal. In a wind at 45 degrees only the normal half of the
// defect is removed: the tangential velocity at the markers is left as it was.
TEST(Forcing, SlipWallForcesTheNormalComponentOnly)
{
	auto run = [](WallCondition wall, const Eigen::Vector3d& wind, const Eigen::Vector3d& v_WB, Box& box)
	{
		for (int c = 0; c < 3; ++c)
			for (double& x : box.comp[c])
				x = wind[c];
		ImmersedBoundary ibm = box.ibm();
		BodyDef def;
		def.shape.size = Eigen::Vector3d(0.5, 0.0, 0.5);  // chord along x, normal along y
		def.shape.wall = wall;
		def.state.p_GB = Eigen::Vector3d(0.75, 0.75, 0.75);
		def.state.v_WB = v_WB;
		const int id = ibm.addBody(def);
		ibm.beginStep(0.0, 0.01);
		ibm.force(box.views, 0.01, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
		ibm.endStep(Eigen::Vector3d::Zero());
		return std::make_pair(ibm.loads(id), ibm.markers(id).size());
	};
	Box box(3, 24, 24, 24, 1.0 / 16.0);
	// gliding edgewise at 1 m/s through still air
	auto [glide, nMarkers] = run(WallCondition::Slip, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0), box);
	ASSERT_GT(nMarkers, 0u);
	EXPECT_EQ(glide.F_W.norm(), 0.0);
	EXPECT_EQ(glide.slipBefore, 0.0);
	for (int c = 0; c < 3; ++c)
		for (double x : box.comp[c])
			ASSERT_EQ(x, 0.0);
	const auto glideNoSlip = run(WallCondition::NoSlip, Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0), box).first;
	EXPECT_LT(glideNoSlip.F_W.x(), -1e-3);  // no-slip drags the air along

	// moving along its normal: the same forcing with either condition
	const auto nSlip = run(WallCondition::Slip, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 1.0, 0.0), box).first;
	const auto nNoSlip = run(WallCondition::NoSlip, Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, 1.0, 0.0), box).first;
	EXPECT_LT(nSlip.F_W.y(), 0.0);
	EXPECT_NEAR((nSlip.F_W - nNoSlip.F_W).norm(), 0.0, 1e-12 * nNoSlip.F_W.norm());

	// a wind at 45 degrees: the slip plate removes the normal part and keeps the tangential one
	const Eigen::Vector3d wind(std::sqrt(0.5), std::sqrt(0.5), 0.0);
	const auto oblique = run(WallCondition::Slip, wind, Eigen::Vector3d::Zero(), box).first;
	EXPECT_NEAR(oblique.slipBefore, std::sqrt(0.5), 1e-12);  // the normal part of the defect
	EXPECT_LT(oblique.slipAfter, 0.5 * oblique.slipBefore);  // measured 0.41 (the worst marker, at a corner)
	EXPECT_GT(oblique.F_W.y(), 0.0);
	EXPECT_NEAR(oblique.F_W.x(), 0.0, 1e-12 * oblique.F_W.y());  // no tangential (friction) load
	// at the plate centre the along-plate velocity is the wind's, the normal one is brought down
	ImmersedBoundary probe = box.ibm();
	const Eigen::Vector3d uc = probe.interpolate(box.views, Eigen::Vector3d(0.75, 0.75, 0.75));
	EXPECT_NEAR(uc.x(), std::sqrt(0.5), 1e-12);
	EXPECT_LT(std::fabs(uc.y()), 0.2 * std::sqrt(0.5)) << uc.y();
}

TEST(Forcing, SaveLoadStateRoundTrip)
{
	Box box(2, 32, 32, 1, 1.0 / 16.0);
	ImmersedBoundary ibm = box.ibm();
	BodyDef def;
	def.shape.size = Eigen::Vector3d(0.8, 0.0, 1.0);
	def.shape.wall = WallCondition::Slip;  // the wall condition is part of the saved shape
	def.state.p_GB = Eigen::Vector3d(1.0, 1.0, 0.0);
	def.state.w_WB = Eigen::Vector3d(0.0, 0.0, 0.7);
	const int id = ibm.addBody(def);
	ibm.beginStep(0.0, 0.01);
	ibm.force(box.views, 0.01, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
	ibm.endStep(Eigen::Vector3d::Zero());
	const std::vector<double> data = ibm.saveState();
	ImmersedBoundary other = box.ibm();
	other.loadState(data);
	ASSERT_TRUE(other.hasBody(id));
	EXPECT_EQ(other.saveState(), data);
	EXPECT_EQ((other.state(id).R_WB - ibm.state(id).R_WB).norm(), 0.0);
	EXPECT_EQ(other.loads(id).M_W, ibm.loads(id).M_W);
}
