// windborne demos: wb_view's interactive window (GLFW, OpenGL 2.1) around a ReplayRenderer.
//
// Mouse: left drag orbits, right drag (or shift + left drag) pans, the wheel zooms; a click or
// drag on the time bar at the bottom seeks. Keys: space pause/play, right/left arrow one recorded
// step forward/back (and pause), up/down play twice as fast/slow, Home/End the first/last time,
// R resets the camera, Esc or Q quits. The title shows the time [s], the speed and the state.
#ifndef WINDBORNE_DEMOS_VIEW_WINDOW_H
#define WINDBORNE_DEMOS_VIEW_WINDOW_H

#include "view_live.h"
#include "view_render.h"

namespace wb {

// Opens a width x height window and plays `replay` from its first time at real speed until the
// window is closed. Throws wb::InputError if no window can be opened (no display).
void runViewerWindow(const Replay& replay, const OrbitCamera& camera, int width, int height);
// The same for a scene run live: the simulation advances with wall time times the speed (at most
// 0.1 s of wall time per frame, so a slow scene plays slower rather than stalling) up to the
// file's duration; space pauses and resumes it, the right arrow advances it by one recorded
// interval, a click on the time bar runs it forward to that time; time cannot go back (left
// arrow and Home do nothing). Throws wb::InputError as runViewerWindow, or when the run stops.
void runLiveWindow(LiveScene& live, const OrbitCamera& camera, int width, int height);

}  // namespace wb

#endif
