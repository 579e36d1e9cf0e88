#include "windborne/wind_field.h"

#include <cmath>
#include <sstream>

#include "windborne/errors.h"

namespace wb {
namespace {

constexpr double kKarman = 0.41;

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

PowerLawWind::PowerLawWind(const PowerLawParams& p) : m_p(p)
{
	requireClosed("u_ref", p.u_ref, 0.0, HUGE_VAL, "m/s");
	requirePositive("y_ref", p.y_ref, "m");
	requireClosed("exponent", p.exponent, 0.0, 1.0);
	m_p.direction = horizontalUnit(p.direction);
}

void PowerLawWind::velocity(double, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const
{
	// U(y) = U_ref (y / y_ref)^a, zero at and below the ground
	const double inv = 1.0 / m_p.y_ref;
	for (std::size_t i = 0; i < n; ++i)
	{
		const double y = x_W[i].y();
		const double U = (y > 0) ? m_p.u_ref * std::pow(y * inv, m_p.exponent) : 0.0;
		u_air_W[i] = U * m_p.direction;
	}
}

LogLawWind::LogLawWind(const LogLawParams& p) : m_p(p)
{
	requireClosed("u_ref", p.u_ref, 0.0, HUGE_VAL, "m/s");
	requirePositive("y_ref", p.y_ref, "m");
	requirePositive("z0", p.z0, "m");
	requireClosed("d", p.d, 0.0, HUGE_VAL, "m");
	if (!(p.d + p.z0 < p.y_ref))
	{
		std::ostringstream m;
		m.precision(10);
		m << "y_ref = " << p.y_ref << " m is out of range: must be > d + z0 = " << (p.d + p.z0) << " m";
		throw InputError(m.str());
	}
	m_p.direction = horizontalUnit(p.direction);
}

double LogLawWind::frictionVelocity() const
{
	return kKarman * m_p.u_ref / std::log((m_p.y_ref - m_p.d) / m_p.z0);
}

void LogLawWind::velocity(double, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const
{
	// U(y) = U_ref ln((y - d)/z0) / ln((y_ref - d)/z0), zero for y <= d + z0
	const double scale = m_p.u_ref / std::log((m_p.y_ref - m_p.d) / m_p.z0);
	const double invZ0 = 1.0 / m_p.z0;
	for (std::size_t i = 0; i < n; ++i)
	{
		const double h = x_W[i].y() - m_p.d;
		const double U = (h > m_p.z0) ? scale * std::log(h * invZ0) : 0.0;
		u_air_W[i] = U * m_p.direction;
	}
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
