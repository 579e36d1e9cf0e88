// windborne: parameters shared by the quasi-steady plate models (QS1, QS2, QS3D).
#ifndef WINDBORNE_QS_PARAMS_H
#define WINDBORNE_QS_PARAMS_H

#include "windborne/coefficients.h"

namespace wb {

// Definition struct of a quasi-steady model. Defaults: the square plate of the seed.
struct QsParams {
	// broadside normal-force coefficient C_N90 [-]: 1.17 square plate (Hoerner), 1.98 2D strip;
	// accepted range (0, 3]
	double cn90 = kCn90Default;
	// cycle-mean / rms coefficients of a rotating plate (qs-models.md section 4); default the
	// ESTIMATE fits, replace with a table (RotatingCoefficients::fromCsv)
	RotatingCoefficients rotating;
};
using Qs1Params = QsParams;
using Qs2Params = QsParams;
using Qs3dParams = QsParams;

// The one validation place: throws wb::InputError naming the bad field.
void validate(const QsParams& p);

}  // namespace wb

#endif
