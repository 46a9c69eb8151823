// The prior map (where the orbital DEM has no data) and SelectLandingSite's use of it.
#include "autonomy/prior_map.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "autonomy/bt/factory.hpp"
#include "autonomy/lsd/landing_site.hpp"
#include "autonomy/nodes/register_mission_nodes.hpp"
#include "autonomy/testing/fake_connector.hpp"

namespace msh::autonomy::nodes {
namespace {

// 1 m cells over x, y in [-10, 10]; cells with x >= 4 (the east) have no data.
PriorMap east_unknown() {
  const int n = 21;
  std::vector<std::uint8_t> known(static_cast<std::size_t>(n) * n, 1);
  for (int r = 0; r < n; ++r) {
    for (int c = 14; c < n; ++c)
      known[static_cast<std::size_t>(r) * n + static_cast<std::size_t>(c)] = 0;
  }
  return PriorMap(n, n, 1.0, Eigen::Vector2d(-10.0, -10.0), std::move(known));
}

TEST(PriorMap, FootprintKnownOnlyClearOfNodataAndInsideTheMap) {
  const PriorMap map = east_unknown();
  EXPECT_FALSE(map.empty());
  EXPECT_TRUE(map.footprint_known({0.0, 0.0}, 1.5));
  // The disc reaches x = 2.5; cells up to 3.5 feed its ground: x = 3 is known, x = 4 not.
  EXPECT_TRUE(map.footprint_known({1.0, 0.0}, 1.5));
  // Reaching x = 3.1: the x = 4 cell's support (3 .. 5) meets it.
  EXPECT_FALSE(map.footprint_known({1.6, 0.0}, 1.5));
  EXPECT_FALSE(map.footprint_known({6.0, 0.0}, 1.5));  // over the nodata itself
  // Outside the map: no data either.
  EXPECT_FALSE(map.footprint_known({-9.0, 0.0}, 1.5));
  EXPECT_FALSE(map.footprint_known({-30.0, 0.0}, 1.5));
  EXPECT_FALSE(map.footprint_known({0.0, std::nan("")}, 1.5));
  // No prior map: nothing kept out.
  EXPECT_TRUE(PriorMap().footprint_known({1e6, 0.0}, 1.0));
  EXPECT_THROW(PriorMap(2, 2, 1.0, Eigen::Vector2d::Zero(), {1, 1, 1}), std::invalid_argument);
  EXPECT_THROW(PriorMap(2, 2, 0.0, Eigen::Vector2d::Zero(), {1, 1, 1, 1}), std::invalid_argument);
}

// The FakeConnector with a prior map.
class MappedConnector final : public Connector {
 public:
  MappedConnector(testing::FakeConnector& inner, PriorMap map)
      : inner_(inner), map_(std::move(map)) {}
  [[nodiscard]] TimeNs now() const override { return inner_.now(); }
  [[nodiscard]] const VehicleTelemetry& telemetry() const override { return inner_.telemetry(); }
  bool request_mode(FlightMode mode) override { return inner_.request_mode(mode); }
  bool arm() override { return inner_.arm(); }
  bool disarm() override { return inner_.disarm(); }
  bool send_setpoint(const Setpoint& s) override { return inner_.send_setpoint(s); }
  bool poll_depth_frame(DepthFrame* f) override { return inner_.poll_depth_frame(f); }
  [[nodiscard]] const PriorMap* prior_map() const override { return &map_; }

 private:
  testing::FakeConnector& inner_;
  PriorMap map_;
};

TEST(PriorMap, SelectLandingSiteRefusesSitesOverNodata) {
  testing::FakeConnector vehicle;
  MappedConnector conn(vehicle, east_unknown());
  GlobalBlackboard blackboard;
  MissionContext ctx;
  ctx.connector = &conn;
  ctx.blackboard = &blackboard;
  bt::Factory factory;
  register_mission_nodes(factory, &ctx);
  factory.set_clock([&] { return vehicle.now(); });
  vehicle.mutable_telemetry().estimate.p_W = {5.0, 0.0, 8.0};
  lsd::LandingSite over_hole;  // closest to the vehicle, but on unknown ground
  over_hole.id = 1;
  over_hole.position = {5.5, 0.0, 0.0};
  over_hole.confidence = 0.99;
  lsd::LandingSite edge;  // known under the footprint, not under its landing margin
  edge.id = 2;
  edge.position = {1.7, 0.0, 0.0};
  edge.confidence = 0.95;
  lsd::LandingSite good;
  good.id = 3;
  good.position = {-3.0, 0.0, 0.0};
  good.confidence = 0.5;
  blackboard.set("landing_sites", std::vector<lsd::LandingSite>{over_hole, edge, good});
  int trees = 0;
  auto tree = [&](const std::string& strategy) {
    const std::string id = "T" + std::to_string(trees++);
    return factory.create_tree_from_text("<root BTCPP_format=\"4\" main_tree_to_execute=\"" + id +
                                             "\"><BehaviorTree ID=\"" + id +
                                             "\"><SelectLandingSite strategy=\"" + strategy +
                                             "\" site_id=\"{id}\"/></BehaviorTree></root>",
                                         blackboard.scope());
  };
  for (const std::string strategy : {"closest", "most_confident"}) {
    bt::Tree t = tree(strategy);
    ASSERT_EQ(t.tick_once(), bt::NodeStatus::kSuccess) << strategy;
    EXPECT_EQ(t.blackboard()->get<int>("id"), 3) << strategy;
  }
  // Only sites over nodata: none is offered.
  blackboard.set("landing_sites", std::vector<lsd::LandingSite>{over_hole, edge});
  bt::Tree none = tree("closest");
  EXPECT_EQ(none.tick_once(), bt::NodeStatus::kFailure);
}

}  // namespace
}  // namespace msh::autonomy::nodes
