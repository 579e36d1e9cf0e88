// Tests of the Vreman and WALE subgrid models (fluid/src/les.cpp): closed forms derived by hand
// below, the exact-zero properties of both models, positivity, scaling, the staggered-grid
// gradient stencil and the near-wall behaviour.
#include "windborne/fluid/les.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace wb::fluid;

namespace {

Gradient3 zeroGrad() { return Gradient3{}; }

// fill u, v, w (ghosts included) with the analytic velocity at their staggered positions
void fillField(const Grid& g, Field& u, Field& v, Field& w,
	const std::function<void(double, double, double, double&, double&, double&)>& vel)
{
	const int G = Grid::kGhost;
	for (int k = -g.gz; k < g.nz + g.gz; ++k)
		for (int j = -G; j < g.ny + G; ++j)
			for (int i = -G; i < g.nx + G; ++i)
			{
				double a, b, c;
				const double z = g.dim == 3 ? g.zc(k) : 0.0;
				vel(g.xf(i), g.yc(j), z, a, b, c);
				u(i, j, k) = a;
				vel(g.xc(i), g.yf(j), z, a, b, c);
				v(i, j, k) = b;
				if (g.dim == 3)
				{
					vel(g.xc(i), g.yc(j), g.zf(k), a, b, c);
					w(i, j, k) = c;
				}
			}
}

Grid makeGrid(int dim, int n, double lx, double ly, double lz)
{
	GridDef d;
	d.dim = dim;
	d.nx = n;
	d.ny = n + 2;
	d.nz = dim == 3 ? n + 4 : 1;
	d.lx = lx;
	d.ly = ly;
	d.lz = lz;
	d.origin_F = {-0.3, 0.2, -0.1};
	return Grid(d);
}

}  // namespace

// Vreman, 2D linear field u = (a x + b y, c x - a y): alpha^T alpha has determinant det(g)^2, so
// with dx = dy = D: B = D^4 (a^2 + b c)^2, alpha:alpha = 2a^2 + b^2 + c^2 and
// nu_t = c_v D^2 |a^2 + b c| / sqrt(2a^2 + b^2 + c^2).
TEST(Vreman, ClosedForm2dLinearField)
{
	const double a = 0.7, b = 1.9, c = -0.4, D = 0.05, cv = 0.07;
	Gradient3 g = zeroGrad();
	g[0][0] = a;
	g[0][1] = b;
	g[1][0] = c;
	g[1][1] = -a;
	const double expected = cv * D * D * std::fabs(a * a + b * c) / std::sqrt(2 * a * a + b * b + c * c);
	EXPECT_NEAR(vremanViscosity(g, D, D, 0.0, cv), expected, 1e-14 * expected);
	// the same 2D gradient seen by the 3D formula with any dz (no z gradients) is identical
	EXPECT_NEAR(vremanViscosity(g, D, D, 0.3, cv), expected, 1e-14 * expected);
}

// Vreman, 3D pure strain diag(e1, e2, e3) on an anisotropic cell: beta = diag(dx^2 e1^2, ...),
// B = dx^2 dy^2 e1^2 e2^2 + dx^2 dz^2 e1^2 e3^2 + dy^2 dz^2 e2^2 e3^2.
TEST(Vreman, ClosedFormAnisotropicStrain)
{
	const double e1 = 1.3, e2 = -0.5, e3 = -(e1 + e2), dx = 0.02, dy = 0.035, dz = 0.011;
	Gradient3 g = zeroGrad();
	g[0][0] = e1;
	g[1][1] = e2;
	g[2][2] = e3;
	const double B = dx * dx * dy * dy * e1 * e1 * e2 * e2 + dx * dx * dz * dz * e1 * e1 * e3 * e3
		+ dy * dy * dz * dz * e2 * e2 * e3 * e3;
	const double expected = 0.07 * std::sqrt(B / (e1 * e1 + e2 * e2 + e3 * e3));
	EXPECT_NEAR(vremanViscosity(g, dx, dy, dz, 0.07), expected, 1e-14 * expected);
}

// Solid-body rotation about z: Vreman gives c D^2 |Omega| / sqrt(2) (it does not vanish there);
// WALE gives (Cw D)^2 (2/3)^(1/4) |Omega| (S = 0, Sd = Omega^2 diag(-1/3, -1/3, 2/3)).
TEST(SubgridModels, SolidBodyRotation)
{
	const double om = 2.5, D = 0.04;
	Gradient3 g = zeroGrad();
	g[0][1] = -om;  // u = -Omega y
	g[1][0] = om;   // v = Omega x
	EXPECT_NEAR(vremanViscosity(g, D, D, D, 0.07), 0.07 * D * D * om / std::sqrt(2.0), 1e-15);
	EXPECT_NEAR(waleViscosity(g, D, 0.325), 0.325 * 0.325 * D * D * std::pow(2.0 / 3.0, 0.25) * om, 1e-15);
}

// WALE, axisymmetric strain e (1, 1, -2): S:S = 6 e^2, Sd = e^2 (-1, -1, 2), Sd:Sd = 6 e^4, so
// nu_t = Cw^2 D^2 e 6^1.5 / (6^2.5 + 6^1.25).
TEST(Wale, ClosedFormAxisymmetricStrain)
{
	const double e = 0.8, D = 0.03, cw = 0.5;
	Gradient3 g = zeroGrad();
	g[0][0] = e;
	g[1][1] = e;
	g[2][2] = -2 * e;
	const double expected = cw * cw * D * D * e * std::pow(6.0, 1.5) / (std::pow(6.0, 2.5) + std::pow(6.0, 1.25));
	EXPECT_NEAR(waleViscosity(g, D, cw), expected, 1e-14 * expected);
}

// Both models vanish for pure shear u = gamma y, and more generally for every incompressible
// rank-1 gradient g = a b^T with a . b = 0 (Vreman: B_beta, the second invariant of beta, is zero
// for rank <= 1; WALE: g^2 = a (b . a) b^T = 0 so Sd = 0). Both are positive for a rank-2 gradient.
TEST(SubgridModels, ZeroForPureShearAndRankOne)
{
	Gradient3 shear = zeroGrad();
	shear[0][1] = 3.0;
	EXPECT_EQ(vremanViscosity(shear, 0.1, 0.1, 0.1, 0.07), 0.0);
	EXPECT_EQ(waleViscosity(shear, 0.1, 0.325), 0.0);

	std::mt19937_64 rng(7);
	std::normal_distribution<double> nd;
	for (int trial = 0; trial < 50; ++trial)
	{
		double a[3] = {nd(rng), nd(rng), nd(rng)}, b[3] = {nd(rng), nd(rng), nd(rng)};
		// make b normal to a
		const double ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2], aa = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
		for (int i = 0; i < 3; ++i)
			b[i] -= ab / aa * a[i];
		Gradient3 g;
		double mag = 0.0;
		for (int i = 0; i < 3; ++i)
			for (int j = 0; j < 3; ++j)
			{
				g[i][j] = a[i] * b[j];
				mag += g[i][j] * g[i][j];
			}
		EXPECT_EQ(vremanViscosity(g, 0.1, 0.13, 0.07, 0.07), 0.0) << "trial " << trial;
		// WALE: Sd is round-off (1e-16 |g|^2), so nu_t / (Cw D)^2 |g| is at round-off level
		EXPECT_LT(waleViscosity(g, 0.1, 0.325), 1e-12 * 0.325 * 0.325 * 0.01 * std::sqrt(mag)) << "trial " << trial;
		// a rank-2 perturbation makes both positive
		Gradient3 g2 = g;
		g2[0][0] += 0.3;
		g2[1][1] -= 0.3;
		EXPECT_GT(vremanViscosity(g2, 0.1, 0.13, 0.07, 0.07), 0.0);
		EXPECT_GT(waleViscosity(g2, 0.1, 0.325), 0.0);
	}
}

// nu_t >= 0 and finite for random gradients; nu_t(lambda g) = |lambda| nu_t(g) and
// nu_t(s Delta) = s^2 nu_t(Delta) (the models are nu_t ~ Delta^2 |grad u|).
TEST(SubgridModels, PositivityAndScaling)
{
	std::mt19937_64 rng(11);
	std::normal_distribution<double> nd;
	for (int trial = 0; trial < 200; ++trial)
	{
		Gradient3 g;
		for (auto& row : g)
			for (double& x : row)
				x = nd(rng);
		const double tr = (g[0][0] + g[1][1] + g[2][2]) / 3.0;
		for (int i = 0; i < 3; ++i)
			g[i][i] -= tr;
		const double v = vremanViscosity(g, 0.02, 0.03, 0.025, 0.07);
		const double w = waleViscosity(g, 0.025, 0.325);
		ASSERT_TRUE(std::isfinite(v) && std::isfinite(w));
		EXPECT_GE(v, 0.0);
		EXPECT_GE(w, 0.0);
		Gradient3 gs = g;
		for (auto& row : gs)
			for (double& x : row)
				x *= -3.7;
		EXPECT_NEAR(vremanViscosity(gs, 0.02, 0.03, 0.025, 0.07), 3.7 * v, 1e-12 * v);
		EXPECT_NEAR(waleViscosity(gs, 0.025, 0.325), 3.7 * w, 1e-12 * w);
		EXPECT_NEAR(vremanViscosity(g, 0.04, 0.06, 0.05, 0.07), 4.0 * v, 1e-12 * v);
		EXPECT_NEAR(waleViscosity(g, 0.05, 0.325), 4.0 * w, 1e-12 * w);
		// linear in the constant (Vreman) and quadratic (WALE)
		EXPECT_NEAR(vremanViscosity(g, 0.02, 0.03, 0.025, 0.14), 2.0 * v, 1e-12 * v);
		EXPECT_NEAR(waleViscosity(g, 0.025, 0.65), 4.0 * w, 1e-12 * w);
	}
}

// Near a no-slip wall at y = 0 (u ~ y, v ~ y^2, w ~ y): WALE's nu_t ~ y^3 (its design property,
// Nicoud & Ducros 1999), Vreman's ~ y (derived: B_beta ~ y^2 because g is rank one at the wall).
TEST(SubgridModels, NearWallScaling)
{
	// u = y (a1 + b1 x + c1 z), w = y (a3 + b3 x + c3 z), v = -y^2 (b1 + c3) / 2 (div u = 0)
	const double a1 = 1.0, b1 = 0.3, c1 = -0.2, a3 = 0.4, b3 = 0.25, c3 = 0.15, x = 0.3, z = -0.2;
	auto grad = [&](double y)
	{
		Gradient3 g = zeroGrad();
		g[0][0] = b1 * y;
		g[0][1] = a1 + b1 * x + c1 * z;
		g[0][2] = c1 * y;
		g[1][1] = -y * (b1 + c3);
		g[2][0] = b3 * y;
		g[2][1] = a3 + b3 * x + c3 * z;
		g[2][2] = c3 * y;
		return g;
	};
	const double y = 1e-4;
	const double w1 = waleViscosity(grad(y), 0.01, 0.325), w2 = waleViscosity(grad(2 * y), 0.01, 0.325);
	const double v1 = vremanViscosity(grad(y), 0.01, 0.01, 0.01, 0.07);
	const double v2 = vremanViscosity(grad(2 * y), 0.01, 0.01, 0.01, 0.07);
	EXPECT_NEAR(w2 / w1, 8.0, 8.0 * 1e-3);
	EXPECT_NEAR(v2 / v1, 2.0, 2.0 * 1e-3);
}

// The staggered stencil is exact for a linear velocity field, so on the grid both models give the
// closed form of the field's gradient at every interior cell (3D, anisotropic cells).
TEST(SubgridModels, GridStencilExactForLinearField3d)
{
	const Grid g = makeGrid(3, 6, 0.6, 0.9, 1.1);
	Field u(g), v(g), w(g), nut(g);
	// traceless linear field u_i = G_ij x_j
	const double G[3][3] = {{0.5, 1.2, -0.3}, {0.7, -0.9, 0.4}, {-1.1, 0.2, 0.4}};
	fillField(g, u, v, w, [&](double x, double y, double z, double& a, double& b, double& c)
	{
		a = G[0][0] * x + G[0][1] * y + G[0][2] * z;
		b = G[1][0] * x + G[1][1] * y + G[1][2] * z;
		c = G[2][0] * x + G[2][1] * y + G[2][2] * z;
	});
	Gradient3 ref;
	for (int i = 0; i < 3; ++i)
		for (int j = 0; j < 3; ++j)
			ref[i][j] = G[i][j];
	const double vref = vremanViscosity(ref, g.dx, g.dy, g.dz, 0.07);
	const double wref = waleViscosity(ref, std::cbrt(g.dx * g.dy * g.dz), 0.325);
	ASSERT_GT(vref, 0.0);
	ASSERT_GT(wref, 0.0);
	LesDef def;
	def.model = SgsModel::Vreman;
	computeEddyViscosity(def, g, u, v, w, nut);
	for (int k = 0; k < g.nz; ++k)
		for (int j = 0; j < g.ny; ++j)
			for (int i = 0; i < g.nx; ++i)
			{
				const Gradient3 cg = cellGradient(g, u, v, w, i, j, k);
				for (int a = 0; a < 3; ++a)
					for (int b = 0; b < 3; ++b)
						ASSERT_NEAR(cg[a][b], G[a][b], 1e-12);
				ASSERT_NEAR(nut(i, j, k), vref, 1e-10 * vref);
			}
	def.model = SgsModel::Wale;
	computeEddyViscosity(def, g, u, v, w, nut);
	EXPECT_NEAR(nut(2, 3, 4), wref, 1e-10 * wref);
	EXPECT_NEAR(nut(0, 0, 0), wref, 1e-10 * wref);
	def.model = SgsModel::None;
	computeEddyViscosity(def, g, u, v, w, nut);
	EXPECT_EQ(nut(2, 3, 4), 0.0);
}

// 2D: the stencil is exact for u = (a x + b y, c x - a y) and Vreman gives the 2D closed form with
// the in-plane cell sizes; WALE uses Delta = sqrt(dx dy).
TEST(SubgridModels, GridStencil2d)
{
	const Grid g = makeGrid(2, 8, 1.0, 1.0, 1.0);
	Field u(g), v(g), w(g), nut(g);
	const double a = 0.6, b = -1.4, c = 0.9;
	fillField(g, u, v, w, [&](double x, double y, double, double& uu, double& vv, double& ww)
	{
		uu = a * x + b * y;
		vv = c * x - a * y;
		ww = 0.0;
	});
	LesDef def;
	computeEddyViscosity(def, g, u, v, w, nut);
	Gradient3 ref = zeroGrad();
	ref[0][0] = a;
	ref[0][1] = b;
	ref[1][0] = c;
	ref[1][1] = -a;
	const double vref = vremanViscosity(ref, g.dx, g.dy, 0.0, 0.07);
	EXPECT_NEAR(nut(3, 4, 0), vref, 1e-10 * vref);
	def.model = SgsModel::Wale;
	computeEddyViscosity(def, g, u, v, w, nut);
	const double wref = waleViscosity(ref, std::sqrt(g.dx * g.dy), 0.325);
	EXPECT_NEAR(nut(5, 1, 0), wref, 1e-10 * wref);
}

// The stencil is second order: for a smooth periodic field the gradient error falls by >= 3.5
// when h halves.
TEST(SubgridModels, GradientSecondOrder)
{
	double err[2];
	for (int level = 0; level < 2; ++level)
	{
		const int n = 16 << level;
		GridDef d;
		d.dim = 3;
		d.nx = d.ny = d.nz = n;
		d.lx = d.ly = d.lz = 2.0 * M_PI;
		const Grid g(d);
		Field u(g), v(g), w(g);
		fillField(g, u, v, w, [](double x, double y, double z, double& a, double& b, double& c)
		{
			a = std::sin(x) * std::cos(y) * std::cos(z);
			b = -std::cos(x) * std::sin(y) * std::cos(z);
			c = 0.3 * std::sin(y + z);
		});
		double e = 0.0;
		for (int k = 0; k < n; ++k)
			for (int j = 0; j < n; ++j)
				for (int i = 0; i < n; ++i)
				{
					const double x = g.xc(i), y = g.yc(j), z = g.zc(k);
					const Gradient3 cg = cellGradient(g, u, v, w, i, j, k);
					// du/dy and dw/dz exact values
					e = std::max(e, std::fabs(cg[0][1] + std::sin(x) * std::sin(y) * std::cos(z)));
					e = std::max(e, std::fabs(cg[0][0] - std::cos(x) * std::cos(y) * std::cos(z)));
					e = std::max(e, std::fabs(cg[2][2] - 0.3 * std::cos(y + z)));
				}
		err[level] = e;
	}
	EXPECT_GE(err[0] / err[1], 3.5) << err[0] << " " << err[1];
}

TEST(SubgridModels, BadInputNamesParameter)
{
	LesDef def;
	def.c_vreman = -0.1;
	try
	{
		def.validate();
		FAIL() << "no InputError";
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("les.c_vreman = -0.1"), std::string::npos) << e.what();
	}
	def.c_vreman = 0.07;
	def.c_wale = std::nan("");
	EXPECT_THROW(def.validate(), InputError);
	EXPECT_THROW(sgsModelFromName("smagorinsky"), InputError);
	EXPECT_EQ(sgsModelFromName("wale"), SgsModel::Wale);
	EXPECT_STREQ(sgsModelName(SgsModel::Vreman), "vreman");
}

// The optimised grid loop and the per-cell cellGradient + model functions agree at every cell of
// a random field (2D and 3D, both models).
TEST(SubgridModels, GridLoopMatchesCellGradient)
{
	std::mt19937_64 rng(5);
	std::uniform_real_distribution<double> ud(-1.0, 1.0);
	for (int dim : {2, 3})
	{
		const Grid g = makeGrid(dim, 7, 0.7, 0.8, 0.9);
		Field u(g), v(g), w(g), nut(g);
		for (std::size_t q = 0; q < u.size(); ++q)
		{
			u.raw()[q] = ud(rng);
			v.raw()[q] = ud(rng);
			w.raw()[q] = dim == 3 ? ud(rng) : 0.0;
		}
		for (SgsModel model : {SgsModel::Vreman, SgsModel::Wale})
		{
			LesDef def;
			def.model = model;
			computeEddyViscosity(def, g, u, v, w, nut);
			const double delta = dim == 3 ? std::cbrt(g.dx * g.dy * g.dz) : std::sqrt(g.dx * g.dy);
			for (int k = 0; k < g.nz; ++k)
				for (int j = 0; j < g.ny; ++j)
					for (int i = 0; i < g.nx; ++i)
					{
						const Gradient3 cg = cellGradient(g, u, v, w, i, j, k);
						const double ref = model == SgsModel::Vreman
							? vremanViscosity(cg, g.dx, g.dy, dim == 3 ? g.dz : 0.0, def.c_vreman)
							: waleViscosity(cg, delta, def.c_wale);
						ASSERT_NEAR(nut(i, j, k), ref, 1e-13 * std::max(ref, 1e-6)) << dim << "D " << sgsModelName(model);
					}
		}
	}
}
