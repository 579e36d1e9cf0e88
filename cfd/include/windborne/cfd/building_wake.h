// windborne cfd: the time-averaged flow around a building from the wind solver, frozen and served
// as a plugin wind field through FluidWindField, so that debris from a roof flies through the
// building's wake.
//
// The building is a box on the ground (y = 0). In 2D (dim = 2) it spans the flow across the wind
// (a strip in the XY plane: a long building broadside to the wind); in 3D it is a box of
// crosswind width `building_width` centred at z = `building_z`. The wind solver (fluid/: staggered
// finite volumes, QUICK advection, Vreman subgrid viscosity, FFT Poisson) runs in a box from
// `upstream` building heights before the building to `downstream` heights after it, `top` heights
// high and (3D) `side` heights beside each side wall, then a `fringe` that relaxes the flow to
// the inflow profile before the outflow face (no backflow enters there; the fringe is not
// served): inflow face x-min with the mean profile, convective outflow at x-max, free-slip top
// and sides, and a ground whose stress is the rough-wall log law on the first row of cells. The
// building's cells are immersed by volume penalisation: the body force f = -u / dt on the faces
// inside the box takes the velocity there to zero within each step. After `spin_up` building-height transit times
// H / U(H) the velocity is averaged over `average` more; that mean field is frozen into the solver
// and sampled by FluidWindField at any time. Outside the solver's box the wind is the inflow
// profile. Measured numbers and limits: docs/models/wind-fields.md.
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
	int dim = 2;                    // 2: a strip across the wind; 3: a box of width building_width
	double building_x = 0.0;        // x of the building's upwind wall [m]
	double building_length = 10.0;  // along-wind depth of the building [m], > 0
	double building_height = 6.0;   // eave height H [m], > 0
	double building_width = 10.0;   // crosswind width (3D) [m], > 0
	double building_z = 0.0;        // z of the building's centre (3D) [m]
	double cell = 0.5;              // cell size [m], > 0; at least 4 cells across H, the depth and (3D) the width
	double upstream = 4.0;          // box start before the building, in H, >= 1
	double downstream = 12.0;       // box end after the building, in H, >= 2
	double top = 10.0;              // box height, in H, >= 2 (2D blockage H / top)
	double side = 3.0;              // box beyond each side wall (3D), in H, >= 1
	double fringe = 3.0;            // relaxation zone after `downstream`, before the outflow, in H, >= 1
	double spin_up = 40.0;          // time before averaging, in H / U(H), > 0
	double average = 80.0;          // averaging time, in H / U(H), > 0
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
	// blockage ratio: the building's frontal area over the box's inflow face [-]
	double blockage() const;
	// mean reattachment length behind the lee wall on the centre plane z = building_z [m]: the
	// most downstream point where the mean u half a cell above the ground turns from reverse to
	// forward (linear between samples h/4 apart, from h/2 behind the wall); 0 if it is never
	// reverse, the distance to the end of the served box if it is still reverse there
	double reattachmentLength() const;
	// the largest mean reverse speed max(-u, 0) behind the lee wall below the eaves on the centre
	// plane [m/s]
	double maxReverseSpeed() const;
private:
	double sampleU(double x, double y) const;  // mean u on the centre plane [m/s]
	BuildingWakeDef m_def;
	WindProfile m_inflow;
	std::unique_ptr<fluid::Solver> m_solver;
	std::unique_ptr<FluidWindField> m_field;
	double m_x0 = 0, m_x1 = 0, m_y1 = 0, m_z0 = 0, m_z1 = 0;  // the solver's box [m]
	double m_inside = 0;
};

}  // namespace wb::cfd

#endif
