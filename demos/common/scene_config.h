// windborne demos: a scene described by a configuration file (TOML, read through config_file.h),
// the input of `wb_scene --config FILE`; the keys are documented in docs/tools/scene.md.
//
// Every error is one wb::InputError line that starts with "FILE:LINE:" and names the key, its value
// and the accepted range; a key the reader does not know is refused with the list of known keys.
#ifndef WINDBORNE_DEMOS_SCENE_CONFIG_H
#define WINDBORNE_DEMOS_SCENE_CONFIG_H

#include <string>

#include "config_file.h"
#include "scene.h"

namespace wb {

// What a scene run writes (files in wb_scene's --out).
struct SceneOutputs
{
	bool trajectories = true;       // scene_plate_NN.csv and scene_sheet_NN.csv
	bool picture = true;            // scene.png
	double record_interval = 0.005; // time between trajectory rows [s], >= dt
};

// A scene and how long to run it.
struct SceneConfig
{
	SceneDef def;
	double duration = 8.0;          // simulated time [s], (0, 600]
	SceneOutputs outputs;
};

// Reads a scene file; the scene is validated (validate(SceneDef)), its errors carrying the place
// of the table they come from.
SceneConfig readSceneConfig(const std::string& path);
// The same from a parsed tree (tests).
SceneConfig sceneConfigFrom(const config::ConfigNode& root);

// The largest dt a scene takes [s]: |omega| dt < pi/4 with omega <= 4 U / L at U up to 100 m/s.
constexpr double kSceneMaxDt = 0.005;

}  // namespace wb

#endif
