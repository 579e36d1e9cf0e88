// windborne fluid: private helpers of the immersed-boundary code (ibm.cpp, bodies.cpp).
#ifndef WINDBORNE_FLUID_IBM_DETAIL_H
#define WINDBORNE_FLUID_IBM_DETAIL_H

#include <string>

namespace wb::fluid::detail {

// throws the fluid library's input-error type with this message
[[noreturn]] void inputError(const std::string& message);

}  // namespace wb::fluid::detail

#endif
