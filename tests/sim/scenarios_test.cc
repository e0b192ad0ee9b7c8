// The built-in scenarios have the dimensions the seed papers give.
#include "laserslam/sim/scenarios.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "laserslam/common/error.h"
#include "laserslam/io/options_yaml.h"
#include "laserslam/sim/worlds.h"

namespace laserslam {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

double free_distance(const RayCaster& world, const Vector2d& from, const Vector2d& direction,
                     double z = 1.5) {
  const RayHit hit = world.cast({from.x(), from.y(), z},
                                Vector3d(direction.x(), direction.y(), 0.0).normalized(), 100.0);
  return hit.range_m;
}

ScenarioOptions with(const std::string& name, const std::vector<std::string>& overrides = {}) {
  ScenarioOptions options = scenario_defaults(name);
  for (const auto& o : overrides) set_option(options, o);
  return options;
}

TEST(Scenarios, AllSeedScenariosAreListed) {
  std::set<std::string> names;
  for (const auto& s : scenario_list()) names.insert(s.name);
  for (const auto* name :
       {"corridor-open", "corridor-closed", "corridor-obstacles", "corridor-head-motion", "room",
        "office-loop-6", "office-loop-7", "office-loop-8", "lawn", "wheelchair-outdoor"}) {
    EXPECT_EQ(names.count(name), 1U) << name;
    EXPECT_EQ(scenario_defaults(name).scenario, name);
  }
  try {
    scenario_defaults("corridor");
    FAIL();
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key(), "--scenario");
    EXPECT_NE(std::string(error.what()).find("unknown scenario 'corridor' (known: corridor-open,"),
              std::string::npos);
  }
}

TEST(Scenarios, CorridorFloorIs40By17WithAnLShapedCorridorAnd14Offices) {
  const auto world = scenario_world(with("corridor-open"));
  const Bounds2 bounds = *world->world().bounds();
  // Outer wall centre lines at x = 0, 40 and y = 0, 17 (walls 0.15 m thick).
  EXPECT_NEAR(bounds.size().x(), 40.0 + 0.15, 1e-9);
  EXPECT_NEAR(bounds.size().y(), 17.0 + 0.15, 1e-9);
  // First leg: 40 m along x between walls 2 m apart (centre lines; 1.85 m clear).
  EXPECT_NEAR(
      free_distance(*world, {20.0, 6.0}, {0, 1}) + free_distance(*world, {20.0, 6.0}, {0, -1}),
      1.85, 1e-9);
  EXPECT_NEAR(free_distance(*world, {11.0, 6.0}, {-1, 0}), 11.0 - 0.075, 1e-9);
  // Second leg: 10 m along y at x 38..40.
  EXPECT_NEAR(
      free_distance(*world, {39.0, 10.5}, {1, 0}) + free_distance(*world, {39.0, 10.5}, {-1, 0}),
      1.85, 1e-9);
  EXPECT_NEAR(free_distance(*world, {39.0, 6.0}, {0, 1}), 11.0 - 0.075, 1e-9);
  // 14 offices, each behind an open 1 m door (the beam from the corridor reaches into the room).
  const auto offices = corridor_offices();
  EXPECT_EQ(offices.size(), 14U);
  for (const auto& room : offices) {
    const Vector2d into = room.center - room.corridor_point;
    EXPECT_GT(free_distance(*world, room.corridor_point, into), into.norm()) << room.name;
    // The door is 1 m wide: 0.45 m to either side of its centre is open, 0.55 m is wall.
    const Vector2d side(-into.normalized().y(), into.normalized().x());
    EXPECT_GT(free_distance(*world, room.corridor_point + 0.45 * side, into), into.norm())
        << room.name;
    EXPECT_LT(free_distance(*world, room.corridor_point + 0.55 * side, into), 1.0) << room.name;
  }
}

TEST(Scenarios, ClosedDoorsAreShutAndObstaclesLeaveTheCorridorFree) {
  const auto closed = scenario_world(with("corridor-closed"));
  for (const auto& room : corridor_offices()) {
    // Door panel recessed 5.5 cm into the 15 cm wall.
    EXPECT_NEAR(free_distance(*closed, room.corridor_point, room.center - room.corridor_point),
                1.0 - 0.02, 1e-9)
        << room.name;
  }
  const auto obstacles = scenario_world(with("corridor-obstacles"));
  int movable = 0;
  int charts = 0;
  for (const auto& p : obstacles->world().prisms) {
    movable += p.name.rfind("movable_wall", 0) == 0 ? 1 : 0;
    charts += p.name.rfind("flip_chart", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(movable, 4);
  EXPECT_EQ(charts, 4);
  // The walking line (corridor centre) stays at least 0.35 m from every obstacle at any height.
  for (double x = 1.0; x <= 39.0; x += 0.05) {
    for (const double z : {0.05, 1.0, 1.7}) {
      EXPECT_GT(obstacles->cast({x, 6.0, z}, {0, 1, 0}, 1.0).range_m, 0.35) << x;
      EXPECT_GT(obstacles->cast({x, 6.0, z}, {0, -1, 0}, 1.0).range_m, 0.35) << x;
    }
  }
  for (double y = 7.0; y <= 16.5; y += 0.05) {
    EXPECT_GT(obstacles->cast({39.0, y, 1.7}, {1, 0, 0}, 1.0).range_m, 0.35) << y;
    EXPECT_GT(obstacles->cast({39.0, y, 1.7}, {-1, 0, 0}, 1.0).range_m, 0.35) << y;
  }
}

TEST(Scenarios, CorridorWalkPassesItsSixteenMarkersInOrder) {
  const ScenarioRun run = make_scenario(with("corridor-open"));
  ASSERT_EQ(run.markers.size(), 16U);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < run.markers.size(); ++i) {
    ids.insert(run.markers[i].id);
    if (i > 0) {
      EXPECT_GT(run.markers[i].timestamp_s, run.markers[i - 1].timestamp_s);
    }
  }
  EXPECT_EQ(ids.size(), 16U);
  EXPECT_EQ(run.markers.front().id, "M01");
  EXPECT_EQ(run.markers.back().id, "M16");
  EXPECT_NEAR(run.path_length_m, 48.2, 0.3);  // 38 m + 10.5 m, corner cut
  // The head is over the marker when the walker passes it (up to the sway of the gait).
  for (const auto& marker : run.markers) {
    const Eigen::Vector3d head = run.simulation->laser_pose(marker.timestamp_s).translation();
    EXPECT_LT((head.head<2>() - marker.position_m).norm(), 0.03) << marker.id;
  }
}

TEST(Scenarios, RoomIs7By8WithFourObstaclesAndA25mWalkThroughEightMarkers) {
  const ScenarioRun run = make_scenario(with("room"));
  const RayCaster& world = *run.world;
  EXPECT_NEAR(free_distance(world, {6.5, 4.0}, {-1, 0}) + free_distance(world, {6.5, 4.0}, {1, 0}),
              7.0, 1e-9);
  EXPECT_NEAR(free_distance(world, {2.5, 4.0}, {0, 1}) + free_distance(world, {2.5, 4.0}, {0, -1}),
              8.0, 1e-9);
  EXPECT_NEAR(run.path_length_m, 25.0, 1.5);
  ASSERT_EQ(run.markers.size(), 8U);
  // Head-level obstacles: a level beam at 1.7 m hits them.
  int seen = 0;
  for (const auto& name :
       {"movable_wall_1", "movable_wall_2", "flip_chart_1_board", "flip_chart_2_board"}) {
    const Prism* p = world.world().find_prism(name);
    ASSERT_NE(p, nullptr) << name;
    seen += p->base_m < 1.7 && p->top_m > 1.7 ? 1 : 0;
  }
  EXPECT_EQ(seen, 4);
  // Back at the start at the end.
  const auto& motion = run.simulation->motion();
  EXPECT_LT((motion.base_pose(motion.end_time_s()).translation().head<2>() - Vector2d(1, 1)).norm(),
            0.05);
}

TEST(Scenarios, OfficeLoopsEnterTheirRoomsOnTheWayOutAndBack) {
  for (const auto& [name, rooms] : std::map<std::string, std::size_t>{
           {"office-loop-6", 6}, {"office-loop-7", 7}, {"office-loop-8", 8}}) {
    const ScenarioRun run = make_scenario(with(name));
    EXPECT_EQ(run.dimensions["rooms_visited"].size(), rooms) << name;
    const Motion& motion = run.simulation->motion();
    std::map<std::string, int> visits;
    for (const auto& room : corridor_offices()) {
      bool inside = false;
      for (double t = motion.start_time_s(); t < motion.end_time_s(); t += 0.1) {
        const bool now = (motion.base_pose(t).translation().head<2>() - room.center).norm() < 0.2;
        if (now && !inside) ++visits[room.name];
        inside = now;
      }
    }
    std::size_t visited = 0;
    for (const auto& [room, count] : visits) {
      EXPECT_TRUE(count == 0 || count == 2) << name << " " << room << " " << count;
      visited += count == 2 ? 1 : 0;
    }
    EXPECT_EQ(visited, rooms) << name;
    // Corridor markers are passed on the way out and on the way back; the walk ends at the start.
    EXPECT_EQ(run.markers.size(), 32U) << name;
    EXPECT_LT(
        (motion.base_pose(motion.end_time_s()).translation().head<2>() - Vector2d(1, 6)).norm(),
        0.05);
  }
}

TEST(Scenarios, LawnHasTheThesisObjectsAndSensors) {
  const ScenarioRun run = make_scenario(with("lawn"));
  const World& world = run.world->world();
  const Prism* top = world.find_prism("table_top");
  const Prism* bed = world.find_prism("flower_bed");
  ASSERT_NE(top, nullptr);
  ASSERT_NE(bed, nullptr);
  EXPECT_NEAR((top->footprint[1] - top->footprint[0]).norm(), 1.05, 1e-12);
  EXPECT_NEAR((top->footprint[2] - top->footprint[1]).norm(), 0.35, 1e-12);
  EXPECT_NEAR(top->top_m, 0.75, 1e-12);
  EXPECT_NEAR((bed->footprint[1] - bed->footprint[0]).norm(), 2.28, 1e-12);
  EXPECT_NEAR((bed->footprint[2] - bed->footprint[1]).norm(), 1.03, 1e-12);
  EXPECT_NEAR(bed->top_m, 0.3, 1e-12);
  EXPECT_EQ(run.options.laser.model, "sick-lms200");
  EXPECT_TRUE(run.simulation->setup().gps.enabled);
  EXPECT_TRUE(run.simulation->setup().imu.enabled);
  EXPECT_DOUBLE_EQ(run.options.gps.horizontal_noise_m, 0.02);
  EXPECT_EQ(run.simulation->setup().scan_times_s.size(), 18U * 7U);
}

TEST(Scenarios, FlowerBedIsInvisibleToLevelScansAndSeenByTiltedOnes) {
  ScenarioRun run = make_scenario(with("lawn"));
  const World& world = run.world->world();
  int bed = -1;
  int table = -1;
  for (std::size_t i = 0; i < world.prisms.size(); ++i) {
    if (world.prisms[i].name == "flower_bed") bed = static_cast<int>(i);
    if (world.prisms[i].name == "table_top") table = static_cast<int>(i);
  }
  while (run.simulation->next()) {
  }
  const LaserSimulator& laser = run.simulation->laser();
  std::map<bool, int> bed_hits;
  int table_level_hits = 0;
  for (const ScanTruth& truth : run.simulation->scan_truth()) {
    const bool tilted = truth.tilt_rad > 0.0;
    for (std::size_t i = 0; i < laser.beams(); ++i) {
      const RayHit hit = laser.beam_hit(*run.world, truth.laser_pose, i);
      bed_hits[tilted] += hit.object == bed ? 1 : 0;
      table_level_hits += !tilted && hit.object == table ? 1 : 0;
    }
  }
  EXPECT_EQ(bed_hits[false], 0);
  EXPECT_GT(bed_hits[true], 200);
  EXPECT_GT(table_level_hits, 20);
}

TEST(Scenarios, LawnObjectsAndGpsNoiseAreOptions) {
  const ScenarioRun moved =
      make_scenario(with("lawn", {"lawn.flower_bed_x_m=4.0", "lawn.flower_bed_y_m=7.0",
                                  "lawn.flower_bed_yaw_deg=90", "gps.horizontal_noise_m=0.5"}));
  const Prism* bed = moved.world->world().find_prism("flower_bed");
  Vector2d center = Vector2d::Zero();
  for (const auto& p : bed->footprint) center += 0.25 * p;
  EXPECT_TRUE(center.isApprox(Vector2d(4.0, 7.0), 1e-12));
  EXPECT_NEAR(std::abs(bed->footprint[1].y() - bed->footprint[0].y()), 2.28, 1e-12);  // turned 90°
  EXPECT_DOUBLE_EQ(moved.simulation->setup().gps.horizontal_noise_m, 0.5);
  // Options of another platform are not options here.
  ScenarioOptions lawn = scenario_defaults("lawn");
  EXPECT_THROW(set_option(lawn, "walker.speed_mps=2"), ConfigError);
  ScenarioOptions walk = scenario_defaults("corridor-open");
  EXPECT_THROW(set_option(walk, "gps.horizontal_noise_m=2"), ConfigError);
  set_option(walk, "walker.speed_mps=2");
  EXPECT_DOUBLE_EQ(walk.walker.speed_mps, 2.0);
  set_option(walk, "walker.speed_mps=-1");
  EXPECT_THROW(walk.validate(), ConfigError);
}

TEST(Scenarios, WheelchairLoopHasLandmarksAndAUTrap) {
  const ScenarioRun run = make_scenario(with("wheelchair-outdoor"));
  EXPECT_EQ(run.options.laser.model, "sick-lms100");
  EXPECT_EQ(run.options.laser.beams, 541);
  EXPECT_TRUE(run.simulation->setup().odometry.enabled);
  EXPECT_EQ(run.options.log_pose, LogPose::kOdometry);
  EXPECT_NEAR(run.path_length_m, 150.0, 3.0);
  EXPECT_GE(run.dimensions["poles"].as<int>(), 10);
  EXPECT_GE(run.dimensions["trees"].as<int>(), 8);
  // The trap: inside the U, walls left, right and ahead (north); open behind (south).
  const RayCaster& world = *run.world;
  const Vector2d inside(30.0, 43.5);
  EXPECT_LT(free_distance(world, inside, {1, 0}, 0.45), 1.5);
  EXPECT_LT(free_distance(world, inside, {-1, 0}, 0.45), 1.5);
  EXPECT_LT(free_distance(world, inside, {0, 1}, 0.45), 1.6);
  EXPECT_GT(free_distance(world, inside, {0, -1}, 0.45), 4.0);
}

}  // namespace
}  // namespace laserslam
