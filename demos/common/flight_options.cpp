#include "flight_options.h"

#include "windborne/cfd/cfd_model.h"
#include "windborne/errors.h"
#include "windborne/force_model.h"

namespace wb {

namespace {

void modelOptions(OptionVisitor& v, FlightConfig& c)
{
	v.group("Force model", "the aerodynamic load on the plate");
	cfd::registerModel();
	v.choice({"model", "model", "M", "", "force model", "qs1 and qs2 are planar (3DOF in the XY plane); cfd: see below"},
	         c.model, forceModelNames());
	v.inputFile({"coefficients", "coefficients", "FILE", "", "rotating-plate coefficient table",
	             "CSV with the columns of docs/models/static-coefficients.md; none: the ESTIMATE defaults"},
	            c.coefficients);
}

void plateOptions(OptionVisitor& v, FlightConfig& c)
{
	v.group("Body", "a plate: chord along body x, thickness along body y (its normal), span along body z; a box: the same "
	                "three extents; a sphere: its diameter is the length");
	v.choice({"shape", "shape", "S", "", "body shape", "the quasi-steady models fly plates only"}, c.shape,
	         {"plate", "box", "sphere"});
	v.number({"length", "length", "L", "m", "chord L"}, c.geometry.length, Range::positive());
	v.number({"width", "width", "W", "m", "span W"}, c.geometry.width, Range::positive());
	v.number({"thickness", "thickness", "T", "m", "thickness"}, c.geometry.thickness, Range::positive());
	v.number({"mass", "mass", "M", "kg", "mass"}, c.mass, Range::positive());
}

void releaseOptions(OptionVisitor& v, FlightConfig& c)
{
	v.group("Release", "the initial state, world frame (X along-wind, Y up, Z crosswind)");
	v.number({"alpha0", "alpha0_deg", "DEG", "deg", "initial angle of attack",
	          "the plate is pitched by theta0 = -alpha0 about +Z (alpha0 > 0 raises the upwind edge)"},
	         c.alpha0_deg, Range::closed(-180, 180));
	v.number({"yaw", "yaw_deg", "DEG", "deg", "yaw about world +Y after the pitch", "0 for qs1 and qs2"}, c.yaw_deg,
	         Range::closed(-180, 180));
	v.number({"height", "height", "H", "m", "initial centroid height above the ground y = 0",
	          "the plate must start clear of the ground"},
	         c.height, Range::positive());
	v.vector({"v0", "v0", "VX,VY,VZ", "m/s", "initial centroid velocity", "VZ = 0 for qs1 and qs2"}, c.v0_WP, 3,
	         Range::any());
	v.vector({"omega0", "omega0", "WX,WY,WZ", "rad/s", "initial angular velocity", "WX = WY = 0 for qs1 and qs2"},
	         c.w0_WP, 3, Range::any());
	v.flag({"hinge", "hinge", "", "", "pin the body at its centroid on a hinge about its span axis",
	        "a free-rotation rig: no translation, rotation about body z only"},
	       c.hinge);
}

void cfdOptions(OptionVisitor& v, FlightConfig& c)
{
	// the inputs block of a flight with another model leaves these out
	if (!v.everyOption() && c.model != "cfd") return;
	CfdFlightConfig& f = c.cfd;
	v.group("Coupled CFD (--model cfd)", "the body resolved in a box of the wind solver that follows it (docs/models/cfd.md)");
	v.integer({"cfd-dim", "cfd_dim", "D", "", "flow dimension", "2: a strip per unit span in the XY plane (planar)"}, f.dim, 2, 3);
	v.integer({"cells-per-length", "cells_per_length", "N", "", "cells across the body length"}, f.cells_per_length, 4, 512);
	v.vector({"box", "box", "LX,LY,LZ", "", "flow box in body lengths", "the body starts a third of the box from its inflow face"},
	         f.box, 3, Range::positive());
	v.vector({"anchor", "anchor", "AX,AY,AZ", "", "the body's start in the box, in body lengths from its lower corner",
	          "0,0,0: a third of the box from its inflow face, centred across"},
	         f.anchor, 3, Range::nonNegative());
	v.choice({"wall", "wall", "W", "", "what a plate's markers impose", "slip: the normal velocity (a sheet at storm Reynolds numbers)"},
	         f.wall, {"slip", "no-slip"});
	v.number({"viscosity", "viscosity", "NU", "m^2/s", "kinematic viscosity of the air"}, f.viscosity, Range::positive());
	v.choice({"coupling", "coupling", "C", "", "fluid-body coupling",
	          "implicit: sub-iterated with Aitken relaxation, for bodies of added mass comparable to their mass"},
	         f.coupling, {"explicit", "implicit"});
	v.number({"hold", "hold", "S", "s", "the flow develops around the held body before the release", "t = 0 is the release"},
	         f.hold, Range::nonNegative());
	v.integer({"threads", "", "T", "", "OpenMP threads of the flow solver", "0: all"}, f.threads, 0, 1024);
	v.choice({"fft", "", "F", "", "FFTW planning", "estimate: the same plans every run (bit-for-bit comparisons)"}, f.fft,
	         {"measure", "estimate"});
	v.text({"out-dir", "", "DIR", "", "folder of the VTK series, snapshots and checkpoints"}, f.out_dir);
	v.number({"vtk-every", "", "S", "s", "simulated time between ParaView outputs", "0: none"}, f.vtk_every, Range::nonNegative());
	v.number({"snapshot-every", "", "S", "s", "simulated time between vorticity snapshots", "0: none"}, f.snapshot_every,
	         Range::nonNegative());
	v.number({"checkpoint-every", "", "S", "s", "simulated time between checkpoints", "0: none; SIGINT writes one too"},
	         f.checkpoint_every, Range::nonNegative());
	v.inputFile({"restart", "", "FILE", "", "checkpoint to continue from", "the same options as the first run"}, f.restart);
}

void airOptions(OptionVisitor& v, FlightConfig& c)
{
	v.group("Wind, air and gravity", "");
	v.number({"wind", "wind", "U", "m/s", "wind speed along +X"}, c.wind, Range::positive());
	v.number({"air-density", "air_density", "RHO", "kg/m^3", "air density"}, c.air_density, Range::positive());
	v.number({"gravity", "gravity", "G", "m/s^2", "gravitational acceleration",
	          "the world's gravity is (0, -G, 0); K, Fr_L, t*, Kt* and Kx* are null for G = 0"},
	         c.gravity, Range::nonNegative());
}

void stepOptions(OptionVisitor& v, FlightConfig& c)
{
	v.group("Time stepping", "one step is one Bullet substep");
	v.number({"dt", "dt", "DT", "s", "time step", "also below the rotation bound given at the end of this help"}, c.dt,
	         Range::positive());
	v.number({"duration", "duration", "S", "s", "longest flight", "it ends earlier at the first ground contact"},
	         c.duration, Range::positive());
	v.integer({"every", "every", "N", "", "keep every N-th step as a trajectory row", "the final state always"},
	          c.every, 1, 1000000000L);
}

}  // namespace

const std::vector<FlightOptionGroup>& flightOptionGroups()
{
	static const std::vector<FlightOptionGroup> groups = {modelOptions, plateOptions, releaseOptions, airOptions,
	                                                      stepOptions, cfdOptions};
	return groups;
}

void visitFlightOptions(OptionVisitor& v, FlightConfig& c)
{
	for (FlightOptionGroup g : flightOptionGroups()) g(v, c);
}

Json flightInputs(const FlightConfig& c)
{
	FlightConfig copy = c;
	InputsWriter w;
	visitFlightOptions(w, copy);
	return w.json();
}

void checkFlightOptionRanges(const FlightConfig& c)
{
	FlightConfig copy = c;
	OptionRangeCheck check;
	visitFlightOptions(check, copy);
}

bool sameFlightInputs(const Json& recorded, const FlightConfig& c, InputDifference& d)
{
	FlightConfig copy = c;
	InputsComparer cmp(recorded);
	visitFlightOptions(cmp, copy);
	cmp.finish();
	if (cmp.differs()) d = cmp.difference();
	return !cmp.differs();
}

void requireCfdOptionsUnused(const FlightConfig& c)
{
	if (c.model == "cfd") return;
	// the cfd group alone, walked on this configuration and on the defaults
	FlightConfig given = c, fresh;
	given.model = fresh.model = "cfd";
	InputsWriter defaults;
	cfdOptions(defaults, fresh);
	InputsComparer cmp(defaults.json());
	cfdOptions(cmp, given);
	cmp.finish();
	if (cmp.differs())
		throw InputError(cmp.difference().option + " = " + cmp.difference().current + " applies to --model cfd only (this flight has --model " +
		                 c.model + ")");
	for (const auto& p : {std::make_pair("out-dir", c.cfd.out_dir != fresh.cfd.out_dir),
	                      std::make_pair("vtk-every", c.cfd.vtk_every != fresh.cfd.vtk_every),
	                      std::make_pair("snapshot-every", c.cfd.snapshot_every != fresh.cfd.snapshot_every),
	                      std::make_pair("checkpoint-every", c.cfd.checkpoint_every != fresh.cfd.checkpoint_every),
	                      std::make_pair("restart", c.cfd.restart != fresh.cfd.restart),
	                      std::make_pair("threads", c.cfd.threads != fresh.cfd.threads),
	                      std::make_pair("fft", c.cfd.fft != fresh.cfd.fft)})
		if (p.second)
			throw InputError(std::string("--") + p.first + " applies to --model cfd only (this flight has --model " + c.model + ")");
}

std::string stepBoundHelp()
{
	return "The time-step bound. Bullet's orientation update breaks down once |omega| dt > pi/4, so\n"
	       "  dt < (pi/4) / omega_max, omega_max = max(4 V_max / L, omega_spin) (model none: omega_spin), where\n"
	       "  - 4 V_max / L: a plate turned by the air spins at |omega*| = |omega| L / V <= 4 (five times the\n"
	       "    autorotation rate 0.75), V its speed relative to the air;\n"
	       "  - omega_spin = sqrt(w0.I w0 / I_min): a plate released spinning (--omega0) keeps its rotational energy;\n"
	       "  - V_max = min(sqrt(|W0|^2 + 2 G H), max(|W0|, V_t)) bounds the relative speed, W0 = U e_x - v0:\n"
	       "    along the relative wind d|W|/dt <= G - rho A C_D |W|^2 / (2 m); over a rotation or flutter cycle\n"
	       "    C_D averages to the rotating plate's mean Cbar_D >= C_D,ref = min of Cbar_D over 0 <= omega* <= 4\n"
	       "    (0.63 with the ESTIMATE defaults), so |W| stays below max(|W0|, V_t), V_t = sqrt(2 m G / (rho A\n"
	       "    C_D,ref)) the terminal speed (8.7 m/s for the reference plate); energy bounds it by\n"
	       "    sqrt(|W0|^2 + 2 G H) as well.\n"
	       "  The bound does not grow with the release height beyond the terminal speed (the reference case keeps\n"
	       "  dt < 9.82e-3 s at any --height). The run-time rotation guard stops a flight that breaks it anyway\n"
	       "  (exit 2, reported as a --dt error).";
}

}  // namespace wb
