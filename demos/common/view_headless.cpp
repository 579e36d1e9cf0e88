#include "view_headless.h"

#include <cstdio>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include "windborne/errors.h"

namespace wb {

namespace {

[[noreturn]] void fail(const std::string& call)
{
	char code[16];
	std::snprintf(code, sizeof code, "0x%04x", unsigned(eglGetError()));
	throw InputError("headless rendering: " + call + " failed (EGL error " + code +
	                 "): needs Mesa's EGL with the surfaceless platform (Debian libegl-mesa0)");
}

}  // namespace

HeadlessGl::HeadlessGl(int width, int height) : m_width(width), m_height(height)
{
	if (width < 16 || width > 8192 || height < 16 || height > 8192)
		throw InputError("frame size = " + std::to_string(width) + "x" + std::to_string(height) +
		                 " px is out of range: each side must be in [16, 8192]");
	const auto getPlatformDisplay =
	    reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
	if (!getPlatformDisplay) fail("eglGetProcAddress(eglGetPlatformDisplayEXT)");
	EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
	if (display == EGL_NO_DISPLAY) fail("eglGetPlatformDisplayEXT(surfaceless)");
	EGLint major = 0, minor = 0;
	if (!eglInitialize(display, &major, &minor)) fail("eglInitialize");
	m_display = display;
	try
	{
		const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
		                                EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
		EGLConfig config;
		EGLint count = 0;
		if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) fail("eglChooseConfig");
		const EGLint surfaceAttribs[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
		m_surface = eglCreatePbufferSurface(display, config, surfaceAttribs);
		if (m_surface == EGL_NO_SURFACE) fail("eglCreatePbufferSurface");
		if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API)");
		m_context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
		if (m_context == EGL_NO_CONTEXT) fail("eglCreateContext");
		if (!eglMakeCurrent(display, m_surface, m_surface, m_context)) fail("eglMakeCurrent");
	}
	catch (...)
	{
		release();
		throw;
	}
}

HeadlessGl::~HeadlessGl()
{
	release();
}

void HeadlessGl::release()
{
	EGLDisplay display = m_display;
	eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
	if (m_context != EGL_NO_CONTEXT) eglDestroyContext(display, m_context);
	if (m_surface != EGL_NO_SURFACE) eglDestroySurface(display, m_surface);
	eglTerminate(display);
	m_context = EGL_NO_CONTEXT;
	m_surface = EGL_NO_SURFACE;
}

std::string HeadlessGl::renderer() const
{
	const GLubyte* s = glGetString(GL_RENDERER);
	return s ? reinterpret_cast<const char*>(s) : "";
}

Canvas HeadlessGl::read() const
{
	glFinish();
	std::vector<unsigned char> rgba(std::size_t(m_width) * m_height * 4);
	glPixelStorei(GL_PACK_ALIGNMENT, 1);
	glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
	Canvas c(m_width, m_height);
	// GL's rows start at the bottom
	for (int y = 0; y < m_height; ++y)
		for (int x = 0; x < m_width; ++x)
		{
			const unsigned char* p = &rgba[(std::size_t(m_height - 1 - y) * m_width + x) * 4];
			c.set(x, y, Rgb{p[0], p[1], p[2]});
		}
	return c;
}

}  // namespace wb
