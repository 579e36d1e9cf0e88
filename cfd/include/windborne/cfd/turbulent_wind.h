// windborne cfd: a turbulent atmospheric wind as a plugin wind field: a mean boundary-layer profile
// (windborne/wind_profile.h) plus a frozen synthetic fluctuation convected with the mean wind.
//
// The fluctuation is the wind solver's inlet generator (windborne/fluid/inflow_turbulence.h:
// random Fourier modes, von Karman spectrum, divergence-free), so the quasi-steady models and the
// coupled model's inlet (which samples the plugin's wind field on its box faces) fly through the
// same gusts. It lives in cfd/ because cfd/ is the one layer that sees both fluid/ and plugin/.
//
// u_air_W(x, t) = U(y) e + C u'_iso(C^-1 x_w, t)   for y > 0, and 0 for y <= 0 (no wind in the ground)
//   e        the mean direction (horizontal unit), x_w = (x . e, y, x . l) the point in the wind
//            frame (longitudinal, vertical, lateral l = e x Y),
//   u'_iso   the isotropic generator with rms I_u U_ref per component and longitudinal integral
//            scale L, frozen and convected along e at U_ref (Taylor's hypothesis),
//   C        diag(1, r_v, r_l): the vertical and lateral rms are r_v and r_l times the
//            longitudinal one. The stretch x_w -> C^-1 x_w keeps div u' = 0 exactly
//            (d/dx_i [c_i u_i(C^-1 x)] = (du_i/dx_i)(C^-1 x)) and leaves L_u^x unchanged; the
//            vertical and lateral correlation lengths shrink by r_v and r_l.
// The fluctuation is homogeneous: its rms and length scale do not vary with height.
#ifndef WINDBORNE_CFD_TURBULENT_WIND_H
#define WINDBORNE_CFD_TURBULENT_WIND_H

#include <cstdint>

#include <LinearMath/btMatrix3x3.h>

#include "windborne/fluid/inflow_turbulence.h"
#include "windborne/wind_field.h"
#include "windborne/wind_profile.h"

namespace wb::cfd {

// Definition of a turbulent wind (documented defaults; validated in TurbulentWind's constructor).
struct TurbulentWindDef {
	WindProfileDef mean;            // mean profile; u_ref > 0 (default: log law, category II, 20 m/s at 10 m)
	double intensity = 0.1;         // I_u = sigma_u / U_ref [-], in [0, 1]
	double length_scale = 50.0;     // longitudinal integral length scale L_u^x [m], > 0
	double vertical_ratio = 1.0;    // sigma_v / sigma_u (world Y) [-], in (0, 2); 0.55 near the ground (ESDU 85020)
	double lateral_ratio = 1.0;     // sigma_lateral / sigma_u (Z for a mean along X) [-], in (0, 2); 0.78 (ESDU 85020)
	double min_wavelength = 0.0;    // smallest wavelength represented [m], >= 0; 0: untruncated
	int base_modes = 128;           // random base modes (each used 12 times), in [1, 4096]
	std::uint64_t seed = 1;         // seed of the generator's local random numbers
};

class TurbulentWind : public WindField {
public:
	explicit TurbulentWind(const TurbulentWindDef& def);  // throws wb::InputError naming the field
	void velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const override;
	// the fluctuation alone [m/s] at x_W [m], t [s] (also below the ground)
	btVector3 fluctuation(double t, const btVector3& x_W) const;
	const TurbulentWindDef& def() const { return m_def; }
	const WindProfile& profile() const { return m_profile; }
	const fluid::InflowTurbulence& generator() const { return m_generator; }
private:
	TurbulentWindDef m_def;
	WindProfile m_profile;
	fluid::InflowTurbulence m_generator;
	btMatrix3x3 m_R;        // wind frame -> generator frame
	btVector3 m_e, m_lateral;
};

}  // namespace wb::cfd

#endif
