// windborne fluid: rigid immersed bodies: shapes, Lagrangian markers and rigid-body kinematics.
//
// Frames. W: world (inertial), X along-wind, Y up, Z crosswind. G: the solver grid, whose axes are
// parallel to W and whose origin translates with the body-following frame velocity V_WG(t)
// (zero for a fixed domain). B: the body frame, origin at the body centroid.
// A body's pose is given in grid coordinates (p_GB [m], R_WB = R_GB); its velocities are absolute
// (world) velocities v_WB [m/s] and w_WB [rad/s]. The markers then move in the grid with
// v_WB - V_WG + w_WB x r. In 2D (dim = 2) the grid is the XY plane, bodies rotate about +Z only,
// and volumes, forces and torques are per unit depth [m^2, N/m, N m/m].
//
// Shapes and their body-frame layout (see docs/models/ibm.md):
//   Plate   chord L along body x, thickness t along body y (the normal), span W along body z.
//           t below one marker spacing: one marker sheet on the mid-surface (zero-thickness
//           model; the thickness still sets the internal-fluid volume); otherwise a closed box.
//           In 2D the plate is a strip: a line of markers along body x, or a closed rectangle.
//   Box     full sizes (a, b, c) along body x, y, z; markers on the six faces (2D: four edges).
//   Sphere  radius R (3D); Circle radius R (2D only).
#ifndef WINDBORNE_FLUID_BODIES_H
#define WINDBORNE_FLUID_BODIES_H

#include <Eigen/Dense>
#include <vector>

namespace wb::fluid {

enum class ShapeKind
{
	Plate,
	Box,
	Sphere,
	Circle
};

// one Lagrangian marker: body-frame position [m], its volume weight Delta V_l [m^3; m^2 in 2D]
// and the unit normal of the surface it sits on, in the body frame (its sign is not used)
struct Marker
{
	Eigen::Vector3d r_B;
	double volume;
	Eigen::Vector3d n_B;
};

// What the markers impose on the fluid (docs/models/ibm.md section 3, "Wall condition").
//   NoSlip  all velocity components equal the body's (the resolved boundary layer of low-Re
//           flow; Uhlmann 2005).
//   Slip    only the normal component (impermeable, free-slip): the body-normal velocity equals
//           the body's and the tangential velocity is left to the flow. For high-Re bodies whose
//           boundary layer is far below the cell size and whose loads are pressure loads (a sheet
//           at Re ~ 1e5 with the separation fixed at its edges), where grid-scale no-slip forcing
//           acts as a friction of order rho U^2 that the real, thin boundary layer does not have.
enum class WallCondition
{
	NoSlip,
	Slip
};

// The geometry of a rigid body. Defaults describe a 1 m square plate of zero thickness.
struct ShapeDef
{
	ShapeKind kind = ShapeKind::Plate;
	// Plate: (L, t, W) = (chord, thickness, span) [m]; Box: full sizes along body x, y, z [m].
	// In 2D the z entry is ignored. t may be 0 (zero-thickness plate); all others > 0.
	Eigen::Vector3d size = Eigen::Vector3d(1.0, 0.0, 1.0);
	// Sphere / Circle radius [m] (> 0)
	double radius = 0.5;
	// retraction of the markers into the body [m] (Breugem 2012 uses about 0.3 dx). A closed body's
	// surface moves inwards; a zero-thickness plate's sheet keeps its plane and its edges move in
	// (chord and span shrink by twice the retraction). 0 <= retraction < half the smallest size
	// (of the chord and span for a zero-thickness plate, of the thickness for a resolved one)
	double retraction = 0.0;
	// the condition the markers impose (see WallCondition)
	WallCondition wall = WallCondition::NoSlip;
};

// Markers of a shape in the body frame. spacing [m] is the target marker spacing (about the
// cell size h), h [m] the shell thickness that turns an area into a marker volume
// (Delta V_l = A_l h, Uhlmann 2005). dim is 2 or 3. Throws InputError on an invalid shape or a
// shape that does not exist in that dimension (Circle in 3D, Sphere in 2D).
std::vector<Marker> generateMarkers(const ShapeDef& shape, int dim, double spacing, double h);

// Volume of the body [m^3; m^2 per unit depth in 2D] (the fluid it encloses, used by the
// internal-fluid term) and the matching unit-density inertia tensor about the centroid in the
// body frame [m^5; in 2D only the zz entry, m^4 per unit depth].
double shapeVolume(const ShapeDef& shape, int dim);
Eigen::Matrix3d shapeUnitInertia(const ShapeDef& shape, int dim);

// Rigid-body state: pose in grid coordinates plus absolute velocities (frames as above).
struct RigidState
{
	Eigen::Vector3d p_GB = Eigen::Vector3d::Zero();     // centroid in grid coordinates [m]
	Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();  // body-to-world rotation
	Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();     // centroid velocity in world [m/s]
	Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();     // angular velocity in world [rad/s]
};

// The state advanced by dt [s] with constant velocities: p += (v_WB - V_WG) dt,
// R = exp(dt [w_WB]x) R (exact rotation about a fixed axis). V_WG [m/s] is the frame velocity.
RigidState advanceRigid(const RigidState& s, const Eigen::Vector3d& V_WG, double dt);

// A rotation matrix from a quaternion (w, x, y, z), normalised first; throws InputError if its
// norm is not finite and positive.
Eigen::Matrix3d rotationFromQuaternion(double w, double x, double y, double z);

}  // namespace wb::fluid

#endif
