// windborne: QS2, the seed's quasi-steady model (Kakimpa et al. 2012, Eqs 26-29), 3DOF in the
// XY plane. The coefficients are sinusoids in 2 alpha about the rotating-plate cycle means, with
// amplitudes set by the cycle rms (docs/models/qs2.md).
#ifndef WINDBORNE_QS2_MODEL_H
#define WINDBORNE_QS2_MODEL_H

#include "windborne/force_model.h"
#include "windborne/qs_params.h"

namespace wb {

class Qs2Model : public QuasiSteadyModel {
public:
	explicit Qs2Model(const Qs2Params& p = {});  // validates p
	std::string name() const override { return "qs2"; }
	bool planar() const override { return true; }
	// Eqs 26-29 with s = sgn(omega) [-], w = |omega*|:
	//   C_D = Cbar_D(w) - A_D cos 2a,  C_L = -s Cbar_L(w) + A_L sin 2a,  C_M = s Cbar_M(w) - A_M sin 2a,
	//   A_X = sqrt(max(0, 2 (Crms_X^2 - Cbar_X^2))).
	// alpha [rad] angle of attack; omegaStar = omega L / V [-], signed.
	PlateCoefficients coefficients(double alpha, double omegaStar) const;
	PlateCoefficients coefficientsSinCos(double sinA, double cosA, double omegaStar) const;
	// Load from the in-plane (x, y) relative wind; omega = w_WP.z.
	AeroLoad load(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W,
	              double air_density) const override;
	const Qs2Params& params() const { return m_p; }
private:
	Qs2Params m_p;
};

}  // namespace wb

#endif
