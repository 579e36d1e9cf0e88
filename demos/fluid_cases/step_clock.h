// wb_fluid cases: the one clock of the stepping loops and the cost figures of summary.json.
// Header-only, included by solver_options.h and ibm_cases_common.h.
#ifndef WINDBORNE_DEMOS_STEP_CLOCK_H
#define WINDBORNE_DEMOS_STEP_CLOCK_H

#include "fluid_case.h"
#include "process_clock.h"

#include <cmath>

namespace wb::fluid_cases {

// wall_seconds [s], cpu_seconds [s] (process CPU, all threads: on a shared machine the wall time
// includes waiting) and cpu_ns_per_cell_step [ns] = 1e9 cpu / cellSteps (null without steps)
inline void reportCost(FluidCaseResult& result, double wall, double cpu, double cellSteps)
{
	result.set("wall_seconds", wall);
	result.set("cpu_seconds", cpu);
	result.set("cpu_ns_per_cell_step", cellSteps > 0.0 ? 1e9 * cpu / cellSteps : std::nan(""));
}

// Wall-clock and process CPU seconds summed over the timed calls only (the solver steps), so that
// sampling, loads and output between steps do not count.
class StepClock
{
public:
	// runs f() and adds its wall and CPU time
	template <class F>
	void time(F&& f)
	{
		const double t0 = wb::wallSeconds();
		const double c0 = wb::processCpuSeconds();
		f();
		m_wall += wb::wallSeconds() - t0;
		m_cpu += wb::processCpuSeconds() - c0;
	}
	// adds another clock's totals (a sweep of runs)
	void add(const StepClock& other) { addSeconds(other.m_wall, other.m_cpu); }
	// adds seconds measured elsewhere (the part of a run before its restart) [s]
	void addSeconds(double wall, double cpu)
	{
		m_wall += wall;
		m_cpu += cpu;
	}
	double wall() const { return m_wall; }  // [s]
	double cpu() const { return m_cpu; }    // [s]
	// the reportCost figures for cells x steps cell updates
	void report(FluidCaseResult& result, double cells, long steps) const
	{
		reportCost(result, m_wall, m_cpu, cells * double(steps));
	}

private:
	double m_wall = 0.0;  // [s]
	double m_cpu = 0.0;   // [s]
};

}  // namespace wb::fluid_cases

#endif
