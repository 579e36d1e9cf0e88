#include "view_window.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <GLFW/glfw3.h>

#include "windborne/errors.h"

namespace wb {

namespace {

struct ViewerState
{
	const Replay* replay = nullptr;
	LiveScene* live = nullptr;  // a scene run live, or nullptr for a recorded replay
	OrbitCamera camera, home;
	double t = 0;
	double speed = 1;      // simulated seconds per wall second
	bool paused = false;
	bool seeking = false;  // dragging on the time bar
	int drag = -1;         // mouse button held outside the time bar, -1 for none
	bool shift = false;
	double mx = 0, my = 0;  // last cursor position [window px]
	int width = 1, height = 1;
};

ViewerState& state(GLFWwindow* w) { return *static_cast<ViewerState*>(glfwGetWindowUserPointer(w)); }

// the recorded time after (dir = +1) or before (dir = -1) t of the first body
double stepTime(const Replay& r, double t, int dir)
{
	const ReplayBody& b = r.bodies.front();
	const std::size_t i = rowAt(b, t);
	if (dir > 0) return i + 1 < b.rows.size() ? b.rows[i + 1].t : b.rows.back().t;
	if (b.rows[i].t < t) return b.rows[i].t;
	return i > 0 ? b.rows[i - 1].t : b.rows.front().t;
}

bool onTimeBar(const ViewerState& s, double x, double y)
{
	// cursor positions are in screen coordinates; the bar is in framebuffer pixels
	const TimeBar bar = timeBar(s.width, s.height);
	return x >= bar.x0 - 4 && x <= bar.x1 + 4 && y >= bar.y0 - 6 && y <= bar.y1 + 6;
}

void onKey(GLFWwindow* w, int key, int, int action, int mods)
{
	ViewerState& s = state(w);
	s.shift = (mods & GLFW_MOD_SHIFT) != 0;
	if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
	const Replay& r = *s.replay;
	switch (key)
	{
	case GLFW_KEY_ESCAPE:
	case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
	case GLFW_KEY_SPACE:
		if (!s.paused || s.t < r.t_end || s.live) s.paused = !s.paused;
		else
		{
			s.t = r.t_begin;  // play again from the start
			s.paused = false;
		}
		break;
	case GLFW_KEY_RIGHT: s.paused = true; s.t = s.live ? s.t + s.live->recordInterval() : stepTime(r, s.t, +1); break;
	case GLFW_KEY_LEFT: s.paused = true; s.t = stepTime(r, s.t, -1); break;
	case GLFW_KEY_UP: s.speed = std::min(64.0, 2 * s.speed); break;
	case GLFW_KEY_DOWN: s.speed = std::max(1.0 / 64, 0.5 * s.speed); break;
	case GLFW_KEY_HOME: s.t = r.t_begin; break;
	case GLFW_KEY_END: s.t = r.t_end; break;
	case GLFW_KEY_R: s.camera = s.home; break;
	default: break;
	}
}

void cursorToPixels(GLFWwindow* w, double& x, double& y)
{
	int ww, wh, fw, fh;
	glfwGetWindowSize(w, &ww, &wh);
	glfwGetFramebufferSize(w, &fw, &fh);
	x *= double(fw) / std::max(1, ww);
	y *= double(fh) / std::max(1, wh);
}

void onButton(GLFWwindow* w, int button, int action, int mods)
{
	ViewerState& s = state(w);
	double x, y;
	glfwGetCursorPos(w, &x, &y);
	cursorToPixels(w, x, y);
	s.mx = x;
	s.my = y;
	if (action == GLFW_RELEASE)
	{
		s.drag = -1;
		s.seeking = false;
		return;
	}
	if (button == GLFW_MOUSE_BUTTON_LEFT && onTimeBar(s, x, y))
	{
		s.seeking = true;
		s.t = timeAtBar(timeBar(s.width, s.height), *s.replay, x);
		return;
	}
	s.drag = (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_SHIFT)) ? GLFW_MOUSE_BUTTON_RIGHT : button;
}

void onCursor(GLFWwindow* w, double x, double y)
{
	ViewerState& s = state(w);
	cursorToPixels(w, x, y);
	const double dx = x - s.mx, dy = y - s.my;
	s.mx = x;
	s.my = y;
	if (s.seeking)
		s.t = timeAtBar(timeBar(s.width, s.height), *s.replay, x);
	else if (s.drag == GLFW_MOUSE_BUTTON_LEFT)
		s.camera.orbit(-0.3 * dx, 0.3 * dy);
	else if (s.drag == GLFW_MOUSE_BUTTON_RIGHT || s.drag == GLFW_MOUSE_BUTTON_MIDDLE)
		s.camera.pan(-dx / s.height, dy / s.height);
}

void onScroll(GLFWwindow* w, double, double dy)
{
	state(w).camera.zoom(std::pow(0.9, dy));
}

struct GlfwLibrary
{
	GlfwLibrary()
	{
		if (!glfwInit())
			throw InputError("wb_view: no window can be opened (GLFW could not initialise: no display?): use --headless --out DIR");
	}
	~GlfwLibrary() { glfwTerminate(); }
};

}  // namespace

namespace {

void runWindow(const Replay& replay, LiveScene* live, const OrbitCamera& camera, int width, int height)
{
	GlfwLibrary glfw;
	glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 2);
	glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 1);
	glfwWindowHint(GLFW_SAMPLES, 4);
	GLFWwindow* window = glfwCreateWindow(width, height, "wb_view", nullptr, nullptr);
	if (!window) throw InputError("wb_view: no OpenGL 2.1 window can be opened: use --headless --out DIR");
	glfwMakeContextCurrent(window);
	glfwSwapInterval(1);
	ViewerState s;
	s.replay = &replay;
	s.live = live;
	s.camera = s.home = camera;
	s.t = replay.t_begin;
	glfwSetWindowUserPointer(window, &s);
	glfwSetKeyCallback(window, onKey);
	glfwSetMouseButtonCallback(window, onButton);
	glfwSetCursorPosCallback(window, onCursor);
	glfwSetScrollCallback(window, onScroll);
	ReplayRenderer renderer(replay);
	double wall = glfwGetTime();
	std::string title;
	while (!glfwWindowShouldClose(window))
	{
		const double now = glfwGetTime();
		const double elapsed = live ? std::min(0.1, now - wall) : now - wall;
		if (!s.paused && !s.seeking) s.t += s.speed * elapsed;
		wall = now;
		if (s.t >= replay.t_end)
		{
			s.t = replay.t_end;
			s.paused = true;
		}
		s.t = std::max(s.t, replay.t_begin);
		if (live)
		{
			// the simulation only runs forward
			s.t = std::max(s.t, live->time());
			live->advanceTo(s.t);
			renderer.refit();
		}
		glfwGetFramebufferSize(window, &s.width, &s.height);
		renderer.draw(s.t, s.camera, std::max(1, s.width), std::max(1, s.height));
		char buf[400];
		std::snprintf(buf, sizeof buf, "wb_view: %s   t = %.3f s of %.3f s   speed x%g%s%s", replay.source.c_str(), s.t,
		              replay.t_end, s.speed, live ? "   live" : "", s.paused ? "   [paused]" : "");
		if (title != buf)
		{
			title = buf;
			glfwSetWindowTitle(window, buf);
		}
		glfwSwapBuffers(window);
		glfwPollEvents();
	}
	glfwDestroyWindow(window);
}

}  // namespace

void runViewerWindow(const Replay& replay, const OrbitCamera& camera, int width, int height)
{
	runWindow(replay, nullptr, camera, width, height);
}

void runLiveWindow(LiveScene& live, const OrbitCamera& camera, int width, int height)
{
	runWindow(live.replay(), &live, camera, width, height);
}

}  // namespace wb
