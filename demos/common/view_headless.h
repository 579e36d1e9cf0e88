// windborne demos: an offscreen OpenGL context with no display, for wb_view --headless: EGL on
// Mesa's surfaceless platform (EGL_MESA_platform_surfaceless; the llvmpipe software rasteriser
// when there is no GPU), a pbuffer of w x h pixels, desktop GL with the compatibility profile.
#ifndef WINDBORNE_DEMOS_VIEW_HEADLESS_H
#define WINDBORNE_DEMOS_VIEW_HEADLESS_H

#include <string>

#include "canvas.h"

namespace wb {

class HeadlessGl
{
public:
	// makes the context current; throws wb::InputError if EGL cannot give one (the message says
	// which call failed) or if the size is outside [16, 8192] pixels
	HeadlessGl(int width, int height);
	~HeadlessGl();
	HeadlessGl(const HeadlessGl&) = delete;
	HeadlessGl& operator=(const HeadlessGl&) = delete;

	int width() const { return m_width; }
	int height() const { return m_height; }
	// the GL_RENDERER string ("llvmpipe (LLVM 15.0.6, 256 bits)")
	std::string renderer() const;
	// the colour buffer after glFinish(), top row first
	Canvas read() const;

private:
	void release();  // the context, the surface and the display connection

	int m_width, m_height;
	void* m_display = nullptr;
	void* m_surface = nullptr;
	void* m_context = nullptr;
};

}  // namespace wb

#endif
