#include "windborne/precision.h"

#include <BulletDynamics/Dynamics/btRigidBody.h>

namespace wb {

void precisionGuard()
{
	// setDamping(btScalar, btScalar) is non-virtual: with a float/double mismatch this reference
	// cannot be resolved and the link fails instead of corrupting memory at run time.
	void (btRigidBody::*fn)(btScalar, btScalar) = &btRigidBody::setDamping;
	(void)fn;
}

}  // namespace wb
