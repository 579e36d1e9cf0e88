// windborne demos: a scene of plates, box buildings and ground in a wind, shared by wb_scene, the
// demo tests and bench_aero (Box2D's rule: samples, tests and benchmarks run the same scene code).
//
// World: btDiscreteDynamicsWorld in double precision, gravity (0, -9.81, 0) m/s^2 set explicitly
// (Bullet's default is -10, bullet-notes 2.7), sequential-impulse solver, dbvt broadphase.
// Axes X along-wind, Y up (ground y = 0), Z crosswind; SI units. Every step is exactly one Bullet
// substep of dt: stepSimulation(dt, 0) (bullet-notes 1.5).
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

// The wind of a scene.
struct SceneWind
{
	enum class Kind { Uniform, PowerLaw };
	Kind kind = Kind::PowerLaw;
	btVector3 uniform_W{20, 0, 0};  // Uniform: u_air_W everywhere [m/s]
	PowerLawParams power_law;        // PowerLaw: U(y) = u_ref (y / y_ref)^a, zero at y <= 0
};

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
};

// Throws wb::InputError naming the first bad field (plates[i].mass, buildings[i].size, dt ...).
void validate(const SceneDef& def);

// What a plate first hit.
enum class HitKind { None, Ground, Building, Plate };
const char* hitKindName(HitKind k);  // "none", "ground", "building", "plate"

// One trajectory row: the state at time t and the aerodynamic load computed from that state (the
// load applied in the step that starts at t). World frame, about the centroid, SI. Same columns
// as wb_flight's CSV.
struct TrajectoryRow
{
	double t = 0;                  // [s]
	btVector3 x_WP{0, 0, 0};       // [m]
	btQuaternion q_WP{0, 0, 0, 1};
	btVector3 v_WP{0, 0, 0};       // [m/s]
	btVector3 w_WP{0, 0, 0};       // [rad/s]
	btVector3 F_W{0, 0, 0};        // aerodynamic force [N]
	btVector3 M_W{0, 0, 0};        // aerodynamic moment about the centroid [N m]
	long step = 0;                 // t = step dt
};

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

	btDiscreteDynamicsWorld* world() { return m_world.get(); }
	AeroPlugin* plugin() { return m_plugin.get(); }  // nullptr when def.aero is false
	const WindField& wind() const { return *m_wind; }
	const btRigidBody* groundBody() const { return m_groundBody.get(); }
	const btRigidBody* buildingBody(int i) const { return m_buildingBodies.at(std::size_t(i)).get(); }

private:
	void record(std::vector<TrajectoryRow>& rows, int i) const;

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
// "thickness": T}, ...]} in metres (plate body axes: length along x, thickness y, width z).
std::string sceneDescriptionJson(const Scene& scene);
// The name of plate i's trajectory CSV in a scene output folder ("scene_plate_07.csv").
std::string scenePlateFileName(int i);
// The plates' flights for ParaView in `dir` (paraview_output.h: bodies.pvd, bodies_NNNNNN.vtp every
// `every` seconds, trajectories.vtp), the same rows as the trajectory CSVs. Returns the number of
// body files; throws wb::InputError naming --pvd.
long writeSceneParaView(const Scene& scene, const std::string& dir, double every);

// The benchmark scene: n plates (1.0 x 1.0 x 0.0254 m, 3 kg) on a cubic lattice with `spacing`
// [m] between centroids (far enough apart never to touch during the benchmark), starting at
// y = 100 m, pitched by a fixed sequence of angles about +Z (planar, as QS2 requires), drifting
// with the wind (v_WP = U e_x: debris in transit; every plate moves more than its CCD threshold
// per step from the start, so bare and aerodynamic runs do the same CCD work); no ground, no
// buildings, model qs2, uniform wind U along +X, no trajectories.
SceneDef makeBenchmarkScene(int n, double spacing = 6.0, double wind = 20.0, double dt = 1e-3);

}  // namespace wb

#endif
