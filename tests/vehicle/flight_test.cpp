#include <cmath>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"
#include "vehicle/mars_atmosphere.hpp"

namespace msh::vehicle {
namespace {

using testing::config;
using testing::Flyer;
using testing::preset;

TEST(Flight, FreeFallUnderMarsGravity) {
  auto c = config(preset("msh_hexacopter", "drag_area: 0.0"));
  c.start_on_ground = false;
  c.start_p_W = Eigen::Vector3d(0, 0, 100.0);
  VehicleSim sim(c);
  for (int i = 0; i < 800; ++i)
    sim.step_physics(engine::SimTime::from_ns(2500000));  // 2 s
  const double t = 2.0;
  EXPECT_NEAR(sim.truth().p_W.z(), 100.0 - 0.5 * kMarsGravity * t * t, 1e-2);
  EXPECT_NEAR(sim.truth().v_W.z(), -kMarsGravity * t, 1e-6);
  EXPECT_FALSE(sim.contact().in_contact);
}

TEST(Flight, RestsOnGroundDisarmed) {
  Flyer f(config(preset("msh_hexacopter")));
  const double z0 = f.sim->truth().p_W.z();
  f.run(2.0);
  EXPECT_TRUE(f.sim->contact().in_contact);
  EXPECT_NEAR(f.sim->truth().p_W.z(), z0, 0.02);
  EXPECT_FALSE(f.sim->contact().crashed);
  EXPECT_EQ(f.sim->fc().landed_state(), LandedState::kOnGround);
}

// Resting freezes the body on the ground and wakes it for takeoff: the flight after a rest is
// the flight without one (the only difference is the sub-mm/s creep the rest zeroes).
// A foot found deep in the ground (a heightfield step reported at once) is pushed out at most
// at the contact's max correcting velocity, not thrown: ERP d / dt would be 12 m/s here.
TEST(Flight, EmbeddedFeetArePushedOutGently) {
  const double z_rest = VehicleSim(config(preset("msh_hexacopter"))).truth().p_W.z();
  auto c = config(preset("msh_hexacopter"));
  c.start_on_ground = false;
  c.start_p_W = Eigen::Vector3d(0, 0, z_rest - 0.15);
  VehicleSim sim(c);
  double max_up = 0.0;
  for (int i = 0; i < 400; ++i) {
    sim.step_physics(engine::SimTime::from_ns(2500000));
    max_up = std::max(max_up, sim.truth().v_W.z());
  }
  EXPECT_LE(max_up, 0.25);
  EXPECT_GT(max_up, 0.05);  // it is pushed out, though
  EXPECT_FALSE(sim.contact().crashed);
  EXPECT_GT(sim.truth().p_W.z(), z_rest - 0.05);  // out within 1 s at 0.2 m/s
}

TEST(Flight, RestOnTheGroundThenTakeOffAsWithoutTheRest) {
  auto fly = [](bool allow_rest, bool* rested) {
    auto c = config(preset("msh_hexacopter"));
    c.allow_rest = allow_rest;
    Flyer f(c);
    f.run(3.0);
    *rested = f.sim->resting();
    EXPECT_TRUE(f.sim->contact().in_contact);
    const Eigen::Vector3d p0 = f.sim->truth().p_W;
    EXPECT_TRUE(f.takeoff_offboard(p0 + Eigen::Vector3d(0.0, 0.0, 5.0)));
    f.run(12.0);
    EXPECT_FALSE(f.sim->resting());
    EXPECT_FALSE(f.sim->contact().crashed);
    return f.sim->truth().p_W;
  };
  bool rested_on = false;
  bool rested_off = true;
  const Eigen::Vector3d with_rest = fly(true, &rested_on);
  const Eigen::Vector3d without = fly(false, &rested_off);
  EXPECT_TRUE(rested_on);
  EXPECT_FALSE(rested_off);
  EXPECT_GT(with_rest.z(), 4.0);
  EXPECT_LT((with_rest - without).norm(), 0.01);
}

class HoverTest : public ::testing::TestWithParam<const char*> {};

TEST_P(HoverTest, HoverEquilibrium) {
  Flyer f(config(preset(GetParam())));
  ASSERT_TRUE(f.takeoff_offboard(Eigen::Vector3d(0, 0, 10.0) + f.sim->truth().p_W));
  const double z_sp = f.sp.p_W.z();
  f.run(25.0);
  const auto& t = f.sim->truth();
  EXPECT_NEAR(t.p_W.z(), z_sp, 0.05);
  // The controller holds the estimate on the setpoint; the truth is off by the estimator's
  // visual-odometry drift of the climb (0.02 m/sqrt(m) x sqrt(10 m) = 0.06 m per axis).
  const auto& e = f.sim->estimate();
  EXPECT_LT(e.p_W.head<2>().norm(), 0.05);
  EXPECT_LT((t.p_W - e.p_W + f.sim->estimator().error()).norm(), 0.01);
  EXPECT_LT(t.p_W.head<2>().norm(), 0.3);
  EXPECT_LT(t.v_W.norm(), 0.05);
  EXPECT_LT(std::acos((t.q_WB * Eigen::Vector3d::UnitZ()).z()), 0.01);
  double thrust = 0.0;
  for (int i = 0; i < f.sim->motors().count(); ++i)
    thrust += f.sim->motors().output().thrust[i];
  EXPECT_NEAR(thrust, f.sim->params().mass * kMarsGravity,
              0.02 * f.sim->params().mass * kMarsGravity);
  EXPECT_EQ(f.sim->fc().landed_state(), LandedState::kInAir);
  EXPECT_FALSE(f.sim->contact().crashed);
}
INSTANTIATE_TEST_SUITE_P(Presets, HoverTest, ::testing::Values("ingenuity", "msh_hexacopter"));

/// Overshoot and 5 % settling time of a position step on one axis.
struct StepResult {
  double overshoot = 0.0;  // fraction of the step
  double settling = 0.0;   // [s]
};

StepResult step_response(const char* name, int axis, double step) {
  Flyer f(config(preset(name, "estimator: {drift_per_sqrt_m: 0.0, velocity_noise: 0.0}")));
  const Eigen::Vector3d start = f.sim->truth().p_W + Eigen::Vector3d(0, 0, 10.0);
  EXPECT_TRUE(f.takeoff_offboard(start));
  f.run(20.0);
  const double x0 = f.sim->truth().p_W[axis];
  f.sp.p_W[axis] += step;
  StepResult r;
  double t = 0.0;
  double last_outside = 0.0;
  f.run(20.0, [&] {
    t += 0.0025;
    const double x = (f.sim->truth().p_W[axis] - x0) / step;
    r.overshoot = std::max(r.overshoot, x - 1.0);
    if (std::fabs(x - 1.0) > 0.05) last_outside = t;
  });
  r.settling = last_outside;
  return r;
}

TEST(Flight, StepResponsesWithinBounds) {
  for (const char* name : {"ingenuity", "msh_hexacopter"}) {
    const StepResult x = step_response(name, 0, 5.0);
    EXPECT_LT(x.overshoot, 0.15) << name;
    EXPECT_LT(x.settling, 8.0) << name;
    EXPECT_GT(x.settling, 1.0) << name;  // a 5 m step cannot be instant at 5 m/s max
    const StepResult z = step_response(name, 2, 3.0);
    EXPECT_LT(z.overshoot, 0.15) << name;
    EXPECT_LT(z.settling, 8.0) << name;
  }
}

}  // namespace
}  // namespace msh::vehicle
