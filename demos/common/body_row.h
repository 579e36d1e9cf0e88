// windborne demos: one recorded row of a body's trajectory, shared by wb_flight's flights
// (flight.h), the scenes (scene.h), their CSV and ParaView writers and wb_view.
//
// World axes X along-wind, Y up (ground y = 0), Z crosswind; SI units.
#ifndef WINDBORNE_DEMOS_BODY_ROW_H
#define WINDBORNE_DEMOS_BODY_ROW_H

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

namespace wb {

// One trajectory row: the state at time t and the aerodynamic load computed from that state
// (the load applied in the step that starts at t). World frame, centroid, SI; the columns of
// wb_flight's CSV.
struct FlightRow {
	double t = 0;            // [s]
	btVector3 x_WP{0, 0, 0};   // [m]
	btQuaternion q_WP{0, 0, 0, 1};
	btVector3 v_WP{0, 0, 0};   // [m/s]
	btVector3 w_WP{0, 0, 0};   // [rad/s]
	btVector3 F_W{0, 0, 0};    // aerodynamic force only [N]
	btVector3 M_W{0, 0, 0};    // aerodynamic moment about the centroid [N m]
	long step = 0;           // step index (t = step dt)
};

// The row of `body`'s state now (centroid position, orientation, velocities in world), at time t
// [s] and step index `step`; the loads F_W, M_W are left zero.
FlightRow bodyStateRow(const btRigidBody* body, double t, long step);

}  // namespace wb

#endif
