// wb_fluid: the numerics options every case shares, parsed in one place (the clock is step_clock.h).
//   --advection central|quick   convective scheme (default central, or the case's own default: the
//                               rotating-plate cases use quick, docs/validation/forced-rotation.md)
//   --fft measure|estimate      FFTW planning (default measure: fastest plans, chosen by timing, so
//                               two fresh runs may differ at round-off; estimate: the same plans
//                               every run, for bit-for-bit comparisons of fresh runs)
//   --forcing-passes N          forcing-projection passes per RK stage, 1..5 (default 1;
//                               SolverDef::forcing_passes; only cases with immersed bodies force)
// Header-only, like ibm_cases_common.h.
#ifndef WINDBORNE_DEMOS_SOLVER_OPTIONS_H
#define WINDBORNE_DEMOS_SOLVER_OPTIONS_H

#include "fluid_case.h"
#include "step_clock.h"

#include "windborne/fluid/solver.h"

namespace wb::fluid_cases::numerics {

// --advection, --fft and --forcing-passes, as --help lists them
inline CaseOptionList options()
{
	return {{"advection", "central|quick", "convective scheme (default central; the rotating-plate cases: quick)"},
	        {"fft", "measure|estimate", "FFTW planning: measure (default, fastest plans) or estimate (the same plans every run)"},
	        {"forcing-passes", "N", "forcing-projection passes per RK stage, 1..5 (default 1)"}};
}

// sets def.advection, def.fft_measure and def.forcing_passes from --advection (default
// defaultAdvection, "central" or "quick"), --fft and --forcing-passes (the range is checked by the
// Solver)
inline void applyOptions(wb::fluid::SolverDef& def, const FluidCaseOptions& opts,
                         const std::string& defaultAdvection = "central")
{
	const std::string adv = opts.extraChoice("advection", defaultAdvection, {"central", "quick"});
	def.advection = adv == "quick" ? wb::fluid::Advection::Quick : wb::fluid::Advection::Central;
	def.fft_measure = opts.extraChoice("fft", "measure", {"measure", "estimate"}) == "measure";
	def.forcing_passes = opts.extraInt("forcing-passes", def.forcing_passes);
}

// the scheme's option value ("central" or "quick"), as every case's summary reports it
inline std::string advectionName(wb::fluid::Advection advection)
{
	return advection == wb::fluid::Advection::Quick ? "quick" : "central";
}

}  // namespace wb::fluid_cases::numerics

#endif
