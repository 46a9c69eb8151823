#include "vehicle/fuel_gauge.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"

namespace msh::vehicle {
namespace {

using engine::SimTime;

BatteryParams pack() {
  return testing::preset("msh_hexacopter").battery;
}

/// Draws `power` [W] for `seconds` at 100 Hz through pack and gauge.
void fly(Battery* b, FuelGauge* g, double power, double seconds, const FaultTable& faults,
         double* t) {
  for (int k = 0; k < static_cast<int>(seconds * 100); ++k) {
    *t += 0.01;
    b->step(power, 0.01, faults, SimTime::from_seconds(*t));
    g->step(*b, 0.01);
  }
}

TEST(FuelGauge, StartsFromTheRestVoltageAndCountsWithinItsErrors) {
  // The Li-ion curve is flat at 80 %: the voltage's 0.1 % gain error (2 mV a cell) alone moves
  // the rest-voltage SoC by several per cent, as on a real gauge.
  auto p = pack();
  p.initial_soc = 0.8;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Battery b(p);
    FuelGauge g(p, FuelGaugeParams{}, seed);
    double t = 0.0;
    fly(&b, &g, 50.0, 1.0, FaultTable(), &t);  // avionics only: at rest
    EXPECT_NEAR(g.state_of_charge(), b.state_of_charge(), 0.1) << seed;
    EXPECT_NE(g.state_of_charge(), b.state_of_charge()) << seed;  // its own estimate
    fly(&b, &g, 600.0, 600.0, FaultTable(), &t);                  // ten minutes of hover
    EXPECT_NEAR(g.state_of_charge(), b.state_of_charge(), 0.1) << seed;
  }
}

TEST(FuelGauge, ARestedPackHasNoPolarisation) {
  // Without measurement or learning errors the rest voltage gives the SoC exactly: a rested pack
  // has no polarisation, though the avionics already draw a current. Reading the first current
  // as settled polarisation put the SoC 3.5 points high at 80 %.
  FuelGaugeParams exact;
  exact.current_gain_sigma = 0.0;
  exact.current_offset_max = 0.0;
  exact.voltage_gain_sigma = 0.0;
  exact.capacity_sigma = 0.0;
  auto p = pack();
  for (const double soc : {0.95, 0.8, 0.6}) {
    p.initial_soc = soc;
    Battery b(p);
    FuelGauge g(p, exact, 3);
    double t = 0.0;
    fly(&b, &g, 50.0, 0.01, FaultTable(), &t);
    EXPECT_NEAR(g.state_of_charge(), soc, 1e-4) << soc;
  }
}

// What goes out as BATTERY_STATUS: the gauge's count and its capacity, not the cells'.
TEST(FuelGauge, ReportsItsCountAndItsCapacity) {
  const auto p = pack();
  Battery b(p);
  FuelGauge g(p, FuelGaugeParams{}, 5);
  double t = 0.0;
  fly(&b, &g, 600.0, 30.0, FaultTable(), &t);
  const BatteryTelemetry m = g.telemetry(b, FaultTable(), SimTime::from_seconds(t));
  EXPECT_EQ(m.consumed_ah, g.charge_counted_ah());
  EXPECT_EQ(m.full_charge_ah, g.learned_capacity_ah());
  EXPECT_NE(m.full_charge_ah, p.capacity_ah * p.cells_parallel);  // learned, with its error
}

TEST(FuelGauge, CountsChargeAndEnergyFromItsOwnMeasurements) {
  // What goes out as BATTERY_STATUS current_consumed / energy_consumed: within the current
  // sensor's errors of the truth (gain 0.5 % 1 sigma, offset 0.04 A max: 4 sigma + offset),
  // and not the truth itself.
  const auto p = pack();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Battery b(p);
    FuelGauge g(p, FuelGaugeParams{}, seed);
    double t = 0.0;
    fly(&b, &g, 600.0, 600.0, FaultTable(), &t);
    const double q = b.charge_drawn_ah();
    EXPECT_NEAR(g.charge_counted_ah(), q, 0.02 * q + 0.04 * t / 3600.0) << seed;
    EXPECT_NE(g.charge_counted_ah(), q) << seed;
    EXPECT_NEAR(g.energy_counted_j(), b.energy_drawn(), 0.025 * b.energy_drawn()) << seed;
  }
}

TEST(FuelGauge, ACapacityLostInFlightIsNotKnownAtOnce) {
  // Half the capacity lost at t = 61 s: from then on the true SoC falls twice as fast as the
  // coulombs counted against the learned capacity say. The gauge reads high; only the voltage
  // under load (through its curve) pulls it below pure coulomb counting.
  const auto p = pack();
  Battery b(p);
  FuelGauge g(p, FuelGaugeParams{}, 7);
  FaultTable f;
  f.add({FaultComponent::kBattery, FaultType::kDegraded, -1, SimTime::from_whole_seconds(61),
         SimTime::max(), 0.5});
  double t = 0.0;
  fly(&b, &g, 50.0, 1.0, f, &t);  // at rest before the flight
  fly(&b, &g, 4000.0, 59.0, f, &t);
  const double before = g.state_of_charge() - b.state_of_charge();
  fly(&b, &g, 4000.0, 300.0, f, &t);
  const double after = g.state_of_charge() - b.state_of_charge();
  EXPECT_LT(std::abs(before), 0.1);
  EXPECT_GT(after, before + 0.02);  // reads high: it did not know
  const double counted_only = 1.0 - b.charge_drawn_ah() / g.learned_capacity_ah();
  EXPECT_LT(g.state_of_charge(), counted_only - 0.01);  // the voltage told it something
}

TEST(FuelGauge, TelemetryIsMeasuredNotTrue) {
  const auto p = pack();
  Battery b(p);
  FuelGauge g(p, FuelGaugeParams{}, 11);
  double t = 0.0;
  fly(&b, &g, 600.0, 10.0, FaultTable(), &t);
  const BatteryTelemetry m = g.telemetry(b, FaultTable(), SimTime::from_seconds(t));
  EXPECT_TRUE(m.valid);
  EXPECT_NE(m.voltage, b.voltage());
  EXPECT_NEAR(m.voltage, b.voltage(), 0.002 * b.voltage() + 0.03);  // 0.1 % gain, noise
  EXPECT_NE(m.current, b.current());
  EXPECT_NEAR(m.current, b.current(), 0.02 * b.current() + 0.15);  // gain, offset, noise
  EXPECT_EQ(m.state_of_charge, g.state_of_charge());
}

}  // namespace
}  // namespace msh::vehicle
