// windborne demos: a scene configuration file run live for wb_view: the Scene (scene.h) built
// from the file (scene_config.h) and stepped on demand, seen through a Replay whose bodies' rows
// are the scene's recorded rows plus the current state, so the replay's renderer draws the live
// Bullet world with the same code and the same pose data as a wb_scene output folder.
//
// World axes X along-wind, Y up (ground y = 0), Z crosswind; SI units.
#ifndef WINDBORNE_DEMOS_VIEW_LIVE_H
#define WINDBORNE_DEMOS_VIEW_LIVE_H

#include <memory>
#include <string>
#include <vector>

#include "scene.h"
#include "scene_config.h"
#include "view_replay.h"

namespace wb {

class LiveScene
{
public:
	// reads and validates the scene file; throws wb::InputError (FILE:LINE: key, value, range)
	explicit LiveScene(const std::string& path);
	LiveScene(const LiveScene&) = delete;
	LiveScene& operator=(const LiveScene&) = delete;

	// steps the scene until its time reaches min(t, duration()) [s] (never backwards) and brings
	// replay() up to date; throws wb::InputError naming dt when the plugin's guards stop the run
	void advanceTo(double t);
	// the bodies as a wb_scene folder lists them (plates, then roof sheets), their rows up to
	// time(); t_begin = 0, t_end = duration() (the time bar shows the run's progress)
	const Replay& replay() const { return m_replay; }
	double time() const { return m_scene->time(); }  // [s]
	double duration() const { return m_config.duration; }  // the file's duration [s]
	// the time between recorded rows, record_every dt [s]
	double recordInterval() const;

private:
	void refresh();

	SceneConfig m_config;
	std::unique_ptr<Scene> m_scene;
	Replay m_replay;
	std::vector<std::size_t> m_copied;  // recorded rows already copied, per body
};

}  // namespace wb

#endif
