#include "windborne/wind_profile.h"

#include <cctype>
#include <cmath>
#include <sstream>

#include "windborne/errors.h"

namespace wb {
namespace {

constexpr double kKarman = 0.41;

// the power-law exponent with the log law's ratio U(100 m) / U(10 m) over roughness z0
double fittedExponent(double z0)
{
	return std::log(std::log(100.0 / z0) / std::log(10.0 / z0)) / std::log(10.0);
}

// EN 1991-1-4:2005, Table 4.1 (z0, z_min)
const TerrainClass kTerrain[5] = {
	{"0", 0.003, 1.0, fittedExponent(0.003), "sea or coastal area exposed to the open sea"},
	{"I", 0.01, 1.0, fittedExponent(0.01), "lakes or flat horizontal area, negligible vegetation, no obstacles"},
	{"II", 0.05, 2.0, fittedExponent(0.05), "low vegetation (grass), isolated obstacles at least 20 heights apart"},
	{"III", 0.3, 5.0, fittedExponent(0.3), "regular cover of vegetation or buildings (villages, suburbs, forest)"},
	{"IV", 1.0, 10.0, fittedExponent(1.0), "at least 15 % of the surface covered by buildings higher than 15 m"},
};

// direction must be finite, non-zero and horizontal; returns it normalised
btVector3 horizontalUnit(const btVector3& d)
{
	for (int k = 0; k < 3; ++k) requireFinite(k == 0 ? "direction.x" : (k == 1 ? "direction.y" : "direction.z"), d[k]);
	if (d.y() != 0)
	{
		std::ostringstream m;
		m.precision(10);
		m << "direction.y = " << d.y() << " is out of range: the wind direction must be horizontal (y component 0)";
		throw InputError(m.str());
	}
	const double n = d.length();
	if (!(n > 0))
		throw InputError("direction = (0, 0, 0) is out of range: must be a non-zero horizontal vector");
	return d / n;
}

}  // namespace

const TerrainClass& terrainClass(TerrainCategory c)
{
	return kTerrain[static_cast<int>(c)];
}

TerrainCategory parseTerrainCategory(const std::string& text, const char* parameter)
{
	std::string up;
	for (char ch : text) up += char(std::toupper(static_cast<unsigned char>(ch)));
	for (int i = 0; i < 5; ++i)
		if (up == kTerrain[i].name) return static_cast<TerrainCategory>(i);
	throw InputError(std::string(parameter) + " = " + text + " is out of range: must be one of 0, I, II, III, IV (EN 1991-1-4 terrain categories)");
}

WindProfileDef WindProfileDef::forTerrain(TerrainCategory c, ProfileLaw law, double u_ref, double y_ref)
{
	WindProfileDef p;
	p.law = law;
	p.u_ref = u_ref;
	p.y_ref = y_ref;
	p.z0 = terrainClass(c).z0;
	p.exponent = terrainClass(c).exponent;
	return p;
}

WindProfile::WindProfile(const WindProfileDef& def) : m_def(def)
{
	requireClosed("u_ref", def.u_ref, 0.0, HUGE_VAL, "m/s");
	requirePositive("y_ref", def.y_ref, "m");
	if (def.law == ProfileLaw::Power)
	{
		requireClosed("exponent", def.exponent, 0.0, 1.0);
	}
	else
	{
		requirePositive("z0", def.z0, "m");
		requireClosed("d", def.d, 0.0, HUGE_VAL, "m");
		if (!(def.d + def.z0 < def.y_ref))
		{
			std::ostringstream m;
			m.precision(10);
			m << "y_ref = " << def.y_ref << " m is out of range: must be > d + z0 = " << (def.d + def.z0) << " m";
			throw InputError(m.str());
		}
		m_scale = def.u_ref / std::log((def.y_ref - def.d) / def.z0);
	}
	m_def.direction = horizontalUnit(def.direction);
}

double WindProfile::speed(double y) const
{
	if (m_def.law == ProfileLaw::Power)
		return (y > 0) ? m_def.u_ref * std::pow(y / m_def.y_ref, m_def.exponent) : 0.0;
	// log law, zero for y <= d + z0
	const double h = y - m_def.d;
	return (h > m_def.z0) ? m_scale * std::log(h / m_def.z0) : 0.0;
}

double WindProfile::frictionVelocity() const
{
	return kKarman * m_def.u_ref / std::log((m_def.y_ref - m_def.d) / m_def.z0);
}

}  // namespace wb
