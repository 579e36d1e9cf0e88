#include "roof.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>

#include "scene.h"
#include "windborne/errors.h"

namespace wb {

namespace {

// EN 1991-1-4:2005 Table 7.4a, duopitch roofs, theta = 0 deg, cpe,10 (the negative, uplift
// values; "-0.0" at 45 deg is 0)
constexpr std::array<double, 4> kPitch{5, 15, 30, 45};
constexpr std::array<std::array<double, 4>, 5> kCpe{{
	{-1.7, -0.9, -0.5, 0.0},   // F
	{-1.2, -0.8, -0.5, 0.0},   // G
	{-0.6, -0.3, -0.2, 0.0},   // H
	{-0.6, -0.4, -0.4, -0.2},  // I
	{-0.6, -1.0, -0.5, -0.3},  // J
}};

// re-throws an InputError with `prefix` in front of its message
template <class F>
void prefixed(const std::string& prefix, F&& f)
{
	try
	{
		f();
	}
	catch (const InputError& e)
	{
		throw InputError(prefix + e.what());
	}
}

std::string num(double v)
{
	std::ostringstream s;
	s.precision(10);
	s << v;
	return s.str();
}

double overlap(double a0, double a1, double b0, double b1)
{
	return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

}  // namespace

const char* roofZoneName(RoofZone z)
{
	static const char* names[] = {"F", "G", "H", "I", "J"};
	return names[int(z)];
}

double duopitchCpe(RoofZone zone, double pitch_deg)
{
	requireClosed("pitch", pitch_deg, kPitch.front(), kPitch.back(), "deg");
	const auto& row = kCpe[std::size_t(zone)];
	std::size_t k = 0;
	while (k + 2 < kPitch.size() && pitch_deg > kPitch[k + 1]) ++k;
	const double f = (pitch_deg - kPitch[k]) / (kPitch[k + 1] - kPitch[k]);
	return row[k] + f * (row[k + 1] - row[k]);
}

RoofGeometry roofGeometry(const RoofDef& roof, const BuildingDef& b)
{
	RoofGeometry g;
	g.pitch = roof.pitch_deg * SIMD_PI / 180.0;
	g.x_eave0 = b.center_W.x() - 0.5 * b.size.x();
	g.x_ridge = b.center_W.x();
	g.x_eave1 = b.center_W.x() + 0.5 * b.size.x();
	g.z_min = b.center_W.z() - 0.5 * b.size.z();
	g.z_max = b.center_W.z() + 0.5 * b.size.z();
	g.y_eave = b.roofHeight();
	g.y_ridge = g.y_eave + 0.5 * b.size.x() * std::tan(g.pitch);
	g.slope_length = 0.5 * b.size.x() / std::cos(g.pitch);
	g.e = std::min(b.size.z(), 2.0 * g.y_ridge);
	return g;
}

SheetPlacement placeSheet(const RoofGeometry& g, const RoofDef& roof, const SheetDef& sheet)
{
	SheetPlacement p;
	const double c = std::cos(g.pitch), s = std::sin(g.pitch);
	const double zc = 0.5 * (g.z_min + g.z_max) + sheet.z;
	const double y = g.y_eave + sheet.s * s;
	btVector3 surface;
	if (sheet.face == 0)
	{
		surface = btVector3(g.x_eave0 + sheet.s * c, y, zc);
		p.n_W = btVector3(-s, c, 0);
		p.q_WP = btQuaternion(btVector3(0, 0, 1), g.pitch);
		p.x0 = g.x_eave0 + (sheet.s - 0.5 * sheet.length) * c;
		p.x1 = g.x_eave0 + (sheet.s + 0.5 * sheet.length) * c;
	}
	else
	{
		surface = btVector3(g.x_eave1 - sheet.s * c, y, zc);
		p.n_W = btVector3(s, c, 0);
		p.q_WP = btQuaternion(btVector3(0, 0, 1), -g.pitch);
		p.x0 = g.x_eave1 - (sheet.s + 0.5 * sheet.length) * c;
		p.x1 = g.x_eave1 - (sheet.s - 0.5 * sheet.length) * c;
	}
	p.x_WP = surface + p.n_W * (roof.gap + 0.5 * sheet.thickness);
	p.z0 = zc - 0.5 * sheet.width;
	p.z1 = zc + 0.5 * sheet.width;
	return p;
}

SheetCp sheetCp(const RoofGeometry& g, const RoofDef& roof, const SheetDef& sheet)
{
	const SheetPlacement p = placeSheet(g, roof, sheet);
	const double pitch = roof.pitch_deg;
	// the zones of EN 1991-1-4 Figure 7.8 (theta = 0) as plan rectangles
	struct Rect
	{
		RoofZone zone;
		double x0, x1, z0, z1;
	};
	const double strip = 0.1 * g.e, end = 0.25 * g.e, zMid = 0.5 * (g.z_min + g.z_max);
	std::array<Rect, 4> zones{};
	std::size_t count = 0;
	if (sheet.face == 0)
	{
		const double xs = std::min(g.x_eave0 + strip, g.x_ridge);
		const double zf0 = std::min(g.z_min + end, zMid), zf1 = std::max(g.z_max - end, zMid);
		zones[count++] = {RoofZone::F, g.x_eave0, xs, g.z_min, zf0};
		zones[count++] = {RoofZone::F, g.x_eave0, xs, zf1, g.z_max};
		zones[count++] = {RoofZone::G, g.x_eave0, xs, zf0, zf1};
		zones[count++] = {RoofZone::H, xs, g.x_ridge, g.z_min, g.z_max};
	}
	else
	{
		const double xs = std::min(g.x_ridge + strip, g.x_eave1);
		zones[count++] = {RoofZone::J, g.x_ridge, xs, g.z_min, g.z_max};
		zones[count++] = {RoofZone::I, xs, g.x_eave1, g.z_min, g.z_max};
	}
	double area = 0, sum = 0, best = -1;
	SheetCp out;
	std::array<double, 5> byZone{};
	for (std::size_t k = 0; k < count; ++k)
	{
		const Rect& r = zones[k];
		byZone[std::size_t(r.zone)] += overlap(p.x0, p.x1, r.x0, r.x1) * overlap(p.z0, p.z1, r.z0, r.z1);
	}
	for (std::size_t k = 0; k < byZone.size(); ++k)
	{
		if (byZone[k] <= 0) continue;
		area += byZone[k];
		sum += byZone[k] * (duopitchCpe(RoofZone(k), pitch) - roof.cpi);
		if (byZone[k] > best)
		{
			best = byZone[k];
			out.main_zone = RoofZone(k);
		}
	}
	out.cp_net = area > 0 ? sum / area : 0.0;
	return out;
}

std::vector<std::vector<double>> fastenerCapacities(const RoofDef& roof)
{
	std::mt19937_64 gen(roof.seed);
	// uniform in (0, 1] from the top 53 bits (mt19937_64's output is the same everywhere; the
	// standard distributions are not)
	auto uniform = [&gen] { return (double(gen() >> 11) + 1.0) * 0x1.0p-53; };
	std::vector<std::vector<double>> out;
	for (const SheetDef& s : roof.sheets)
	{
		const int n = s.fasteners_along * s.fasteners_across;
		std::vector<double> c(std::size_t(n), s.capacity);
		if (!s.capacities.empty())
			c = s.capacities;
		else if (s.capacity_cov > 0)
		{
			const double var = std::log(1.0 + s.capacity_cov * s.capacity_cov);
			const double mu = std::log(s.capacity) - 0.5 * var;
			for (double& v : c)
			{
				// Box-Muller
				const double u1 = uniform(), u2 = uniform();
				const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * SIMD_PI * u2);
				v = std::exp(mu + std::sqrt(var) * z);
			}
		}
		out.push_back(c);
	}
	return out;
}

double sheetStrength(std::vector<double> capacities)
{
	std::sort(capacities.begin(), capacities.end());
	const std::size_t n = capacities.size();
	double best = 0;
	for (std::size_t k = 0; k < n; ++k) best = std::max(best, double(n - k) * capacities[k]);
	return best;
}

void validate(const RoofDef& roof, const std::vector<BuildingDef>& buildings, const std::string& prefix)
{
	if (roof.building < 0 || roof.building >= int(buildings.size()))
		throw InputError(prefix + "building = " + std::to_string(roof.building) + " is out of range: must be in [0, " +
		                 std::to_string(int(buildings.size()) - 1) + "] (a building of the scene)");
	prefixed(prefix, [&] {
		requireClosed("pitch", roof.pitch_deg, 5, 45, "deg");
		requireClosed("cpi", roof.cpi, -1, 1);
		requirePositive("gap", roof.gap, "m");
		requirePositive("liftoff_height", roof.liftoff_height, "m");
	});
	const RoofGeometry g = roofGeometry(roof, buildings[std::size_t(roof.building)]);
	const double halfZ = 0.5 * (g.z_max - g.z_min), eps = 1e-9;
	for (std::size_t i = 0; i < roof.sheets.size(); ++i)
	{
		const SheetDef& s = roof.sheets[i];
		const std::string p = prefix + "sheets[" + std::to_string(i) + "].";
		if (s.face != 0 && s.face != 1)
			throw InputError(p + "face = " + std::to_string(s.face) + " is out of range: must be 0 (windward) or 1 (leeward)");
		prefixed(p, [&] {
			requirePositive("length", s.length, "m");
			requirePositive("width", s.width, "m");
			requirePositive("thickness", s.thickness, "m");
			requirePositive("mass", s.mass, "kg");
			requirePositive("capacity", s.capacity, "N");
			requireClosed("capacity_cov", s.capacity_cov, 0, 1);
			requireFinite("s", s.s, "m");
			requireFinite("z", s.z, "m");
		});
		if (!s.capacities.empty() && s.capacities.size() != std::size_t(s.fasteners_along * s.fasteners_across))
			throw InputError(p + "capacities has " + std::to_string(s.capacities.size()) + " entries: must have one per fastener (" +
			                 std::to_string(s.fasteners_along * s.fasteners_across) + ")");
		for (std::size_t k = 0; k < s.capacities.size(); ++k)
			prefixed(p, [&] { requirePositive(("capacities[" + std::to_string(k) + "]").c_str(), s.capacities[k], "N"); });
		for (const auto& f : {std::make_pair("fasteners_along", s.fasteners_along), std::make_pair("fasteners_across", s.fasteners_across)})
			if (f.second < 1 || f.second > 20)
				throw InputError(p + f.first + " = " + std::to_string(f.second) + " is out of range: must be in [1, 20]");
		if (s.s - 0.5 * s.length < -eps || s.s + 0.5 * s.length > g.slope_length + eps)
			throw InputError(p + "s = " + num(s.s) + " m is out of range: the sheet (length " + num(s.length) +
			                 " m) must lie on the face, s in [length/2, " + num(g.slope_length) + " m - length/2]");
		if (std::fabs(s.z) + 0.5 * s.width > halfZ + eps)
			throw InputError(p + "z = " + num(s.z) + " m is out of range: the sheet (width " + num(s.width) +
			                 " m) must lie on the roof, |z| + width/2 <= " + num(halfZ) + " m");
		for (std::size_t j = 0; j < i; ++j)
		{
			const SheetDef& o = roof.sheets[j];
			if (o.face != s.face) continue;
			// signed overlaps: > -kSheetClearance in both directions is too close
			const double ds = std::min(s.s + 0.5 * s.length, o.s + 0.5 * o.length) - std::max(s.s - 0.5 * s.length, o.s - 0.5 * o.length);
			const double dz = std::min(s.z + 0.5 * s.width, o.z + 0.5 * o.width) - std::max(s.z - 0.5 * s.width, o.z - 0.5 * o.width);
			if (ds > -kSheetClearance + eps && dz > -kSheetClearance + eps)
				throw InputError(p + "(s, z) = (" + num(s.s) + ", " + num(s.z) + ") m is out of range: the sheet " +
				                 (ds > eps && dz > eps ? "overlaps" : "touches") + " sheets[" + std::to_string(j) +
				                 "] on the same face; sheets must not overlap and must keep " + num(kSheetClearance) + " m apart");
		}
	}
}

}  // namespace wb
