#include "laserslam/sim/routes.h"

#include <algorithm>

#include "laserslam/common/error.h"
#include "laserslam/sim/worlds.h"

namespace laserslam {
namespace {

using Eigen::Vector2d;

std::vector<WalkWaypoint> walk(const std::vector<Vector2d>& points) {
  std::vector<WalkWaypoint> route;
  for (const auto& p : points) route.push_back({p, false, 0.0});
  return route;
}

std::vector<SurveyMarker> numbered(const std::vector<Vector2d>& points) {
  std::vector<SurveyMarker> markers;
  for (std::size_t i = 0; i < points.size(); ++i) {
    markers.push_back({(i < 9 ? "M0" : "M") + std::to_string(i + 1), points[i]});
  }
  return markers;
}

}  // namespace

std::vector<WalkWaypoint> corridor_walk() { return walk({{1.0, 6.0}, {39.0, 6.0}, {39.0, 16.5}}); }

std::vector<SurveyMarker> corridor_markers() {
  std::vector<Vector2d> points;
  for (int k = 0; k < 12; ++k) points.emplace_back(3.0 + 3.0 * k, 6.0);
  for (const double y : {8.5, 11.0, 13.5, 16.0}) points.emplace_back(39.0, y);
  return numbered(points);
}

std::vector<WalkWaypoint> room_walk() {
  return walk({{1.0, 1.0}, {6.0, 1.0}, {6.0, 7.0}, {1.0, 7.0}, {1.0, 4.0}, {4.0, 4.0}, {1.0, 1.0}});
}

std::vector<SurveyMarker> room_markers() {
  // On the straight parts of the walk, at least 1 m from its corners.
  return numbered({{2.5, 1.0},
                   {4.5, 1.0},
                   {6.0, 3.0},
                   {6.0, 5.0},
                   {4.5, 7.0},
                   {2.5, 7.0},
                   {1.0, 5.5},
                   {2.5, 4.0}});
}

std::vector<std::string> office_loop_rooms(int rooms) {
  switch (rooms) {
    case 6:
      return {"S2", "N1", "N3", "S6", "S8", "W1"};
    case 7:
      return {"S2", "N1", "N3", "S6", "N5", "S8", "W1"};
    case 8:
      return {"S2", "N1", "S4", "N3", "S6", "N5", "S8", "W1"};
    default:
      throw ConfigError("rooms",
                        "office loops visit 6, 7 or 8 rooms, not " + std::to_string(rooms));
  }
}

std::vector<WalkWaypoint> office_loop_walk(const std::vector<std::string>& rooms, double pause_s) {
  const auto all = corridor_offices();
  std::vector<OfficeRoom> visited;
  for (const auto& name : rooms) {
    const auto it =
        std::find_if(all.begin(), all.end(), [&](const OfficeRoom& r) { return r.name == name; });
    if (it == all.end()) throw ConfigError("rooms", "no office named " + name);
    visited.push_back(*it);
  }
  std::vector<WalkWaypoint> route = {{{1.0, 6.0}, false, 0.0}};
  const auto enter = [&](const OfficeRoom& room) {
    route.push_back({room.corridor_point, false, 0.0});
    route.push_back({room.door, false, 0.0});
    route.push_back({room.center, true, pause_s});
    route.push_back({room.door, false, 0.0});
    route.push_back({room.corridor_point, false, 0.0});
  };
  // The corner of the L between the rooms of the first leg (y = 6) and those of the second.
  const Vector2d corner(39.0, 6.0);
  const auto on_second_leg = [](const OfficeRoom& room) { return room.corridor_point.y() > 6.5; };
  bool turned = false;
  for (const auto& room : visited) {
    if (!turned && on_second_leg(room)) {
      route.push_back({corner, false, 0.0});
      turned = true;
    }
    enter(room);
  }
  if (!turned) route.push_back({corner, false, 0.0});
  route.push_back({{39.0, 16.5}, true, 0.0});
  turned = false;
  for (auto it = visited.rbegin(); it != visited.rend(); ++it) {
    if (!turned && !on_second_leg(*it)) {
      route.push_back({corner, false, 0.0});
      turned = true;
    }
    enter(*it);
  }
  if (!turned) route.push_back({corner, false, 0.0});
  route.push_back({{1.0, 6.0}, false, 0.0});
  return route;
}

std::vector<Vector2d> lawn_scan_points() {
  return {{1.5, 5.0},  {3.5, 5.0},  {5.5, 5.0},  {7.5, 5.0},  {8.0, 2.5},  {10.5, 2.5},
          {13.0, 2.5}, {14.0, 5.0}, {13.5, 5.0}, {13.0, 8.5}, {10.5, 9.0}, {8.5, 9.0},
          {7.0, 9.0},  {6.2, 10.8}, {3.5, 10.8}, {2.0, 9.0},  {2.0, 7.0},  {2.0, 5.8}};
}

}  // namespace laserslam
