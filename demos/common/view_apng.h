// windborne demos: an animated PNG (APNG, the PNG extension with acTL/fcTL/fdAT chunks that
// browsers and most image viewers play; viewers without APNG support show the first frame) of
// equal-sized canvas frames, 8-bit RGB, zlib deflate, played in a loop.
#ifndef WINDBORNE_DEMOS_VIEW_APNG_H
#define WINDBORNE_DEMOS_VIEW_APNG_H

#include <string>
#include <vector>

#include "canvas.h"

namespace wb {

// The file's bytes. Each frame is shown for delay_ms milliseconds, in [1, 65535]. Throws
// wb::InputError if there is no frame, the frames differ in size or the delay is out of range.
std::string encodeApng(const std::vector<Canvas>& frames, int delay_ms);

}  // namespace wb

#endif
