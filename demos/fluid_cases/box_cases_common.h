// wb_fluid: the --advection option, parsed here for every case that has it (cavity, taylor-green,
// and through ibm_cases_common.h plate and forced-rotation; the clock is step_clock.h).
// Header-only, like ibm_cases_common.h.
#ifndef WINDBORNE_DEMOS_BOX_CASES_COMMON_H
#define WINDBORNE_DEMOS_BOX_CASES_COMMON_H

#include "fluid_case.h"
#include "step_clock.h"

#include "windborne/fluid/solver.h"

namespace wb::fluid_cases::box {

// --advection central|quick (default central)
inline wb::fluid::Advection advectionOption(const FluidCaseOptions& opts)
{
	const std::string adv = opts.extraChoice("advection", "central", {"central", "quick"});
	return adv == "quick" ? wb::fluid::Advection::Quick : wb::fluid::Advection::Central;
}

}  // namespace wb::fluid_cases::box

#endif
