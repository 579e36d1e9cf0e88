// windborne Python module: scenes of plates and box buildings in a wind (demos/common/scene.h),
// defined, built and stepped from Python.
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "csv_columns.h"
#include "flight.h"
#include "python_signals.h"
#include "scene.h"
#include "windborne/errors.h"

namespace py = pybind11;

namespace wb::python {

namespace {

using Vec = std::array<double, 3>;
using Quat = std::array<double, 4>;  // (w, x, y, z), the order of the trajectory CSV

Vec toVec(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btVector3 fromVec(const Vec& v) { return btVector3(v[0], v[1], v[2]); }
Quat toQuat(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }
btQuaternion fromQuat(const Quat& q) { return btQuaternion(q[1], q[2], q[3], q[0]); }

// a definition struct with the keyword fields set on its defaults; an unknown name is an error
template <class T>
T withFields(const T& defaults, const py::kwargs& fields, const char* type)
{
	py::object obj = py::cast(defaults);
	for (const auto& f : fields) {
		const std::string name = f.first.cast<std::string>();
		if (name.rfind("__", 0) == 0 || !py::hasattr(obj, name.c_str()))
			throw InputError(std::string(type) + " has no field '" + name + "'");
		py::setattr(obj, name.c_str(), f.second);
	}
	return obj.cast<T>();
}

// a vector field of a struct as a 3-tuple [unit]
template <class T, class C>
void vecField(C& cls, const char* name, btVector3 T::*member, const char* doc)
{
	cls.def_property(
	    name, [member](const T& d) { return toVec(d.*member); }, [member](T& d, const Vec& v) { d.*member = fromVec(v); }, doc);
}

py::array_t<double> stateArray(const Scene& s, int width, void (*fill)(const btRigidBody&, double*))
{
	py::array_t<double> a({static_cast<py::ssize_t>(s.plateCount()), static_cast<py::ssize_t>(width)});
	auto m = a.mutable_unchecked<2>();
	for (int i = 0; i < s.plateCount(); ++i) fill(*s.plate(i).body(), m.mutable_data(i, 0));
	return a;
}

void fillPosition(const btRigidBody& b, double* out)
{
	const btVector3 x = b.getCenterOfMassPosition();
	for (int k = 0; k < 3; ++k) out[k] = x[k];
}
void fillVelocity(const btRigidBody& b, double* out)
{
	for (int k = 0; k < 3; ++k) out[k] = b.getLinearVelocity()[k];
}
void fillAngularVelocity(const btRigidBody& b, double* out)
{
	for (int k = 0; k < 3; ++k) out[k] = b.getAngularVelocity()[k];
}
void fillOrientation(const btRigidBody& b, double* out)
{
	const Quat q = toQuat(b.getOrientation());
	for (int k = 0; k < 4; ++k) out[k] = q[std::size_t(k)];
}

void requirePlate(const Scene& s, int i)
{
	if (i < 0 || i >= s.plateCount())
		throw InputError("plate = " + std::to_string(i) + " is out of range: must be in [0, " + std::to_string(s.plateCount() - 1) +
		                 "]");
}

py::dict impactDict(const Scene& s, int i)
{
	requirePlate(s, i);
	const ImpactRecord& r = s.impact(i);
	py::dict d;
	d["happened"] = r.happened;
	d["t"] = r.t;
	d["x_WP"] = toVec(r.x_WP);
	d["v_WP"] = toVec(r.v_WP);
	d["w_WP"] = toVec(r.w_WP);
	d["speed"] = r.speed;
	d["kinetic_energy"] = r.kinetic_energy;
	d["momentum"] = r.momentum;
	d["hit"] = hitKindName(s.hitKind(i));
	d["building"] = s.hitBuilding(i);
	d["plate"] = s.hitPlate(i);
	return d;
}

// steps while more() holds, without the global lock, looking for Ctrl-C every 1000 steps
template <class More>
void stepWhile(Scene& s, More more)
{
	bool signalled = false;
	{
		py::gil_scoped_release release;
		for (long k = 1; !signalled && more(); ++k) {
			s.step();
			signalled = k % 1000 == 0 && pythonSignalPending();
		}
	}
	if (signalled) throw py::error_already_set();
}

}  // namespace

void bindScene(py::module_& m)
{
	m.def(
	    "orientation", [](double alpha0_deg, double yaw_deg) { return toQuat(initialOrientation(alpha0_deg, yaw_deg)); },
	    py::arg("alpha0_deg"), py::arg("yaw_deg") = 0.0,
	    "wb_flight's release orientation q0 = q(+Y, yaw) q(+Z, -alpha0) as (w, x, y, z): pitched by theta0 = -alpha0 "
	    "[deg] about +Z (alpha0 > 0 raises the upwind edge), then yawed about world +Y [deg]");

	py::class_<PlateGeometry> geometry(m, "PlateGeometry", "Plate dimensions [m]: chord along body x, span along body z, thickness along body y.");
	geometry.def(py::init([](const py::kwargs& kw) { return withFields(PlateGeometry{}, kw, "PlateGeometry"); }))
	    .def_readwrite("length", &PlateGeometry::length, "chord L [m] (default 1)")
	    .def_readwrite("width", &PlateGeometry::width, "span W [m] (default 1)")
	    .def_readwrite("thickness", &PlateGeometry::thickness, "thickness t [m] (default 0.0254)");

	py::class_<PlateDef> plate(m, "PlateDef", "A plate of a scene; keywords set fields on the reference plate (1 x 1 x 0.0254 m, 3 kg).");
	plate.def(py::init([](const py::kwargs& kw) { return withFields(defaultPlateDef(), kw, "PlateDef"); }))
	    .def_readwrite("geometry", &PlateDef::geometry, "PlateGeometry [m]")
	    .def_readwrite("mass", &PlateDef::mass, "mass [kg] (default 3), used when density <= 0")
	    .def_readwrite("density", &PlateDef::density, "density [kg/m^3] (default 0); if > 0, mass = density L W t")
	    .def_readwrite("friction", &PlateDef::friction, "Bullet contact friction [-], [0, 1] (default 0.5)")
	    .def_readwrite("restitution", &PlateDef::restitution, "Bullet contact restitution [-], [0, 1] (default 0)")
	    .def_readwrite("ccd", &PlateDef::ccd, "continuous collision detection (default True)")
	    .def_readwrite("planar", &PlateDef::planar, "constrained to the XY plane: x, y and rotation about Z (default False)")
	    .def_property(
	        "q_WP", [](const PlateDef& d) { return toQuat(d.q_WP); }, [](PlateDef& d, const Quat& q) { d.q_WP = fromQuat(q); },
	        "orientation of the plate in world, unit quaternion (w, x, y, z) (default (1, 0, 0, 0))");
	vecField(plate, "x_WP", &PlateDef::x_WP, "centroid position in world [m] (default (0, 0, 0))");
	vecField(plate, "v_WP", &PlateDef::v_WP, "centroid velocity in world [m/s] (default (0, 0, 0))");
	vecField(plate, "w_WP", &PlateDef::w_WP, "angular velocity in world [rad/s] (default (0, 0, 0))");

	py::class_<BuildingDef> building(m, "BuildingDef", "A static box building.");
	building.def(py::init([](const py::kwargs& kw) { return withFields(BuildingDef{}, kw, "BuildingDef"); }))
	    .def_readwrite("friction", &BuildingDef::friction, "Bullet contact friction [-], [0, 1] (default 0.5)")
	    .def_readwrite("restitution", &BuildingDef::restitution, "[-], [0, 1] (default 0)")
	    .def_property_readonly("roof_height", &BuildingDef::roofHeight, "height of the roof [m]");
	vecField(building, "center_W", &BuildingDef::center_W, "centre of the box in world [m] (default (0, 5, 0))");
	vecField(building, "size", &BuildingDef::size, "full extents along X, Y (height), Z [m] (default (10, 10, 8))");

	py::class_<PowerLawParams> power(m, "PowerLaw", "Power-law wind profile U(y) = u_ref (y / y_ref)^exponent, zero at y <= 0.");
	power.def(py::init([](const py::kwargs& kw) { return withFields(PowerLawParams{}, kw, "PowerLaw"); }))
	    .def_readwrite("u_ref", &PowerLawParams::u_ref, "speed at y_ref [m/s] (default 20)")
	    .def_readwrite("y_ref", &PowerLawParams::y_ref, "reference height [m] (default 10)")
	    .def_readwrite("exponent", &PowerLawParams::exponent, "exponent [-] (default 0.14)");
	vecField(power, "direction", &PowerLawParams::direction, "wind direction in world (default (1, 0, 0))");

	py::class_<LogLawParams> logLaw(m, "LogLaw", "Log-law wind profile U(y) = u_ref ln((y - d) / z0) / ln((y_ref - d) / z0).");
	logLaw.def(py::init([](const py::kwargs& kw) { return withFields(LogLawParams{}, kw, "LogLaw"); }))
	    .def_readwrite("u_ref", &LogLawParams::u_ref, "speed at y_ref [m/s] (default 20)")
	    .def_readwrite("y_ref", &LogLawParams::y_ref, "reference height [m] (default 10)")
	    .def_readwrite("z0", &LogLawParams::z0, "roughness length [m] (default 0.03)")
	    .def_readwrite("d", &LogLawParams::d, "zero-plane displacement [m] (default 0)");
	vecField(logLaw, "direction", &LogLawParams::direction, "wind direction in world (default (1, 0, 0))");

	py::class_<SceneWind> wind(m, "SceneWind", "The wind of a scene: kind 'power_law' (default), 'log_law' or 'uniform'.");
	wind.def(py::init([](const py::kwargs& kw) { return withFields(SceneWind{}, kw, "SceneWind"); }))
	    .def_property(
	        "kind",
	        [](const SceneWind& w) {
		        return w.kind == SceneWind::Kind::Uniform ? "uniform" : w.kind == SceneWind::Kind::LogLaw ? "log_law" : "power_law";
	        },
	        [](SceneWind& w, const std::string& k) {
		        if (k == "uniform") w.kind = SceneWind::Kind::Uniform;
		        else if (k == "power_law") w.kind = SceneWind::Kind::PowerLaw;
		        else if (k == "log_law") w.kind = SceneWind::Kind::LogLaw;
		        else throw InputError("wind.kind = '" + k + "' is not accepted: must be one of uniform, power_law, log_law");
	        },
	        "'uniform', 'power_law' or 'log_law'")
	    .def_readwrite("power_law", &SceneWind::power_law, "PowerLaw profile (kind 'power_law')")
	    .def_readwrite("log_law", &SceneWind::log_law, "LogLaw profile (kind 'log_law')")
	    .def_readwrite("ramp", &SceneWind::ramp,
	                   "storm ramp [m/s^2], >= 0 (default 0: steady): the field is scaled by min(ramp t / U_ref, 1)")
	    .def_readwrite("building_wake", &SceneWind::building_wake,
	                   "True: the wind solver's mean 3D flow around buildings[0] inside its solved box (needs a power or "
	                   "log profile and the building on the ground; default False)")
	    .def_readwrite("wake_cells_per_height", &SceneWind::wake_cells_per_height,
	                   "solver cells across the building's height, [4, 32] (default 8)")
	    .def_readwrite("wake_spin_up", &SceneWind::wake_spin_up,
	                   "solver time before averaging, in H / U(H), (0, 1000] (default 20)")
	    .def_readwrite("wake_average", &SceneWind::wake_average,
	                   "solver averaging time, in H / U(H), (0, 1000] (default 40)");
	vecField(wind, "uniform_W", &SceneWind::uniform_W, "u_air_W everywhere [m/s] (kind 'uniform'; default (20, 0, 0))");

	py::class_<SceneDef> def(m, "SceneDef",
	                         "Everything a scene needs. Defaults: ground, no buildings, no plates, power-law wind 20 m/s at "
	                         "10 m, model 'qs3d', dt = 1 ms, every step recorded.");
	def.def(py::init([](const py::kwargs& kw) { return withFields(SceneDef{}, kw, "SceneDef"); }))
	    .def_readwrite("ground", &SceneDef::ground, "static ground plane y = 0 (default True)")
	    .def_readwrite("ground_friction", &SceneDef::ground_friction, "[-], [0, 1] (default 0.5)")
	    .def_readwrite("ground_restitution", &SceneDef::ground_restitution, "[-], [0, 1] (default 0)")
	    .def_readwrite("wind", &SceneDef::wind, "SceneWind")
	    .def_readwrite("model", &SceneDef::model, "force model: none, qs1, qs2, qs3d (default 'qs3d')")
	    .def_readwrite("aero", &SceneDef::aero, "False: bare Bullet without the aerodynamics plugin (default True)")
	    .def_readwrite("air_density", &SceneDef::air_density, "rho [kg/m^3] (default 1.225)")
	    .def_readwrite("dt", &SceneDef::dt, "Bullet substep [s], in (0, 0.1] (default 0.001)")
	    .def_readwrite("record_every", &SceneDef::record_every, "keep every N-th step in the trajectories; 0: none (default 1)")
	    .def_property(
	        "cn90", [](const SceneDef& d) { return d.model_options.cn90; }, [](SceneDef& d, double v) { d.model_options.cn90 = v; },
	        "broadside normal-force coefficient C_N90 [-] (default 1.17)")
	    .def_property(
	        "coefficients", [](const SceneDef& d) { return d.model_options.coefficient_file; },
	        [](SceneDef& d, const std::string& f) { d.model_options.coefficient_file = f; },
	        "rotating-plate coefficient table (CSV); '' for the ESTIMATE defaults")
	    .def_property_readonly("buildings", [](const SceneDef& d) { return d.buildings; }, "the buildings (copies)")
	    .def_property_readonly("plates", [](const SceneDef& d) { return d.plates; }, "the plates (copies)")
	    .def(
	        "add_building", [](SceneDef& d, const BuildingDef& b) { d.buildings.push_back(b); return d.buildings.size() - 1; },
	        py::arg("building"), "appends a building; returns its index")
	    .def(
	        "add_plate", [](SceneDef& d, const PlateDef& p) { d.plates.push_back(p); return d.plates.size() - 1; }, py::arg("plate"),
	        "appends a plate; returns its index");

	py::class_<Scene>(m, "Scene",
	                  "A Bullet world (double precision, gravity (0, -9.81, 0) m/s^2) with the ground, the buildings and the "
	                  "plates of a SceneDef in its wind; every step is one Bullet substep of dt.")
	    .def(py::init<const SceneDef&>(), py::arg("definition"), "validates the definition (ValueError naming the field)")
	    .def(
	        "step",
	        [](Scene& s, long n) {
		        if (n < 0) throw InputError("n = " + std::to_string(n) + " is out of range: must be >= 0");
		        long done = 0;
		        stepWhile(s, [&] { return done++ < n; });
	        },
	        py::arg("n") = 1,
	        "advances n substeps of dt (SimulationError if a guard trips); Ctrl-C stops it after a whole step "
	        "(KeyboardInterrupt)")
	    .def(
	        "run_until",
	        [](Scene& s, double t_end) {
		        requireFinite("t_end", t_end, "s");
		        stepWhile(s, [&] { return s.time() < t_end - 0.5 * s.def().dt; });
	        },
	        py::arg("t_end"), "steps until time >= t_end - dt/2 [s], as Scene::runUntil")
	    .def_property_readonly("time", &Scene::time, "simulated time [s]")
	    .def_property_readonly("steps", &Scene::steps, "substeps taken")
	    .def_property_readonly("plate_count", &Scene::plateCount)
	    .def_property_readonly(
	        "x_WP", [](const Scene& s) { return stateArray(s, 3, fillPosition); }, "centroid positions [m], (plates, 3)")
	    .def_property_readonly(
	        "v_WP", [](const Scene& s) { return stateArray(s, 3, fillVelocity); }, "centroid velocities [m/s], (plates, 3)")
	    .def_property_readonly(
	        "w_WP", [](const Scene& s) { return stateArray(s, 3, fillAngularVelocity); }, "angular velocities [rad/s], (plates, 3)")
	    .def_property_readonly(
	        "q_WP", [](const Scene& s) { return stateArray(s, 4, fillOrientation); }, "orientations (w, x, y, z), (plates, 4)")
	    .def(
	        "mass", [](const Scene& s, int i) { requirePlate(s, i); return s.plate(i).mass(); }, py::arg("plate"), "mass [kg]")
	    .def(
	        "trajectory",
	        [](const Scene& s, int i) {
		        requirePlate(s, i);
		        return csvColumns(sceneTrajectoryCsv(s.trajectory(i)), "trajectory");
	        },
	        py::arg("plate"),
	        "the recorded rows of a plate as a dict of arrays keyed like wb_flight's trajectory CSV (t, x, y, z, qw, ..., Mz)")
	    .def("impact", &impactDict, py::arg("plate"),
	         "first contact of a plate: happened, t [s], x_WP [m], v_WP [m/s], w_WP [rad/s], speed [m/s], kinetic_energy [J], "
	         "momentum [kg m/s], hit ('none', 'ground', 'building', 'plate'), building and plate (index or -1)")
	    .def(
	        "wind_at",
	        [](const Scene& s, const Vec& x) {
		        const btVector3 x_W = fromVec(x);
		        btVector3 u_air_W;
		        s.wind().velocity(s.time(), &x_W, &u_air_W, 1);
		        return toVec(u_air_W);
	        },
	        py::arg("x_W"), "the wind velocity u_air_W [m/s] at a point x_W [m] at the current time");
}

}  // namespace wb::python
