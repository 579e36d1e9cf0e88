// windborne: QS1, the quasi-steady model of Kordi & Kopp (2009a) as used by the seed: Tachikawa's
// (1983) decomposition C = C_s(alpha) - Cbar_s + C_R(omega*) (seed Eqs 4-5), 3DOF in the XY plane
// (docs/models/qs1.md).
#ifndef WINDBORNE_QS1_MODEL_H
#define WINDBORNE_QS1_MODEL_H

#include "windborne/force_model.h"
#include "windborne/qs_params.h"

namespace wb {

class Qs1Model : public QuasiSteadyModel {
public:
	explicit Qs1Model(const Qs1Params& p = {});  // validates p
	std::string name() const override { return "qs1"; }
	bool planar() const override { return true; }
	// docs/models/qs1.md, s = sgn(omega) [-], w = |omega*|:
	//   C_D = C_Ds(a) - Cbar_Ds + Cbar_D(w),  C_L = C_Ls(a) - s Cbar_L(w),  C_M = C_Ms(a) + s Cbar_M(w).
	// alpha [rad] angle of attack; omegaStar = omega L / V [-], signed.
	PlateCoefficients coefficients(double alpha, double omegaStar) const;
	PlateCoefficients coefficientsSinCos(double sinA, double cosA, double omegaStar) const;
	// Load from the in-plane (x, y) relative wind; omega = w_WP.z.
	AeroLoad load(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W,
	              double air_density) const override;
	const Qs1Params& params() const { return m_p; }
	double meanStaticDrag() const { return m_cbarDs; }  // Cbar_Ds for this C_N90 [-]
private:
	Qs1Params m_p;
	double m_cbarDs;
};

}  // namespace wb

#endif
