// windborne: compile- and link-time guards that Bullet is the double-precision build.
#ifndef WINDBORNE_PRECISION_H
#define WINDBORNE_PRECISION_H

#include <LinearMath/btScalar.h>

// third_party_notes/bullet.md: headers without BT_USE_DOUBLE_PRECISION plus the -float64 libraries
// link at -O0 and then corrupt memory. Link against windborne::plugin (which carries the define).
static_assert(sizeof(btScalar) == 8, "windborne needs Bullet in double precision: build with "
                                     "BT_USE_DOUBLE_PRECISION and link the -float64 libraries");

namespace wb {
// References a btScalar-signature Bullet symbol, so a float/double mix-up fails to link.
void precisionGuard();
}  // namespace wb

#endif
