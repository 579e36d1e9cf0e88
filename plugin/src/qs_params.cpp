#include "windborne/qs_params.h"

#include <cmath>
#include <sstream>

#include "windborne/errors.h"

namespace wb {

void validate(const QsParams& p)
{
	// C_N90: 1.17 square plate, 1.98 2D strip (Hoerner); past 3 it is not a flat plate
	if (!std::isfinite(p.cn90) || !(p.cn90 > 0.0) || !(p.cn90 <= 3.0))
	{
		std::ostringstream m;
		m.precision(10);
		m << "cn90 = " << p.cn90 << " is out of range: must be in (0, 3]";
		throw InputError(m.str());
	}
}

}  // namespace wb
