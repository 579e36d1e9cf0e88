#include "windborne/wind_field.h"

#include <cmath>
#include <sstream>

#include "windborne/errors.h"

namespace wb {

btVector3 WindField::velocityAt(double t, const btVector3& x_W) const
{
	btVector3 u(0, 0, 0);
	velocity(t, &x_W, &u, 1);
	return u;
}

UniformWind::UniformWind(const btVector3& u_air_W) : m_u(u_air_W)
{
	requireFinite("u_air.x", u_air_W.x(), "m/s");
	requireFinite("u_air.y", u_air_W.y(), "m/s");
	requireFinite("u_air.z", u_air_W.z(), "m/s");
}

void UniformWind::velocity(double, const btVector3*, btVector3* u_air_W, std::size_t n) const
{
	for (std::size_t i = 0; i < n; ++i) u_air_W[i] = m_u;
}

ProfileWind::ProfileWind(const WindProfileDef& def) : m_profile(def) {}

void ProfileWind::velocity(double, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const
{
	for (std::size_t i = 0; i < n; ++i) u_air_W[i] = m_profile.velocity(x_W[i].y());
}

namespace {

WindProfileDef powerDef(const PowerLawParams& p)
{
	WindProfileDef d;
	d.law = ProfileLaw::Power;
	d.u_ref = p.u_ref;
	d.y_ref = p.y_ref;
	d.exponent = p.exponent;
	d.direction = p.direction;
	return d;
}

WindProfileDef logDef(const LogLawParams& p)
{
	WindProfileDef d;
	d.law = ProfileLaw::Log;
	d.u_ref = p.u_ref;
	d.y_ref = p.y_ref;
	d.z0 = p.z0;
	d.d = p.d;
	d.direction = p.direction;
	return d;
}

}  // namespace

PowerLawWind::PowerLawWind(const PowerLawParams& p) : ProfileWind(powerDef(p)), m_p(p)
{
	m_p.direction = profile().def().direction;
}

LogLawWind::LogLawWind(const LogLawParams& p) : ProfileWind(logDef(p)), m_p(p)
{
	m_p.direction = profile().def().direction;
}

double LogLawWind::frictionVelocity() const
{
	return profile().frictionVelocity();
}

CallbackWind::CallbackWind(Fn fn) : m_fn(std::move(fn))
{
	if (!m_fn) throw InputError("fn = (empty) is out of range: CallbackWind needs a callable");
}

void CallbackWind::velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const
{
	for (std::size_t i = 0; i < n; ++i) u_air_W[i] = m_fn(x_W[i], t);
}

}  // namespace wb
