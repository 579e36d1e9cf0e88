// wb_wake: runs the wind solver's mean flow around a building on the ground (wb::cfd::BuildingWake)
// and prints the blockage ratio, the mean reattachment length behind the lee wall and the largest
// mean reverse speed on the centre plane (docs/models/wind-fields.md, the flow around a building).
#include <cstdio>
#include <iostream>
#include <string>

#include "cli.h"
#include "cli11_app.h"
#include "provenance.h"
#include "windborne/cfd/building_wake.h"
#include "windborne/errors.h"

namespace wb {
namespace {

int run(int argc, char** argv)
{
	CLI::App app("Computes the time-averaged flow around a box building on the ground with the wind solver\n"
	             "(2D strip or 3D box) and prints its blockage, reattachment length X_R/H and largest mean\n"
	             "reverse speed over U(H). SI units. Bad input exits with status 2 and one line on stderr.",
	             "wb_wake");
	setupToolApp(app, std::string("wb_wake ") + windborneVersion());
	cfd::BuildingWakeDef d;
	d.inflow = WindProfileDef::forTerrain(TerrainCategory::CatII, ProfileLaw::Log, 20.0);
	long dim = d.dim, threads = d.threads;
	double cellsPerH = 8.0;
	Cli11Options o(app);
	o.group("Building", "a box on the ground, wind along +X (log law over category II at the inflow)");
	o.integer({"dim", "", "N", "", "2: a strip across the wind; 3: a box"}, dim, 2, 3);
	o.number({"wind", "", "U", "m/s", "mean speed at 10 m"}, d.inflow.u_ref, Range::positive());
	o.number({"height", "", "H", "m", "eave height"}, d.building_height, Range::positive());
	o.number({"length", "", "L", "m", "along-wind depth"}, d.building_length, Range::positive());
	o.number({"width", "", "W", "m", "crosswind width (3D)"}, d.building_width, Range::positive());
	o.group("Box and run", "lengths in H, times in H / U(H)");
	o.number({"cells-per-height", "", "N", "", "cells across H"}, cellsPerH, Range::closed(4, 64));
	o.number({"upstream", "", "X", "", "box before the building"}, d.upstream, Range::closed(1, 1e3));
	o.number({"downstream", "", "X", "", "box after the building"}, d.downstream, Range::closed(2, 1e3));
	o.number({"top", "", "X", "", "box height"}, d.top, Range::closed(2, 1e3));
	o.number({"side", "", "X", "", "box beyond each side wall (3D)"}, d.side, Range::closed(1, 1e3));
	o.number({"fringe", "", "X", "", "relaxation zone before the outflow"}, d.fringe, Range::closed(1, 1e3));
	o.number({"spin-up", "", "T", "", "time before averaging"}, d.spin_up, Range::positive());
	o.number({"average", "", "T", "", "averaging time"}, d.average, Range::positive());
	o.integer({"threads", "", "N", "", "OpenMP threads of the solver"}, threads, 1, 1024);
	if (!parseToolCommandLine(app, argc, argv, std::cout)) return 0;
	d.dim = int(dim);
	d.threads = int(threads);
	d.cell = d.building_height / cellsPerH;
	const cfd::BuildingWake wake(d);
	const double H = d.building_height, U = wake.inflow().speed(H);
	const fluid::Grid& g = wake.solver().grid();
	std::printf("grid=%dx%dx%d cell_m=%.4g blockage=%.4f U_H=%.4g\n", g.nx, g.ny, g.nz, d.cell, wake.blockage(), U);
	std::printf("inside_speed_over_U_H=%.4f\n", wake.insideSpeed() / U);
	std::printf("reattachment_over_H=%.4f\n", wake.reattachmentLength() / H);
	std::printf("max_reverse_over_U_H=%.4f\n", wake.maxReverseSpeed() / U);
	return 0;
}

}  // namespace
}  // namespace wb

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_wake", wb::run, argc, argv);
}
