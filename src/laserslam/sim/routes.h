#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "laserslam/sim/walker.h"

namespace laserslam {

// The routes of the built-in scenarios (docs/sim.md), in the coordinates of their worlds.

// A surveyed floor marker of the helmet experiments (before the walk gives it a time).
struct SurveyMarker {
  std::string id;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

// Corridor world: from the west end of the first leg (1, 6) to the north end of the second
// (39, 16.5), along the centre line.
std::vector<WalkWaypoint> corridor_walk();
// 16 markers on the corridor centre line, M01..M16: 12 along the first leg every 3 m, 4 along the
// second, all at least 1.5 m from the corner so that the rounded walk passes right over them.
std::vector<SurveyMarker> corridor_markers();

// Room world: a 25 m loop from (1, 1) through the 8 markers and back to the start.
std::vector<WalkWaypoint> room_walk();
std::vector<SurveyMarker> room_markers();

// The offices an office-loop walk enters (6, 7 or 8 of corridor_offices(), in walking order).
std::vector<std::string> office_loop_rooms(int rooms);
// The corridor walk entering each room (through its door to its centre, a standing pause, back
// out), to the end of the second leg, then back to the start entering the same rooms in reverse.
std::vector<WalkWaypoint> office_loop_walk(const std::vector<std::string>& rooms, double pause_s);

// Lawn: 18 scan points around and towards the table and the flower bed, so that some scans
// face them head-on (a gimbal tilts only the beams ahead, not those to the side).
std::vector<Eigen::Vector2d> lawn_scan_points();

}  // namespace laserslam
