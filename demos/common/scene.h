// windborne demos: a scene of plates, box buildings and ground in a wind, shared by wb_scene, the
// demo tests and bench_aero (Box2D's rule: samples, tests and benchmarks run the same scene code).
//
// World: btDiscreteDynamicsWorld in double precision, gravity (0, -9.81, 0) m/s^2 set explicitly
// (Bullet's default is -10, third_party_notes/bullet.md), sequential-impulse solver, dbvt broadphase.
// Axes X along-wind, Y up (ground y = 0), Z crosswind; SI units. Every step is exactly one Bullet
// substep of dt: stepSimulation(dt, 0) (third_party_notes/bullet.md).
#ifndef WINDBORNE_DEMOS_SCENE_H
#define WINDBORNE_DEMOS_SCENE_H

#include <memory>
#include <string>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/ConstraintSolver/btSequentialImpulseConstraintSolver.h>
#include <BulletDynamics/Dynamics/btDiscreteDynamicsWorld.h>

#include <BulletDynamics/ConstraintSolver/btFixedConstraint.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>

#include "body_row.h"
#include "roof.h"
#include "windborne/cfd/building_wake.h"
#include "windborne/aero_plugin.h"
#include "windborne/force_model.h"
#include "windborne/plate.h"
#include "windborne/wind_field.h"

namespace wb {

// A static box building.
struct BuildingDef
{
	btVector3 center_W{0, 5, 0};  // centre of the box [m] (centre y = height / 2 for a building on the ground)
	btVector3 size{10, 10, 8};    // full extents along X, Y (height), Z [m], each > 0
	double friction = 0.5;        // Bullet contact friction [-], [0, 1]
	double restitution = 0.0;     // [-], [0, 1]
	double roofHeight() const { return center_W.y() + 0.5 * size.y(); }  // [m]
};

// The wind of a scene. With ramp > 0 the whole field is scaled by min(ramp t / U_ref, 1): the
// speed at the reference height rises as ramp * t until it reaches U_ref (|uniform_W| for a
// uniform wind), then holds (a storm ramp; a uniform wind then blows U = ramp t everywhere).
struct SceneWind
{
	enum class Kind { Uniform, PowerLaw, LogLaw };
	Kind kind = Kind::PowerLaw;
	btVector3 uniform_W{20, 0, 0};  // Uniform: u_air_W everywhere [m/s]
	PowerLawParams power_law;        // PowerLaw: U(y) = u_ref (y / y_ref)^a, zero at y <= 0
	LogLawParams log_law;            // LogLaw: U(y) = u_ref ln(y / z0) / ln(y_ref / z0) (wind_field.h)
	double ramp = 0.0;               // [m/s^2], >= 0; 0: steady
	// the wind solver's mean 3D flow around buildings[0] (cfd::BuildingWake) instead of the bare
	// profile inside the solved box; needs a power or log profile and the building on the ground
	bool building_wake = false;
	double wake_cells_per_height = 8.0;  // cells across the building's height, [4, 32]
	double wake_spin_up = 20.0;          // time before averaging, in H / U(H), (0, 1000]
	double wake_average = 40.0;          // averaging time, in H / U(H), (0, 1000]
};
// U_ref of the wind's kind: |uniform_W|, power_law.u_ref or log_law.u_ref [m/s].
double referenceSpeed(const SceneWind& w);

// Everything a scene needs. Defaults: ground, no buildings, no plates, power-law wind 20 m/s at
// 10 m, QS3D, dt = 1 ms, every step recorded.
struct SceneDef
{
	bool ground = true;              // static plane y = 0
	double ground_friction = 0.5;    // [-], [0, 1]
	double ground_restitution = 0.0; // [-], [0, 1]
	std::vector<BuildingDef> buildings;
	std::vector<PlateDef> plates;
	SceneWind wind;
	std::string model = "qs3d";      // force-model registry name (force_model.h)
	ForceModelOptions model_options;
	bool aero = true;                // false: bare Bullet, no plugin (the benchmark baseline)
	double air_density = 1.225;      // rho [kg/m^3], > 0
	double dt = 1e-3;                // Bullet substep [s], in (0, 0.1]
	long record_every = 1;           // keep every N-th step in the trajectories; 0: no trajectories
	std::vector<std::string> plate_models;  // per plate: registry name, "" = model; empty = all `model`
	std::vector<RoofDef> roofs;      // gable roofs with fastened sheets on buildings (roof.h)
};

// Throws wb::InputError naming the first bad field (plates[i].mass, buildings[i].size, dt ...).
void validate(const SceneDef& def);
// The wind solver's run for wind.building_wake: buildings[0] as a 3D box, the scene's profile at
// the inflow, a box 3 H upstream, 8 H downstream (then a 2 H fringe), 5 H high and 3 H beyond
// each side wall, cells of H / wake_cells_per_height.
cfd::BuildingWakeDef buildingWakeDef(const SceneDef& def);

// What a plate first hit.
enum class HitKind { None, Ground, Building, Plate };
const char* hitKindName(HitKind k);  // "none", "ground", "building", "plate"

// What happened to one roof sheet (roof.h).
struct SheetRecord
{
	int roof = 0;               // index in SceneDef::roofs
	int index = 0;              // index in its roof's sheets
	RoofZone zone = RoofZone::H;  // the EN 1991-1-4 zone covering most of it
	double cp_net = 0;          // area-weighted cpe,10 - cpi [-]
	double area = 0;            // [m^2]
	double strength = 0;        // withdrawal load that frees it, sheetStrength() [N]
	std::vector<double> capacities;  // of its fasteners [N]
	int fasteners_broken = 0;
	bool failed = false;        // all fasteners broken: released to the force model
	double t_fail = 0;          // start of the step from which it flies [s]
	double u_fail = 0;          // wind speed at the ridge height then [m/s]
	btVector3 x_fail{0, 0, 0};  // centroid then [m]
	bool grounded = false;      // has touched the ground since (its lowest corner at y <= 0.02 m)
	double t_ground = 0;        // end of the step in which it first did [s]
	btVector3 x_ground{0, 0, 0};  // centroid then [m]
};

// One trajectory row of a plate or sheet: the rows of wb_flight (body_row.h), same CSV columns.
using TrajectoryRow = FlightRow;

class Scene
{
public:
	explicit Scene(const SceneDef& def);  // validates; throws wb::InputError
	~Scene();
	Scene(const Scene&) = delete;
	Scene& operator=(const Scene&) = delete;

	// one substep of dt; throws wb::SimulationError if the plugin's guards trip
	void step();
	// steps until time() >= t_end - dt/2
	void runUntil(double t_end);

	double time() const { return m_steps * m_def.dt; }  // [s]
	long steps() const { return m_steps; }
	const SceneDef& def() const { return m_def; }

	int plateCount() const { return static_cast<int>(m_plates.size()); }
	Plate& plate(int i);
	const Plate& plate(int i) const;
	const std::vector<TrajectoryRow>& trajectory(int i) const;
	// the plugin's first-contact record of plate i (happened = false without aero)
	const ImpactRecord& impact(int i) const;
	HitKind hitKind(int i) const;
	// index of the building hit by plate i, or -1
	int hitBuilding(int i) const;
	// index of the plate hit by plate i, or -1
	int hitPlate(int i) const;

	// roof sheets, over all roofs in order (roof 0's sheets first)
	int sheetCount() const { return static_cast<int>(m_sheets.size()); }
	Plate& sheet(int i);
	const Plate& sheet(int i) const;
	const SheetRecord& sheetRecord(int i) const;
	const std::vector<TrajectoryRow>& sheetTrajectory(int i) const;
	// first contact once the force model took over (happened = false before: attached or lifting off)
	const ImpactRecord& sheetImpact(int i) const;
	HitKind sheetHitKind(int i) const;
	// the wind speed at roof r's ridge height above the building's centre at time t [m/s]
	double roofWindSpeed(int r, double t) const;
	const RoofGeometry& roofGeometryOf(int r) const { return m_roofGeometry.at(std::size_t(r)); }

	btDiscreteDynamicsWorld* world() { return m_world.get(); }
	AeroPlugin* plugin() { return m_plugin.get(); }  // nullptr when def.aero is false
	const WindField& wind() const { return *m_wind; }
	const btRigidBody* groundBody() const { return m_groundBody.get(); }
	const btRigidBody* buildingBody(int i) const { return m_buildingBodies.at(std::size_t(i)).get(); }

private:
	struct SheetState;
	void record(std::vector<TrajectoryRow>& rows, const btRigidBody* b) const;
	void updateRoofs();
	HitKind kindOf(const ImpactRecord& r) const;
	ForceModel* modelFor(const std::string& name);

	SceneDef m_def;
	std::unique_ptr<btDefaultCollisionConfiguration> m_config;
	std::unique_ptr<btCollisionDispatcher> m_dispatcher;
	std::unique_ptr<btDbvtBroadphase> m_broadphase;
	std::unique_ptr<btSequentialImpulseConstraintSolver> m_solver;
	std::unique_ptr<btDiscreteDynamicsWorld> m_world;
	std::unique_ptr<btStaticPlaneShape> m_groundShape;
	std::unique_ptr<btRigidBody> m_groundBody;
	std::vector<std::unique_ptr<btBoxShape>> m_buildingShapes;
	std::vector<std::unique_ptr<btRigidBody>> m_buildingBodies;
	std::vector<std::unique_ptr<Plate>> m_plates;
	std::unique_ptr<WindField> m_wind;
	std::unique_ptr<ForceModel> m_model;
	std::vector<std::pair<std::string, std::unique_ptr<ForceModel>>> m_plateModels;  // per-plate models by name
	std::vector<RoofGeometry> m_roofGeometry;
	std::vector<std::unique_ptr<btConvexHullShape>> m_roofShapes;
	std::vector<std::unique_ptr<btRigidBody>> m_roofBodies;  // the attic prisms (static)
	std::vector<std::unique_ptr<Plate>> m_sheets;
	std::vector<SheetState> m_sheetState;
	std::vector<SheetRecord> m_sheetRecords;
	std::vector<std::vector<TrajectoryRow>> m_sheetRows;
	std::unique_ptr<AeroPlugin> m_plugin;
	std::vector<std::vector<TrajectoryRow>> m_rows;
	std::vector<TrajectoryRow> m_pending;  // state at the start of the current step
	long m_steps = 0;
};

// The trajectory CSV of one plate: header t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,Fx,Fy,Fz,Mx,My,Mz.
std::string sceneTrajectoryCsv(const std::vector<TrajectoryRow>& rows);
// The impact table: plate,t,x,y,z,speed,kinetic_energy,momentum,hit (hit = ground|building|plate);
// one line per plate that hit something, in plate order.
std::string impactTableCsv(const Scene& scene);
// The scene's geometry as JSON, for viewers of the output folder: {"buildings": [{"center": [x,y,z],
// "size": [sx,sy,sz]}, ...], "plates": [{"trajectory": "scene_plate_00.csv", "length": L, "width": W,
// "thickness": T}, ...], "sheets": [the roof sheets alike, "scene_sheet_00.csv", ...]} in metres
// (body axes: length along x, thickness y, width z).
std::string sceneDescriptionJson(const Scene& scene);
// The name of plate i's trajectory CSV in a scene output folder ("scene_plate_07.csv").
std::string scenePlateFileName(int i);
// The plates' and roof sheets' flights for ParaView in `dir` (paraview_output.h: bodies.pvd, bodies_NNNNNN.vtp every
// `every` seconds, trajectories.vtp), the same rows as the trajectory CSVs. Returns the number of
// body files; throws wb::InputError naming --pvd.
long writeSceneParaView(const Scene& scene, const std::string& dir, double every);

// The roof-sheet table: sheet,roof,index,face,zone,cp_net,area,strength,fasteners,fasteners_broken,
// failed,t_fail,u_fail,x_fail,y_fail,z_fail,landed,t_land,x_land,y_land,z_land,hit,grounded,
// t_ground,x_ground,z_ground; one line per sheet (failed/landed/grounded 0 or 1; landed: its first
// contact with anything once in free flight, hit what it was; grounded: its first touch of the
// ground; the columns of what did not happen are empty).
std::string sheetTableCsv(const Scene& scene);

// The benchmark scene: n plates (1.0 x 1.0 x 0.0254 m, 3 kg) on a cubic lattice with `spacing`
// [m] between centroids (far enough apart never to touch during the benchmark), starting at
// y = 100 m, pitched by a fixed sequence of angles about +Z (planar, as QS2 requires), drifting
// with the wind (v_WP = U e_x: debris in transit; every plate moves more than its CCD threshold
// per step from the start, so bare and aerodynamic runs do the same CCD work); no ground, no
// buildings, model qs2, uniform wind U along +X, no trajectories.
SceneDef makeBenchmarkScene(int n, double spacing = 6.0, double wind = 20.0, double dt = 1e-3);

}  // namespace wb

#endif
