// windborne demos: what wb_view shows, read from a tool's output: the bodies' recorded
// trajectories (trajectory_csv.h), their plate sizes and the scene's buildings.
//
// Sources: a trajectory CSV of one flight (wb_flight --out, wb_sweep's flight_a<alpha0>_traj.csv;
// the plate size is given by the caller, the CSV does not record it), or a wb_scene output folder
// (scene.json names the buildings and each plate's and roof sheet's CSV and size; scene_impacts.csv
// gives the plates' first impacts). World axes X along-wind, Y up (ground y = 0), Z crosswind; SI units.
#ifndef WINDBORNE_DEMOS_VIEW_REPLAY_H
#define WINDBORNE_DEMOS_VIEW_REPLAY_H

#include <string>
#include <vector>

#include <LinearMath/btQuaternion.h>
#include <LinearMath/btVector3.h>

#include "flight.h"
#include "scene.h"

namespace wb {

// One recorded body: a plate (body axes: length along x, thickness along y, width along z).
struct ReplayBody
{
	std::string name;               // "plate 3", "sheet 0" or the CSV's file name
	PlateGeometry geometry;         // [m]
	std::vector<FlightRow> rows;    // at least one row, times increasing
	btVector3 colour{0.85, 0.1, 0.1};  // display colour, components in [0, 1]
	bool impact = false;            // a first impact is recorded
	double t_impact = 0;            // [s]
	btVector3 x_impact{0, 0, 0};    // centroid at the first impact [m]
};

struct Replay
{
	std::string source;                  // the path it was read from
	std::vector<BuildingDef> buildings;
	std::vector<ReplayBody> bodies;      // at least one
	double t_begin = 0, t_end = 0;       // time span of all rows [s]
};

// The pose of a body at time t [s]: position interpolated linearly and orientation by slerp
// between the two rows around t; before the first row the first, after the last row the last
// (a body that has stopped recording stays where it was).
struct BodyPose
{
	btVector3 x_WP{0, 0, 0};
	btQuaternion q_WP{0, 0, 0, 1};
};
BodyPose poseAt(const ReplayBody& body, double t);
// Index of the last row with time <= t (0 before the first row).
std::size_t rowAt(const ReplayBody& body, double t);

// The display colour of body i (a fixed palette of 12, as wb_scene's picture).
btVector3 replayColour(int i);

// Reads a trajectory CSV (a file) or a wb_scene output folder (a directory). `plate` is the size of
// a CSV's plate. Throws wb::InputError naming the path and the problem (missing scene.json, a
// bad row, a non-positive size).
Replay loadReplay(const std::string& path, const PlateGeometry& plate);

}  // namespace wb

#endif
