#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"
#include "vehicle/fault_table.hpp"
#include "vehicle/mars_atmosphere.hpp"
#include "vehicle/motor_array.hpp"
#include "vehicle/power_budget.hpp"
#include "vehicle/rotor_model.hpp"

namespace msh::vehicle {
namespace {

using testing::config;
using testing::Flyer;
using testing::preset;

TEST(MarsAtmosphere, NasaGlennFitKnownValues) {
  // h = 0: T = -31 C = 242.1 K, p = 0.699 kPa, rho = 0.699 / (0.1921 * 242.1) = 0.015030.
  const AirState a0 = mars_air(0.0);
  EXPECT_NEAR(a0.temperature, 242.1, 1e-9);
  EXPECT_NEAR(a0.pressure, 699.0, 1e-9);
  EXPECT_NEAR(a0.density, 0.0150299, 1e-6);
  // h = 10 km (upper branch): T = -23.4 - 22.2 = -45.6 C; p = 0.699 e^-0.9 = 0.284193 kPa.
  const AirState a1 = mars_air(10000.0);
  EXPECT_NEAR(a1.temperature, 227.5, 1e-9);
  EXPECT_NEAR(a1.pressure, 284.193, 1e-3);
  EXPECT_NEAR(a1.density, 0.284193 / (0.1921 * 227.5), 1e-7);
  // Jezero floor (-2569 m) is denser than the datum.
  EXPECT_GT(mars_air(-2569.0).density, 0.0185);
}

TEST(RotorModel, MomentumTheoryIdentities) {
  const auto p = preset("ingenuity");
  const RotorModel r(p.rotor);
  const double rho = 0.017;
  EXPECT_NEAR(r.disc_area(), std::numbers::pi * 0.605 * 0.605, 1e-12);
  const double t = 3.35;
  const double w = r.speed_for_thrust(t, rho);
  EXPECT_NEAR(r.thrust(w, rho), t, 1e-12);
  // Ideal induced power = T v_i with v_i = sqrt(T / (2 rho A)); kappa scales it.
  const double vi = std::sqrt(t / (2.0 * rho * r.disc_area()));
  EXPECT_NEAR(r.induced_power(t, rho), p.rotor.induced_power_factor * t * vi, 1e-9);
  EXPECT_NEAR(r.torque(w, rho) * w, r.aero_power(w, rho), 1e-9);
}

// MotorArray folds the density factors once per step (thrust k w^2, aero power k w^3); each
// rotor's outputs must still be RotorModel's, and the electrical power their sum through the ESC.
TEST(RotorModel, MotorArrayOutputsAreTheRotorModels) {
  const auto p = preset("msh_hexacopter");
  const RotorModel r(p.rotor);
  MotorArray m(p.rotor, 6, 1);
  const double rho = 0.0163;
  const std::vector<double> cmd = {120.0, 180.0, 240.0, 260.0, 0.0, 300.0};
  for (int k = 0; k < 400; ++k)
    m.step(cmd, 0.0025, rho, 1.0, FaultTable{}, engine::SimTime::from_ns(2'500'000LL * k));
  const auto& out = m.output();
  double aero = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    const double w = out.speed[i];
    EXPECT_NEAR(out.thrust[i], r.thrust(w, rho), 1e-12 * (1.0 + r.thrust(w, rho))) << i;
    EXPECT_NEAR(out.aero_power[i], r.aero_power(w, rho), 1e-9 * (1.0 + r.aero_power(w, rho)));
    EXPECT_NEAR(out.torque[i], r.torque(w, rho), 1e-9 * (1.0 + r.torque(w, rho))) << i;
    aero += r.aero_power(w, rho);
  }
  EXPECT_GT(out.speed[5], out.speed[0]);
  EXPECT_EQ(out.thrust[4], 0.0);
  EXPECT_NEAR(out.electrical_power, r.electrical_power(aero), 1e-9 * r.electrical_power(aero));
}

// Ingenuity hover power: Balaram et al. 2018 (AIAA 2018-0023) and Grip et al. 2019 give
// about 350 W in hover at Mars densities of 0.015-0.0185 kg/m^3 and rotor speeds of
// 2400-2700 rpm. Our band: 350 W +- 50 W.
TEST(HoverPower, IngenuityWithinPublishedBandAcrossDensities) {
  const auto p = preset("ingenuity");
  const RotorModel r(p.rotor);
  for (double rho : {0.015, 0.0167, 0.0185}) {
    const double t = p.mass * kMarsGravity / 2.0;
    const double w = r.speed_for_thrust(t, rho);
    const double rpm = w * 60.0 / (2.0 * std::numbers::pi);
    const double pe = 2.0 * r.electrical_power(r.aero_power(w, rho)) + p.avionics_power;
    EXPECT_GT(rpm, 2400.0) << rho;
    EXPECT_LT(rpm, 2720.0) << rho;
    EXPECT_GT(pe, 300.0) << rho;
    EXPECT_LT(pe, 400.0) << rho;
  }
}

double simulated_hover_power(const VehicleParams& p, double* rho) {
  Flyer f(config(p));
  EXPECT_TRUE(f.takeoff_offboard(f.sim->truth().p_W + Eigen::Vector3d(0, 0, 5.0)));
  f.run(15.0);
  double e0 = f.sim->battery_truth().energy_drawn_j;
  f.run(5.0);
  *rho = f.sim->air_density();
  return (f.sim->battery_truth().energy_drawn_j - e0) / 5.0;
}

TEST(HoverPower, IngenuitySimulatedHover) {
  // Site elevation -1200 m: rho = 0.0170 kg/m^3, mid-band.
  double rho = 0.0;
  const double pw = simulated_hover_power(preset("ingenuity", "site_elevation: -1200.0"), &rho);
  EXPECT_NEAR(rho, 0.0170, 0.0005);
  EXPECT_GT(pw, 300.0);
  EXPECT_LT(pw, 400.0);
}

TEST(HoverPower, HexacopterMatchesItsDerivation) {
  // vehicle/data/msh_hexacopter.yaml derives 3471 W at Jezero (rho = 0.01874).
  double rho = 0.0;
  const double pw = simulated_hover_power(preset("msh_hexacopter"), &rho);
  EXPECT_NEAR(rho, 0.01874, 0.0001);
  EXPECT_NEAR(pw, 3471.0, 0.03 * 3471.0);
}

TEST(HoverPower, PowerBudgetIsThePresetsDerivationAndTheSimulatedHover) {
  // The autonomy's energy model takes its power from hover_power_budget: the preset header's
  // arithmetic (3470.6 W at rho = 0.01874) and, within the 3 % above, what the simulated
  // vehicle draws; the pack voltage is 12 x 3.6 V less 80.3 A through 12 x 0.018 / 8 ohm.
  const VehicleParams p = preset("msh_hexacopter");
  const PowerBudget b = hover_power_budget(p);
  EXPECT_NEAR(b.air_density, 0.01874, 0.0001);
  EXPECT_NEAR(b.hover_power, 3470.6, 0.005 * 3470.6);
  EXPECT_NEAR(b.pack_voltage, 43.2 - 3470.6 / 43.2 * 0.027, 0.01);
  double rho = 0.0;
  EXPECT_NEAR(simulated_hover_power(p, &rho), b.hover_power, 0.03 * b.hover_power);
}

}  // namespace
}  // namespace msh::vehicle
