// windborne cfd: the time-averaged flow around a building from the wind solver, frozen and served
// as a plugin wind field through FluidWindField, so that debris from a roof flies through the
// building's wake.
//
// The building is a box on the ground (y = 0) that spans the flow across the wind (a 2D strip in
// the XY plane: a long building broadside to the wind). The wind solver (fluid/: staggered finite
// volumes, QUICK advection, Vreman subgrid viscosity, FFT Poisson) runs in a box from `upstream`
// building heights before the building to `downstream` heights after it and `top` heights high:
// inflow face x-min with the mean profile, convective outflow at x-max, a no-slip ground and a
// free-slip top. The building's cells are
// immersed by volume penalisation: the body force f = -u / dt on the faces inside the box takes
// the velocity there to zero within each step. After `spin_up` building-height transit times the
// velocity is averaged over `average` more; that mean field is frozen into the solver and sampled
// by FluidWindField at any time. Outside the solver's box the wind is the inflow profile.
// Qualitative: in 2D the vortices shed from the roof do not break down, and the mean reverse flow
// near the ground a few heights behind the building reaches about the free wind speed (measured
// 2D ribs: about a third of it); see docs/models/wind-fields.md.
#ifndef WINDBORNE_CFD_BUILDING_WAKE_H
#define WINDBORNE_CFD_BUILDING_WAKE_H

#include <memory>

#include "windborne/cfd/fluid_wind_field.h"
#include "windborne/fluid/solver.h"
#include "windborne/wind_field.h"
#include "windborne/wind_profile.h"

namespace wb::cfd {

// Definition of the building and the run (documented defaults; validated by BuildingWake).
struct BuildingWakeDef {
	WindProfileDef inflow;          // mean wind at the inflow (default log law, category II, 20 m/s at 10 m); along +X
	double building_x = 0.0;        // x of the building's upwind wall [m]
	double building_length = 10.0;  // along-wind depth of the building [m], > 0
	double building_height = 6.0;   // eave height H [m], > 0
	double cell = 0.5;              // cell size [m], > 0; at least 4 cells across H and the depth
	double upstream = 4.0;          // box start before the building, in H, >= 1
	double downstream = 10.0;       // box end after the building, in H, >= 2
	double top = 4.0;               // box height, in H, >= 2
	double spin_up = 20.0;          // time before averaging, in H / U(H), > 0
	double average = 20.0;          // averaging time, in H / U(H), > 0
	double cfl = 0.4;               // Courant number of the fixed step, in (0, 1]
	int threads = 1;                // OpenMP threads of the solver, >= 1
};

class BuildingWake : public WindField {
public:
	explicit BuildingWake(const BuildingWakeDef& def);  // runs the solver; throws wb::InputError
	~BuildingWake() override;
	void velocity(double t, const btVector3* x_W, btVector3* u_air_W, std::size_t n) const override;
	const BuildingWakeDef& def() const { return m_def; }
	const WindProfile& inflow() const { return m_inflow; }
	const fluid::Solver& solver() const { return *m_solver; }  // holds the mean field
	// the largest |u| on the faces inside the building in the mean field [m/s]
	double insideSpeed() const { return m_inside; }
private:
	BuildingWakeDef m_def;
	WindProfile m_inflow;
	std::unique_ptr<fluid::Solver> m_solver;
	std::unique_ptr<FluidWindField> m_field;
	double m_x0 = 0, m_x1 = 0, m_y1 = 0;  // the solver's box [m]
	double m_inside = 0;
};

}  // namespace wb::cfd

#endif
