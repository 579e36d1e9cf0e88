// wb_view: replays a trajectory CSV (wb_flight, wb_sweep) or a wb_scene output folder in 3D, or
// runs a scene file (.toml, wb_scene --config's format) live: an interactive OpenGL window
// (demos/common/view_window.h), or with --headless N PNG frames and an animated PNG rendered
// offscreen by the same renderer (EGL, Mesa; no display needed).
//
// Exit codes: 0 success (also --help, --version), 2 bad input (one line on stderr naming the
// option or file, the value and the accepted range), 1 anything unexpected. Headless output is
// rendered in memory first; the folder and its files appear only when every frame is ready.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "atomic_file.h"
#include "canvas.h"
#include "cli.h"
#include "cli11_app.h"
#include "provenance.h"
#include "view_apng.h"
#include "view_headless.h"
#include "view_live.h"
#include "view_render.h"
#include "view_replay.h"
#include "view_window.h"
#include "windborne/errors.h"

namespace {

using namespace wb;

struct ViewOptions
{
	std::string input;
	bool headless = false;
	std::string out;
	long frames = 60;
	long width = 960, height = 540;
	long fps = 15;
	double plate[3] = {1.0, 1.0, 0.0254};  // wb_flight's default plate [m]
	double yaw = -30, pitch = 15;          // [deg]
	double zoom = 1;                       // distance factor of the fitted camera
};

bool exists(const std::string& path)
{
	struct stat st;
	return ::stat(path.c_str(), &st) == 0;
}

bool isSceneFile(const std::string& path)
{
	return path.size() > 5 && path.compare(path.size() - 5, 5, ".toml") == 0;
}

OrbitCamera fittedCamera(const Replay& replay, const ViewOptions& o)
{
	OrbitCamera camera = fitOrbitCamera(replay, double(o.width) / double(o.height), o.yaw, o.pitch);
	camera.distance *= o.zoom;
	return camera;
}

// renders the frames in memory, then writes frame_0000.png ... and animation.png into o.out.
// A recorded replay: frames evenly spaced over its times, one camera. A live scene: frame k at
// t = k / fps, the scene stepped to t and the camera fitted to what has flown so far.
void writeFrames(const Replay& replay, LiveScene* live, const ViewOptions& o)
{
	HeadlessGl gl(int(o.width), int(o.height));
	ReplayRenderer renderer(replay);
	const OrbitCamera recordedCamera = fittedCamera(replay, o);
	std::vector<std::string> pngs;
	std::vector<Canvas> animation;
	for (long k = 0; k < o.frames; ++k)
	{
		double t;
		OrbitCamera camera = recordedCamera;
		if (live)
		{
			t = double(k) / double(o.fps);
			live->advanceTo(t);
			renderer.refit();
			camera = fittedCamera(replay, o);
		}
		else
			t = o.frames == 1 ? replay.t_end
			                  : replay.t_begin + (replay.t_end - replay.t_begin) * double(k) / double(o.frames - 1);
		renderer.draw(t, camera, gl.width(), gl.height());
		Canvas frame = gl.read();
		char label[64];
		std::snprintf(label, sizeof label, "t = %.3f s", t);
		frame.text(12, 10, label, Rgb{20, 20, 20}, 2);
		pngs.push_back(frame.encodePng());
		// the animation at half size (every second pixel)
		Canvas small(std::max(1, frame.width() / 2), std::max(1, frame.height() / 2));
		for (int y = 0; y < small.height(); ++y)
			for (int x = 0; x < small.width(); ++x) small.set(x, y, frame.get(2 * x, 2 * y));
		animation.push_back(std::move(small));
	}
	const std::string apng = encodeApng(animation, int(std::lround(1000.0 / o.fps)));
	if (!exists(o.out) && ::mkdir(o.out.c_str(), 0777) != 0)
		throw InputError("--out = '" + o.out + "' cannot be created: its parent folder must exist and be writable");
	for (std::size_t k = 0; k < pngs.size(); ++k)
	{
		char name[32];
		std::snprintf(name, sizeof name, "/frame_%04zu.png", k);
		writeFileAtomically(o.out + name, pngs[k]);
	}
	writeFileAtomically(o.out + "/animation.png", apng);
	const double t_last = live ? double(o.frames - 1) / double(o.fps) : replay.t_end;
	std::cout << "wb_view: " << pngs.size() << " frames of " << replay.source << (live ? " run live" : "") << " (t = "
	          << replay.t_begin << " to " << t_last << " s, " << gl.renderer() << ") and animation.png written to " << o.out << "\n";
}

int run(int argc, char** argv)
{
	CLI::App app("Replays a trajectory CSV (wb_flight, wb_sweep) or a wb_scene output folder in 3D, or runs a scene\n"
	             "file (.toml, as wb_scene --config) live: an interactive window, or with --headless N PNG frames and\n"
	             "an animated PNG, rendered offscreen with no display.\n"
	             "Mouse: left drag orbit, right drag pan, wheel zoom, click the time bar to seek. Keys: space pause,\n"
	             "arrows step / speed, Home/End, R camera, Q quit. Bad input exits with status 2.",
	             "wb_view");
	setupToolApp(app, std::string("wb_view ") + windborneVersion());
	ViewOptions o;
	app.add_option("INPUT", o.input, "trajectory CSV, wb_scene output folder (with scene.json) or scene file (.toml, run live)")->required();
	Cli11Options options(app);
	options.group("Picture", "");
	options.vector({"plate", "", "L,W,T", "m", "plate length, width and thickness of a trajectory CSV",
	                "a scene folder's scene.json gives its plates' sizes"},
	               o.plate, 3, Range::positive());
	options.number({"yaw", "", "DEG", "deg", "camera azimuth about +Y (0: from +Z)"}, o.yaw, Range::closed(-360, 360));
	options.number({"pitch", "", "DEG", "deg", "camera elevation above the horizontal"}, o.pitch, Range::closed(-89, 89));
	options.number({"zoom", "", "F", "", "camera distance as a multiple of the distance that fits the scene"}, o.zoom,
	               Range::closed(0.05, 20));
	options.integer({"width", "", "PX", "px", "image width"}, o.width, 16, 8192);
	options.integer({"height", "", "PX", "px", "image height"}, o.height, 16, 8192);
	options.group("Headless", "");
	options.flag({"headless", "", "", "", "render offscreen (no display) into --out instead of opening a window"}, o.headless);
	options.text({"out", "", "DIR", "", "headless output folder (created if missing; its parent must exist)",
	              "frame_0000.png ... and animation.png (animated PNG)"},
	             o.out);
	options.integer({"frames", "", "N", "", "headless frames, evenly spaced from the first to the last recorded time",
	                 "a scene file: frame k at t = k / fps, (N - 1) / fps at most the file's duration"},
	                o.frames, 1, 2000);
	options.integer({"fps", "", "N", "1/s", "frames per second of the animation (a scene file: also of simulated time)"},
	                o.fps, 1, 100);
	if (!parseToolCommandLine(app, argc, argv, std::cout)) return 0;
	if (o.headless && o.out.empty()) throw InputError("--headless needs --out DIR: the folder the frames are written to");
	if (!o.headless && !o.out.empty()) throw InputError("--out = '" + o.out + "' is only used with --headless");
	if (!exists(o.input))
		throw InputError("INPUT = '" + o.input + "' does not exist: must be a trajectory CSV, a wb_scene output folder or a scene file (.toml)");

	if (isSceneFile(o.input))
	{
		LiveScene live(o.input);
		if (o.headless && double(o.frames - 1) / double(o.fps) > live.duration() + 1e-9)
			throw InputError("--frames = " + std::to_string(o.frames) + " at --fps = " + std::to_string(o.fps) + " spans " +
			                 formatNumber(double(o.frames - 1) / double(o.fps)) + " s: must be at most the scene's duration, " +
			                 formatNumber(live.duration()) + " s ((frames - 1) / fps)");
		if (o.headless)
			writeFrames(live.replay(), &live, o);
		else
			runLiveWindow(live, fittedCamera(live.replay(), o), int(o.width), int(o.height));
		return 0;
	}

	PlateGeometry plate;
	plate.length = o.plate[0];
	plate.width = o.plate[1];
	plate.thickness = o.plate[2];
	const Replay replay = loadReplay(o.input, plate);
	if (o.headless)
		writeFrames(replay, nullptr, o);
	else
		runViewerWindow(replay, fittedCamera(replay, o), int(o.width), int(o.height));
	return 0;
}

}  // namespace

int main(int argc, char** argv)
{
	return wb::runToolMain("wb_view", run, argc, argv);
}
