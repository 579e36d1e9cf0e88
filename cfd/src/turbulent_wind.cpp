#include "windborne/cfd/turbulent_wind.h"

#include <cmath>

#include "windborne/errors.h"

namespace wb::cfd {
namespace {

// the generator's frame: its 12 images of a base mode (axis permutations and reflections) are
// turned against the wind frame by this fixed rotation, so that no two images share the
// frequency U_ref k . e at a point and a long record at any point has the exactly isotropic
// realised variance (aligned, four images of each mode interfere at one frequency)
btMatrix3x3 generatorRotation()
{
	btMatrix3x3 R;
	R.setEulerZYX(0.5, 0.9, 1.3);
	return R;
}

// the generator's definition: isotropic, mean along the wind frame's x at U_ref (in its frame)
fluid::InflowTurbulenceDef generatorDef(const TurbulentWindDef& d)
{
	// validation, one place (the generator checks the rest with the same names)
	requirePositive("mean.u_ref", d.mean.u_ref, "m/s");
	requireClosed("intensity", d.intensity, 0.0, 1.0);
	requirePositive("length_scale", d.length_scale, "m");
	requireOpen("vertical_ratio", d.vertical_ratio, 0.0, 2.0);
	requireOpen("lateral_ratio", d.lateral_ratio, 0.0, 2.0);
	requireClosed("min_wavelength", d.min_wavelength, 0.0, HUGE_VAL, "m");
	requireClosed("base_modes", d.base_modes, 1, 4096);
	fluid::InflowTurbulenceDef g;
	const btVector3 e = d.mean.u_ref * generatorRotation().getColumn(0);
	g.mean_velocity_W = {e.x(), e.y(), e.z()};
	g.intensity = d.intensity;
	g.length_scale = d.length_scale;
	g.min_wavelength = d.min_wavelength;
	g.base_modes = d.base_modes;
	g.seed = d.seed;
	return g;
}

fluid::InflowTurbulence makeGenerator(const TurbulentWindDef& d)
{
	try
	{
		return fluid::InflowTurbulence(generatorDef(d));
	}
	catch (const fluid::InputError& e)
	{
		throw InputError(e.what());
	}
}

}  // namespace

TurbulentWind::TurbulentWind(const TurbulentWindDef& def)
	: m_def(def), m_profile(def.mean), m_generator(makeGenerator(def)), m_R(generatorRotation())
{
	m_e = m_profile.def().direction;
	m_lateral = m_e.cross(btVector3(0, 1, 0));
}

btVector3 TurbulentWind::fluctuation(double t, const btVector3& x_W) const
{
	// wind frame, stretched by C^-1, turned into the generator's frame
	const btVector3 q(x_W.dot(m_e), x_W.y() / m_def.vertical_ratio, x_W.dot(m_lateral) / m_def.lateral_ratio);
	const btVector3 p = m_R * q;
	const fluid::Vec3 g = m_generator.fluctuation({p.x(), p.y(), p.z()}, t);
	// back to the wind frame, scaled by C, then to world
	const btVector3 u = btVector3(g.x(), g.y(), g.z()) * m_R;  // R^T g
	return u.x() * m_e + btVector3(0, m_def.vertical_ratio * u.y(), 0) + (m_def.lateral_ratio * u.z()) * m_lateral;
}

void TurbulentWind::velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const
{
	for (std::size_t i = 0; i < n; ++i)
	{
		const double y = x_W[i].y();
		u_air_W[i] = (y > 0) ? m_profile.velocity(y) + fluctuation(t, x_W[i]) : btVector3(0, 0, 0);
	}
}

}  // namespace wb::cfd
