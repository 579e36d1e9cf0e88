// windborne demos: roof sheets held by fasteners on a gable roof, loaded by the roof's pressure
// coefficients until they fail (docs/models/roof-failure.md).
//
// A gable (duopitch) roof sits on a box building (BuildingDef): ridge along Z over the building's
// centre, the two faces pitched at `pitch` from the eaves (the box top) up to the ridge. The wind
// blows along +X, normal to the ridge (EN 1991-1-4 direction theta = 0 deg); face 0 is the
// windward face (x below the ridge), face 1 the leeward one.
//
// Loads on an attached sheet (quasi-steady, mean wind):
//   q = rho U(h)^2 / 2 at the ridge height h (EN 1991-1-4 7.2.2: z_e = h for a roof)
//   Cp_net = cpe,10 (zone, pitch) - cpi   (external minus internal, uplift negative)
//   F_n = -Cp_net q A along the sheet's outward normal (A = sheet area)
//   withdrawal load on the fasteners L = F_n - m g cos(pitch)
// cpe,10 are EN 1991-1-4:2005 Table 7.4a (duopitch roofs, theta = 0 deg, the uplift values) in the
// zones F, G, H (windward) and I, J (leeward) of its Figure 7.8, linear in the pitch between the
// tabulated 5, 15, 30 and 45 deg; a sheet takes the area-weighted mean over the zones it covers.
//
// Fasteners share L by tributary area among the ones still intact (each carries L a_i / sum a_j);
// one whose share reaches its capacity breaks, and the others take its share at once. A sheet
// whose fasteners all broke is released: it lifts off under the same roof pressure (no drag) until
// it is liftoff_height off its place, then flies under the scene's force model.
#ifndef WINDBORNE_DEMOS_ROOF_H
#define WINDBORNE_DEMOS_ROOF_H

#include <cstdint>
#include <string>
#include <vector>

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

namespace wb {

struct BuildingDef;

// Sheets of one face must keep this clearance [m] (touching sheets would be in contact).
constexpr double kSheetClearance = 0.005;

// EN 1991-1-4 Figure 7.8 zones of a duopitch roof for wind normal to the ridge.
enum class RoofZone { F, G, H, I, J };
const char* roofZoneName(RoofZone z);  // "F" ... "J"

// cpe,10 of EN 1991-1-4 Table 7.4a (theta = 0 deg, uplift values) [-], linear in the pitch
// between the tabulated pitches; pitch in [5, 45] deg, else InputError.
double duopitchCpe(RoofZone zone, double pitch_deg);

// One roof sheet on a face of a gable roof. Defaults: a 1.8 m x 0.8 m steel sheet of 6 kg
// held by 2 x 2 fasteners of 800 N each, without scatter.
struct SheetDef
{
	int face = 0;               // 0 windward, 1 leeward
	double s = 1.0;             // distance along the slope from the eave to the sheet's centre [m]
	double z = 0.0;             // crosswind offset of the centre from the building's centre [m]
	double length = 1.8;        // along the slope [m], > 0
	double width = 0.8;         // along Z [m], > 0
	double thickness = 0.01;    // collision thickness [m], > 0
	double mass = 6.0;          // [kg], > 0
	int fasteners_along = 2;    // fastener grid along the slope, 1..20 (one per equal cell)
	int fasteners_across = 2;   // fastener grid along Z, 1..20
	double capacity = 800.0;    // mean withdrawal capacity of one fastener [N], > 0
	double capacity_cov = 0.0;  // coefficient of variation of the capacity [-], [0, 1]; > 0: lognormal
	std::vector<double> capacities;  // per fastener [N], each > 0, row-major; empty: from capacity, capacity_cov
};

// A gable roof on building `building` with its sheets. Defaults: pitch 15 deg, cpi = +0.2
// (EN 1991-1-4 7.2.9(6) Note 2, the more onerous of +0.2 and -0.3 for roof uplift), seed 1.
struct RoofDef
{
	int building = 0;           // index in SceneDef::buildings
	double pitch_deg = 15.0;    // [deg], [5, 45] (Table 7.4a's range)
	double cpi = 0.2;           // internal pressure coefficient [-], [-1, 1]
	double gap = 0.02;          // clearance between the roof surface and a sheet's underside [m], > 0
	double liftoff_height = 1.0;  // a released sheet keeps the roof pressure until this far off its place [m], > 0
	std::uint64_t seed = 1;     // of the capacity scatter
	std::vector<SheetDef> sheets;
};

// A roof's geometry on its building: eave height, ridge height, span (along X), length (along Z).
struct RoofGeometry
{
	double x_eave0 = 0, x_ridge = 0, x_eave1 = 0;  // windward eave, ridge, leeward eave [m]
	double z_min = 0, z_max = 0;                   // gable ends [m]
	double y_eave = 0, y_ridge = 0;                // [m]
	double pitch = 0;                              // [rad]
	double slope_length = 0;                       // eave to ridge along the slope [m]
	double e = 0;                                  // EN 1991-1-4 e = min(b, 2h) [m]
};
RoofGeometry roofGeometry(const RoofDef& roof, const BuildingDef& building);

// Where a sheet sits: its centroid, orientation (plate x along the slope, y the outward normal,
// z along Z), outward unit normal and the plan rectangle it covers.
struct SheetPlacement
{
	btVector3 x_WP{0, 0, 0};
	btQuaternion q_WP{0, 0, 0, 1};
	btVector3 n_W{0, 1, 0};
	double x0 = 0, x1 = 0, z0 = 0, z1 = 0;  // plan footprint [m]
};
SheetPlacement placeSheet(const RoofGeometry& g, const RoofDef& roof, const SheetDef& sheet);

// The area-weighted net Cp (cpe,10 - cpi) over the zones a sheet covers, and the zone covering
// most of it.
struct SheetCp
{
	double cp_net = 0;
	RoofZone main_zone = RoofZone::H;
};
SheetCp sheetCp(const RoofGeometry& g, const RoofDef& roof, const SheetDef& sheet);

// Fastener capacities of every sheet of a roof [N], in sheet order, fasteners in row-major order
// (along the slope, then across): the sheet's explicit list, the mean, or lognormal draws with the
// mean and CoV from one generator seeded with roof.seed (the same seed gives the same capacities
// on every platform).
std::vector<std::vector<double>> fastenerCapacities(const RoofDef& roof);

// The withdrawal load at which a sheet with these fastener capacities (equal tributary areas,
// load shared among the intact ones) loses its last fastener [N]: max_k (n - k) c_(k) over the
// capacities sorted ascending (Daniels' bundle strength); the sum when all are equal.
double sheetStrength(std::vector<double> capacities);

// Throws wb::InputError naming the first bad field ("roofs[0].sheets[3].capacity = 0 N is out of
// range: must be > 0 N"), a sheet that leaves its face, or two sheets that overlap.
void validate(const RoofDef& roof, const std::vector<BuildingDef>& buildings, const std::string& prefix);

}  // namespace wb

#endif
