// windborne demos: the bodies' flights for ParaView (docs/output-formats.md), written by
// wb_flight --pvd DIR and wb_scene --pvd DIR after the run:
//   DIR/bodies.pvd + DIR/bodies_NNNNNN.vtp   every body's surface (a box of length x thickness x width, or a sphere)
//       at one recorded time per file (fluid/vtk.h writeBodiesVtp): point data velocity
//       v + w x r [m/s]; cell data body_id, centroid_velocity [m/s], angular_velocity [rad/s],
//       force [N] and moment about the centroid [N m] (the aerodynamic load, world axes)
//   DIR/trajectories.vtp                     one polyline per body through every recorded row,
//       point data time [s], velocity [m/s], angular_velocity [rad/s], force [N], moment [N m];
//       cell data body_id (ASCII VTK XML PolyData)
// The values are those of the trajectory CSVs (trajectory_csv.h), row for row.
#ifndef WINDBORNE_DEMOS_PARAVIEW_OUTPUT_H
#define WINDBORNE_DEMOS_PARAVIEW_OUTPUT_H

#include <string>
#include <vector>

#include "flight.h"

namespace wb {

// One body's recorded flight (non-owning).
struct RecordedBody
{
	PlateGeometry geometry;                 // box extents along body x, y, z: length, thickness, width [m]
	const std::vector<FlightRow>* rows;     // times increasing, at least one row
	bool sphere = false;                    // a sphere of diameter geometry.length instead of the box
};

// Writes the series into `dir` (created if missing; its parent must exist). The body files are
// the recorded times of the first body at least `every` [s] apart (0: every row; the last row
// always), each body at its last row not after that time. Returns the number of body files.
// Throws wb::InputError naming --pvd for a folder that cannot be made or a non-finite value.
long writeParaViewFlights(const std::string& dir, const std::vector<RecordedBody>& bodies, double every);

// Throws wb::InputError naming --pvd unless `dir` is a folder or can be made as one (its parent
// is a folder): the tools call it before a run, so a bad path fails before any work.
void checkParaViewFolder(const std::string& dir);

// The polylines file's text (DIR/trajectories.vtp).
std::string trajectoriesVtp(const std::vector<RecordedBody>& bodies);

}  // namespace wb

#endif
