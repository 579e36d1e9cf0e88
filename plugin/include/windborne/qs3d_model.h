// windborne: QS3D, the project's 6DOF generalisation of QS1 (docs/models/qs3d.md): the static
// normal force at the centre of pressure plus the rotating-plate mean loads about the spin
// component normal to the relative wind (docs/models/qs3d.md). In planar motion it equals QS1.
// Limitation: spin about the plate normal or about the wind axis gets no aerodynamic torque
// (with the default Qs3dSpinAxis::Spanwise).
#ifndef WINDBORNE_QS3D_MODEL_H
#define WINDBORNE_QS3D_MODEL_H

#include "windborne/force_model.h"
#include "windborne/qs_params.h"

namespace wb {

class Qs3dModel : public QuasiSteadyModel {
public:
	explicit Qs3dModel(const Qs3dParams& p = {});  // validates p
	std::string name() const override { return "qs3d"; }
	bool planar() const override { return false; }
	// Wv = u_air_W - v_WP, w = Wv/V, omega_r = (w_WP.a) a with a = (w x n)/|w x n| (default
	// Spanwise; WindNormal: omega_r = w_WP - (w_WP.w) w), omega* = |omega_r| L / V:
	//   F = F_N + q A [(Cbar_D - Cbar_Ds) w + Cbar_L (w x omega_r_hat)],
	//   M = r_cp x F_N + q A L Cbar_M omega_r_hat.
	AeroLoad load(const PlateGeometry& g, const BodyState& s, const btVector3& u_air_W,
	              double air_density) const override;
	const Qs3dParams& params() const { return m_p; }
private:
	Qs3dParams m_p;
	double m_cbarDs;
};

}  // namespace wb

#endif
