// windborne: parameters shared by the quasi-steady plate models (QS1, QS2, QS3D).
#ifndef WINDBORNE_QS_PARAMS_H
#define WINDBORNE_QS_PARAMS_H

#include "windborne/coefficients.h"

namespace wb {

// Which part of the angular velocity drives QS3D's rotating-plate terms (docs/models/qs3d.md).
enum class Qs3dSpinAxis {
	// default: the projection on the spanwise axis a = (w x n)/|w x n|, the only axis whose spin
	// changes the angle of attack at first order; spin about the normal and about the wind get no
	// rotating-plate load. Exactly broadside (w parallel to n) every in-plane axis is such an
	// axis and omega_r = omega - (omega.w) w.
	Spanwise,
	// docs/models/qs3d.md taken literally: omega_r = omega - (omega.w) w. Spin about the
	// normal then gets a Magnus lift and a driving moment unless the wind is along the normal.
	WindNormal,
};

// Definition struct of a quasi-steady model. Defaults: the square plate of the seed.
struct QsParams {
	// broadside normal-force coefficient C_N90 [-]: 1.17 square plate (Hoerner), 1.98 2D strip;
	// accepted range (0, 3]
	double cn90 = kCn90Default;
	// cycle-mean / rms coefficients of a rotating plate (docs/models/static-coefficients.md); default the
	// ESTIMATE fits, replace with a table (RotatingCoefficients::fromCsv)
	RotatingCoefficients rotating;
	// QS3D only (ignored by the planar models, where both choices coincide)
	Qs3dSpinAxis qs3d_spin_axis = Qs3dSpinAxis::Spanwise;
};
using Qs1Params = QsParams;
using Qs2Params = QsParams;
using Qs3dParams = QsParams;

// The one validation place: throws wb::InputError naming the bad field.
void validate(const QsParams& p);

}  // namespace wb

#endif
