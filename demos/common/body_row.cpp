#include "body_row.h"

namespace wb {

FlightRow bodyStateRow(const btRigidBody* b, double t, long step)
{
	FlightRow r;
	r.t = t;
	r.step = step;
	const btTransform& X = b->getCenterOfMassTransform();
	r.x_WP = X.getOrigin();
	r.q_WP = X.getRotation();
	r.v_WP = b->getLinearVelocity();
	r.w_WP = b->getAngularVelocity();
	return r;
}

}  // namespace wb
