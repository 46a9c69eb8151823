// The random missions of a campaign's plan dispersion (the paper's second series: 5-15
// waypoints, up to 1.2 km).
#include "scenarios/plan_generator.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>

namespace msh::scenarios {
namespace {

using autonomy::MissionPlan;
using autonomy::Task;
using autonomy::Waypoint;
using autonomy::WaypointKind;

MissionPlan base_plan() {
  MissionPlan b;
  b.name = "base";
  b.default_speed_mps = 4.0;
  b.default_acceptance_radius_m = 1.5;
  Waypoint t;
  t.kind = WaypointKind::kTakeoff;
  t.p_W = {0, 0, 12.0};
  Waypoint w;
  w.kind = WaypointKind::kWaypoint;
  w.p_W = {50, 0, 15.0};  // the cruise altitude is the highest waypoint's
  w.speed_mps = 6.0;
  Task science;
  science.id = "rock";
  science.payload = autonomy::ScienceTask{"rock_outcrop", 10.0, std::nullopt};
  Task search;
  search.id = "search";
  search.payload = autonomy::LandingSiteSearchTask{};
  w.tasks = {science, search};
  b.waypoints = {t, w};
  return b;
}

double horizontal_length(const MissionPlan& p) {
  double len = 0.0;
  for (std::size_t i = 1; i + 1 < p.waypoints.size(); ++i) {
    len += (p.waypoints[i].p_W - p.waypoints[i - 1].p_W).head<2>().norm();
  }
  return len;
}

TEST(PlanGenerator, TakeoffWaypointsLandInTheBasePlansStyle) {
  PlanDispersion d;
  d.waypoints = 7;
  d.length_m = 700.0;
  engine::Rng rng(5);
  const MissionPlan p = generate_plan(base_plan(), d, rng);
  EXPECT_EQ(p.name, "base-random");
  ASSERT_EQ(p.waypoints.size(), 9U);  // takeoff, 7 waypoints, land
  EXPECT_EQ(p.waypoints.front().kind, WaypointKind::kTakeoff);
  EXPECT_EQ(p.waypoints.front().p_W, Eigen::Vector3d(0, 0, 15.0));
  EXPECT_EQ(p.waypoints.back().kind, WaypointKind::kLand);
  EXPECT_EQ(p.waypoints.back().p_W.head<2>(), p.waypoints[7].p_W.head<2>());  // at the last
  for (std::size_t i = 1; i <= 7; ++i) {
    const Waypoint& w = p.waypoints[i];
    EXPECT_EQ(w.kind, WaypointKind::kWaypoint);
    EXPECT_EQ(w.id, "wp" + std::to_string(i));
    EXPECT_EQ(w.p_W.z(), 15.0);
    EXPECT_EQ(w.speed_mps, 6.0);
    EXPECT_EQ(w.acceptance_radius_m, 1.5);
  }
}

TEST(PlanGenerator, EqualLegsOfTheRequestedTotalLength) {
  PlanDispersion d;
  d.waypoints = 12;
  d.length_m = 1200.0;
  d.min_xy = {-5000, -5000};  // never reached: no leg is clipped
  d.max_xy = {5000, 5000};
  engine::Rng rng(9);
  const MissionPlan p = generate_plan(base_plan(), d, rng);
  for (std::size_t i = 1; i <= 12; ++i) {
    EXPECT_NEAR((p.waypoints[i].p_W - p.waypoints[i - 1].p_W).head<2>().norm(), 100.0, 1e-9);
  }
  EXPECT_NEAR(horizontal_length(p), 1200.0, 1e-6);
  // The plan's own statistics add the landing-site search pattern flown at its waypoint.
  EXPECT_GT(p.statistics().horizontal_m, 1200.0);
}

TEST(PlanGenerator, EveryWaypointInsideTheBox) {
  PlanDispersion d;
  d.waypoints = 15;
  d.length_m = 1200.0;  // much longer than the box is wide: the walk reflects off its sides
  d.min_xy = {-60, -40};
  d.max_xy = {80, 50};
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    engine::Rng rng(seed);
    const MissionPlan p = generate_plan(base_plan(), d, rng);
    for (const Waypoint& w : p.waypoints) {
      EXPECT_GE(w.p_W.x(), -60.0) << seed;
      EXPECT_LE(w.p_W.x(), 80.0) << seed;
      EXPECT_GE(w.p_W.y(), -40.0) << seed;
      EXPECT_LE(w.p_W.y(), 50.0) << seed;
    }
  }
}

TEST(PlanGenerator, EachBaseTaskOnceOnAFlownWaypoint) {
  PlanDispersion d;
  d.waypoints = 5;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    engine::Rng rng(seed);
    const MissionPlan p = generate_plan(base_plan(), d, rng);
    std::map<std::string, int> seen;
    for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
      for (const Task& t : p.waypoints[i].tasks) {
        ++seen[t.id];
        EXPECT_EQ(p.waypoints[i].kind, WaypointKind::kWaypoint) << t.id;
      }
    }
    EXPECT_EQ(seen, (std::map<std::string, int>{{"rock", 1}, {"search", 1}})) << seed;
  }
}

TEST(PlanGenerator, APureFunctionOfTheRng) {
  PlanDispersion d;
  engine::Rng a(3), b(3), c(4);
  const MissionPlan pa = generate_plan(base_plan(), d, a);
  const MissionPlan pb = generate_plan(base_plan(), d, b);
  const MissionPlan pc = generate_plan(base_plan(), d, c);
  ASSERT_EQ(pa.waypoints.size(), pb.waypoints.size());
  bool differs = false;
  for (std::size_t i = 0; i < pa.waypoints.size(); ++i) {
    EXPECT_EQ(pa.waypoints[i].p_W, pb.waypoints[i].p_W);
    differs = differs || pa.waypoints[i].p_W != pc.waypoints[i].p_W;
  }
  EXPECT_TRUE(differs);
}

TEST(PlanGenerator, RefusesAPlanWithoutWaypoints) {
  PlanDispersion d;
  d.waypoints = 0;
  engine::Rng rng(1);
  EXPECT_THROW(generate_plan(base_plan(), d, rng), std::invalid_argument);
}

}  // namespace
}  // namespace msh::scenarios
