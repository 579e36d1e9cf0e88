// wb_fluid's rotating-plate rig (forced-rotation and free-rotation; bench_fluid_rig times it): the
// tunnel box, the LES and one plate of immersed-boundary markers spinning about +Z, set up from
// the case's options (the defaults and the options are documented in forced_rotation.cpp).
// Header-only, like ibm_cases_common.h.
#ifndef WINDBORNE_DEMOS_PLATE_RIG_H
#define WINDBORNE_DEMOS_PLATE_RIG_H

#include "ibm_cases_common.h"

#include "windborne/fluid/les.h"

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace wb::fluid_cases::rig {

using namespace wb::fluid;
namespace ic = wb::fluid_cases::ibm;

// the plate's wall condition unless --wall says otherwise (docs/validation/forced-rotation.md,
// "Method")
constexpr WallCondition kRigWall = WallCondition::Slip;

// The rig's plate, inflow and advection settings (--span, --ti, --tl, --z-shift, --retraction,
// --advection, --wall) that a restart must share and every summary reports
struct RigSettings
{
	double retraction = 0.3;    // edge retraction of the plate's markers (cells)
	Advection advection = Advection::Quick;  // the convective scheme (SolverDef::advection)
	WallCondition wall = kRigWall;           // what the plate's markers impose (--wall)
	double span = 1.0;          // W / L of the plate (1 in 2D)
	bool spanPeriodic = false;  // 3D: the plate spans the periodic Z period (no tips)
	double ti = 0.0;            // inflow turbulence intensity (-)
	double tl = 0.0;            // its integral scale / L (0 without turbulence)
	// 3D: the plate's shift along Z from the box centre, in cells (the tips' sub-cell position,
	// which a rotation about Z never changes; data/validation/forced-rotation/runs.md, "Where the tips sit in their cell")
	double zShift = 0.0;
	std::vector<std::pair<std::string, double>> checkpointSettings() const
	{
		return {{"--span ", span},           {"--ti ", ti},
		        {"--tl ", tl},               {"--z-shift ", zShift},
		        {"--retraction ", retraction}, {"--advection (1 quick, 0 central) ", advection == Advection::Quick ? 1.0 : 0.0},
		        {"--wall (1 slip, 0 no-slip) ", wall == WallCondition::Slip ? 1.0 : 0.0}};
	}
	void report(wb::fluid_cases::FluidCaseResult& result) const
	{
		result.set("span", span);
		result.set("span_periodic", spanPeriodic ? 1.0 : 0.0);
		result.set("inflow_intensity", ti);
		result.set("z_shift_cells", zShift);
		result.set("retraction_cells", retraction);
		result.set("advection", wb::fluid_cases::numerics::advectionName(advection));
		result.set("wall", ic::wallName(wall));
	}
};

// The rotating-plate rig shared by forced-rotation and free-rotation: the tunnel box, the LES
// and the plate (span along +Z through the origin) spinning at omega* U / L about +Z.
struct PlateRig
{
	int dim = 2;
	double L = 1.0, U = 1.0;
	double q = 0.0;  // dynamic pressure rho U^2 / 2 [Pa]
	double A = 0.0;  // reference area L W [m^2; m per unit depth in 2D]
	RigSettings set;  // --span, --ti, --tl, --z-shift
	std::unique_ptr<Solver> solver;
	std::shared_ptr<InflowTurbulence> turbulence;  // --ti > 0 only
	std::unique_ptr<ImmersedBoundary> ibm;
	int id = -1;
	// C_D, C_L, C_M of the last step's loads (docs/models/static-coefficients.md with w = +X)
	std::array<double, 3> coefficients() const
	{
		const BodyLoads& Ld = ibm->loads(id);
		return {Ld.F_W.x() / (q * A), Ld.F_W.y() / (q * A), Ld.M_W.z() / (q * A * L)};
	}
	// C_S = F_z / (q A) of the last step's loads, the side force along the span (0 in 2D)
	double sideCoefficient() const { return ibm->loads(id).F_W.z() / (q * A); }
};

// the rig's options (box, plate, tunnel, body markers, numerics), as --help lists them
inline CaseOptionList rigOptions()
{
	return join({{{"dim", "2|3", "2D strip or 3D plate (default 2)"},
	              {"thickness", "T", "plate thickness in chords (default 0.0254)"},
	              {"upstream", "X", "box length upstream of the axis in chords (default 2D 6, 3D 3)"},
	              {"length", "X", "box length in chords (default 2D 20, 3D 9)"},
	              {"height", "Y", "box height in chords (default 2D 12, 3D 6)"},
	              {"width", "Z", "box width in chords, 3D (default 4)"},
	              {"span", "S", "plate span in chords, 3D, <= --width (default 1; = --width: span-periodic)"},
	              {"z-shift", "F", "plate shift along Z in cells, 3D, in [0, 1) (default 0)"}},
	             ic::tunnelOptions(), ic::bodyOptions(), numerics::options()});
}

inline std::unique_ptr<PlateRig> makeRig(const wb::fluid_cases::FluidCaseOptions& opts, double omegaStar)
{
	auto rig = std::make_unique<PlateRig>();
	const int dim = opts.extraInt("dim", 2);
	if (dim != 2 && dim != 3)
		throw InputError("--dim = " + std::to_string(dim) + " is out of range: must be 2 or 3");
	rig->dim = dim;
	const int n = opts.n > 0 ? opts.n : (dim == 2 ? 24 : 12);
	const double re = opts.re > 0.0 ? opts.re : 1e5;
	const double L = rig->L, U = rig->U;
	const double thickness = opts.extraDouble("thickness", 0.0254) * L;

	SolverDef def;
	def.grid.dim = dim;
	// box: x in [-upstream, length - upstream] L, y in [-height/2, height/2] L, z in [-width/2, width/2] L
	const double up = ic::positiveOption(opts, "upstream", dim == 2 ? 6.0 : 3.0);
	const double down = ic::positiveOption(opts, "length", dim == 2 ? 20.0 : 9.0) - up;
	const double half = 0.5 * ic::positiveOption(opts, "height", dim == 2 ? 12.0 : 6.0);
	const double halfZ = 0.5 * ic::positiveOption(opts, "width", 4.0);
	if (!(down > 1.0))
		throw InputError("--length must exceed --upstream + 1 (the plate and its near wake)");
	def.grid.lx = (up + down) * L;
	def.grid.ly = 2.0 * half * L;
	def.grid.nx = ic::wholeCells("--length", up + down, n);
	def.grid.ny = ic::wholeCells("--height", 2.0 * half, n);
	if (dim == 3)
	{
		def.grid.lz = 2.0 * halfZ * L;
		def.grid.nz = ic::wholeCells("--width", 2.0 * halfZ, n);
	}
	def.grid.origin_F = {-up * L, -half * L, dim == 3 ? -halfZ * L : 0.0};
	ic::tunnelBoundaries(def, U);
	if (dim == 2 && opts.has("span"))
		throw InputError("--span applies to --dim 3 only (the 2D plate is the infinite strip)");
	if (dim == 2 && opts.has("z-shift"))
		throw InputError("--z-shift applies to --dim 3 only (the 2D plate has no tips)");
	if (dim == 3)
	{
		rig->set.span = ic::positiveOption(opts, "span", 1.0);
		if (rig->set.span > 2.0 * halfZ * (1.0 + 1e-12))
			throw InputError("--span = " + ic::shown(rig->set.span) + " is out of range: must be <= --width = " +
			                 ic::shown(2.0 * halfZ) + " (chords)");
		rig->set.spanPeriodic = rig->set.span >= 2.0 * halfZ * (1.0 - 1e-12);
		rig->set.zShift = opts.extraDouble("z-shift", 0.0);
		if (!(rig->set.zShift >= 0.0 && rig->set.zShift < 1.0))
			throw InputError("--z-shift = " + ic::shown(rig->set.zShift) + " is out of range: must be in [0, 1) (cells)");
		if (rig->set.spanPeriodic)
		{
			def.bc[4].type = BcType::Periodic;
			def.bc[5].type = BcType::Periodic;
		}
	}
	// uniform inflow by default (every recorded run); --ti adds synthetic turbulence
	rig->turbulence = ic::attachInflowTurbulence(def, opts, U, L, n, 0.0);
	rig->set.ti = rig->turbulence ? rig->turbulence->def().intensity : 0.0;
	rig->set.tl = rig->turbulence ? rig->turbulence->def().length_scale / L : 0.0;
	ic::lesTunnelSettings(def, opts, U, L, re, "quick");
	rig->set.advection = def.advection;
	rig->solver = std::make_unique<Solver>(def);
	ic::attachLesFromOptions(*rig->solver, opts);
	ic::uniformStart(*rig->solver, U);

	IbmParams ip = ic::ibmParamsFromOptions(opts);
	rig->ibm = std::make_unique<ImmersedBoundary>(makeImmersedBoundary(*rig->solver, ip));
	BodyDef body;
	body.name = "plate";
	body.shape.kind = ShapeKind::Plate;
	// edge retraction in cells (docs/models/ibm.md section 2)
	rig->set.retraction = opts.extraDouble("retraction", 0.3);  // range checked by the body (bodies.cpp)
	body.shape.retraction = rig->set.retraction * L / n;
	rig->set.wall = ic::wallFromOptions(opts, kRigWall);
	body.shape.wall = rig->set.wall;
	// a span-periodic sheet is the period plus both retractions, so that its markers (cell-centred
	// subdivisions of the retracted span) are evenly spaced across the periodic Z faces
	const double W = rig->set.span * L + (rig->set.spanPeriodic ? 2.0 * body.shape.retraction : 0.0);
	body.shape.size = Eigen::Vector3d(L, thickness, W);
	body.state.p_GB = Eigen::Vector3d(0.0, 0.0, rig->set.zShift * L / n);
	body.state.w_WB = Eigen::Vector3d(0.0, 0.0, omegaStar * U / L);
	rig->id = rig->ibm->addBody(body);
	attachToSolver(*rig->solver, *rig->ibm);
	rig->A = dim == 2 ? L : L * rig->set.span * L;
	rig->q = 0.5 * def.rho * U * U;
	return rig;
}

}  // namespace wb::fluid_cases::rig

#endif
