// windborne: wind fields behind one batched interface (velocity at many points, one time).
// World axes: X along-wind, Y up (height above ground y = 0), Z crosswind. SI units.
#ifndef WINDBORNE_WIND_FIELD_H
#define WINDBORNE_WIND_FIELD_H

#include <cstddef>
#include <functional>

#include <LinearMath/btVector3.h>

#include "windborne/wind_profile.h"

namespace wb {

// A wind field u_air_W(x_W, t). Implementations must be safe to call concurrently from several
// threads with disjoint output ranges. The finite-volume wind solver implements this interface
// through an adapter in plugin/ (fluid/ knows nothing of Bullet).
class WindField {
public:
	virtual ~WindField() = default;
	// Air velocity u_air_W[i] [m/s] at world points x_W[i] [m], i < n, at time t [s].
	virtual void velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const = 0;
	// Convenience single-point form.
	btVector3 velocityAt(double t, const btVector3& x_W) const;
};

// The same velocity everywhere: u_air_W = U (default 20 m/s along +X).
class UniformWind : public WindField {
public:
	explicit UniformWind(const btVector3& u_air_W = btVector3(20, 0, 0));
	void velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const override;
	const btVector3& value() const { return m_u; }
private:
	btVector3 m_u;
};

// A mean boundary-layer profile (windborne/wind_profile.h) as a wind field: u_air_W = U(y) e,
// steady and uniform in x and z.
class ProfileWind : public WindField {
public:
	explicit ProfileWind(const WindProfileDef& def = {});  // validates, throws wb::InputError
	void velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const override;
	const WindProfile& profile() const { return m_profile; }
private:
	WindProfile m_profile;
};

// Power-law atmospheric boundary layer: U(y) = U_ref (y / y_ref)^a along `direction` (unit,
// horizontal), zero at and below the ground (y <= 0). U_ref [m/s] is the mean speed at the
// reference height y_ref [m] (default 10 m); a [-] the exponent (0.14 open country, ~0.25 suburbs;
// terrainClass() gives one per EN 1991-1-4 category).
struct PowerLawParams {
	double u_ref = 20.0;   // [m/s] at y_ref
	double y_ref = 10.0;   // reference height [m]
	double exponent = 0.14;
	btVector3 direction{1, 0, 0};
};
class PowerLawWind : public ProfileWind {
public:
	explicit PowerLawWind(const PowerLawParams& p = {});  // validates, throws wb::InputError
	const PowerLawParams& params() const { return m_p; }
private:
	PowerLawParams m_p;
};

// Log-law atmospheric boundary layer: U(y) = U_ref ln((y - d)/z0) / ln((y_ref - d)/z0) along
// `direction`, zero for y <= d + z0. z0 [m] is the aerodynamic roughness length (0.03 open
// country; terrainClass() gives one per EN 1991-1-4 category), d [m] the zero-plane displacement,
// y_ref [m] the reference height of U_ref [m/s]. Equivalently U = (u_star/kappa) ln((y-d)/z0)
// with kappa = 0.41.
struct LogLawParams {
	double u_ref = 20.0;
	double y_ref = 10.0;
	double z0 = 0.03;
	double d = 0.0;
	btVector3 direction{1, 0, 0};
};
class LogLawWind : public ProfileWind {
public:
	explicit LogLawWind(const LogLawParams& p = {});  // validates, throws wb::InputError
	const LogLawParams& params() const { return m_p; }
	double frictionVelocity() const;  // u_star = kappa U_ref / ln((y_ref - d)/z0) [m/s]
private:
	LogLawParams m_p;
};

// A user callback u_air_W = f(x_W, t), called once per point.
class CallbackWind : public WindField {
public:
	using Fn = std::function<btVector3(const btVector3& x_W, double t)>;
	explicit CallbackWind(Fn fn);
	void velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const override;
private:
	Fn m_fn;
};

}  // namespace wb

#endif
