// SimConnector, the autonomy's window on the simulated vehicle: frames, telemetry from the
// sensor models, commands, depth frames and the link fault.
#include "scenarios/sim_connector.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "vehicle/vehicle_sim.hpp"

namespace msh::scenarios {
namespace {

using engine::SimTime;

vehicle::VehicleSimConfig flat_config() {
  vehicle::VehicleSimConfig c;
  c.params = vehicle::load_vehicle_params(vehicle::preset_path(MSH_SOURCE_DIR, "msh_hexacopter"));
  c.params.estimator.init_time = 0.0;
  c.campaign_seed = 3;
  c.start_p_W = Eigen::Vector3d(120.0, -40.0, 0.0);
  return c;
}

void step(vehicle::VehicleSim& v, SimConnector& c, int n) {
  for (int i = 0; i < n; ++i) {
    v.step_physics(SimTime::from_us(2500));
    v.step_controller(v.now());
  }
  c.refresh(v.now());
}

TEST(SimConnector, TelemetryIsTheSensorModelsInTheHomeFrame) {
  vehicle::VehicleSim v(flat_config());
  const Eigen::Vector3d home(120.0, -40.0, 0.0);
  SimConnector c(&v, home);
  step(v, c, 400);  // 1 s
  const autonomy::VehicleTelemetry& t = c.telemetry();
  EXPECT_EQ(t.stamp, v.now().ns());
  EXPECT_EQ(c.now(), v.now().ns());
  // The estimate, shifted to the autonomy's frame (origin at home), never the truth.
  EXPECT_EQ(t.estimate.p_W, v.estimate().p_W - home);
  EXPECT_EQ(t.estimate.confidence, v.estimate().confidence);
  EXPECT_TRUE(t.estimate.valid);
  // Battery from the fuel gauge (not the cells), rotors from the ESCs, modes from the FC.
  EXPECT_TRUE(t.battery.valid);
  EXPECT_NE(t.battery.state_of_charge, v.battery_truth().state_of_charge);
  EXPECT_EQ(t.actuators.rotor_count, 6);
  EXPECT_EQ(t.landed, autonomy::LandedState::kOnGround);
  EXPECT_FALSE(t.armed);
  EXPECT_TRUE(t.link.connected);
  // The range finder's latest sample, as the sensor task set it.
  vehicle::LrfReading r;
  r.distance = 0.35;
  r.agl = 0.34;
  r.valid = true;
  c.set_range(r);
  c.refresh(v.now());
  EXPECT_EQ(c.telemetry().range.agl, 0.34);
  EXPECT_TRUE(c.telemetry().range.valid);
}

TEST(SimConnector, SetpointsAreShiftedBackToTheWorldFrame) {
  vehicle::VehicleSim v(flat_config());
  const Eigen::Vector3d home(120.0, -40.0, 0.0);
  SimConnector c(&v, home);
  step(v, c, 4);
  autonomy::Setpoint sp;
  sp.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_TRUE(c.send_setpoint(sp));
  EXPECT_EQ(v.fc().offboard_setpoint().p_W, Eigen::Vector3d(121.0, -38.0, 3.0));
  EXPECT_EQ(c.commands_sent(), 1U);
}

TEST(SimConnector, DepthFramesArriveOnceInTheHomeFrame) {
  vehicle::VehicleSim v(flat_config());
  SimConnector c(&v, Eigen::Vector3d(10.0, 0.0, 0.0));
  step(v, c, 4);
  autonomy::DepthFrame f;
  EXPECT_FALSE(c.poll_depth_frame(&f));
  vehicle::DepthCloud cloud;
  cloud.p_WC = Eigen::Vector3d(12.0, 1.0, 5.0);
  cloud.points_C = {Eigen::Vector3f(0.0F, 0.0F, 5.0F)};
  c.push_depth(std::move(cloud));
  ASSERT_TRUE(c.poll_depth_frame(&f));
  EXPECT_EQ(f.p_WC, Eigen::Vector3d(2.0, 1.0, 5.0));
  EXPECT_EQ(f.points_C.size(), 1U);
  EXPECT_FALSE(c.poll_depth_frame(&f));  // taken
}

TEST(SimConnector, ALostLinkFreezesTelemetryAndRefusesCommands) {
  vehicle::VehicleSim v(flat_config());
  SimConnector c(&v, Eigen::Vector3d::Zero());
  step(v, c, 400);
  const autonomy::TimeNs frozen = c.telemetry().stamp;
  c.set_link_loss(v.now());
  step(v, c, 800);  // 2 s later
  EXPECT_FALSE(c.telemetry().link.connected);
  EXPECT_EQ(c.telemetry().stamp, frozen);
  EXPECT_NEAR(c.telemetry().link.heartbeat_age, 2.0, 1e-9);
  EXPECT_FALSE(c.arm());
  EXPECT_FALSE(c.request_mode(autonomy::FlightMode::kOffboard));
  EXPECT_FALSE(c.send_setpoint(autonomy::Setpoint{}));
  EXPECT_EQ(c.commands_sent(), 0U);
}

}  // namespace
}  // namespace msh::scenarios
