#include <cmath>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"
#include "vehicle/battery.hpp"

namespace msh::vehicle {
namespace {

BatteryParams cell() {
  return testing::preset("ingenuity").battery;
}

TEST(Battery, ModelPassesThroughDatasheetPoints) {
  // Steady discharge at the datasheet current (i = i*): the fitted curve reproduces the
  // full, exponential-end and nominal-end points of the generic Li-ion curve.
  auto p = cell();
  p.cells_series = 1;
  const Battery b(p);
  const double i = p.nominal_current;
  EXPECT_NEAR(b.cell_voltage(0.0, i, i), p.full_voltage, 1e-9);
  EXPECT_NEAR(b.cell_voltage(p.exp_capacity_ah, i, i), p.exp_voltage, 1e-9);
  EXPECT_NEAR(b.cell_voltage(p.nominal_capacity_ah, i, i), p.nominal_voltage, 1e-9);
  EXPECT_NEAR(b.b(), 3.0 / p.exp_capacity_ah, 1e-12);
  EXPECT_GT(b.k(), 0.0);
  EXPECT_GT(b.a(), 0.0);
}

TEST(Battery, OneCDischargeCurve) {
  // Constant 1C current (2.1 A) through a single cell: a monotonic curve after the filter
  // settles, nearly all of the capacity delivered before the 2.5 V cut-off, and ~3.6 V average.
  auto p = cell();
  p.cells_series = 1;
  Battery b(p);
  const FaultTable none;
  double last_v = 1e9;
  double t = 0.0;
  int rises = 0;
  while (!b.cut_off() && t < 7200.0) {
    const double power = b.voltage() > 0.5 ? b.voltage() * 2.1 : 8.0;
    b.step(power, 1.0, none, engine::SimTime::from_seconds(t));
    t += 1.0;
    if (t > 120.0 && !b.cut_off() && b.voltage() > last_v + 1e-9) ++rises;
    if (!b.cut_off()) last_v = b.voltage();
  }
  EXPECT_EQ(rises, 0);
  EXPECT_TRUE(b.cut_off());
  const double delivered_ah = b.charge_drawn_ah();
  EXPECT_GT(delivered_ah, 0.9 * p.capacity_ah);
  EXPECT_LT(delivered_ah, p.capacity_ah);
  const double wh = b.energy_drawn() / 3600.0;
  EXPECT_NEAR(wh / delivered_ah, 3.6, 0.15);  // mean discharge voltage [V]
  EXPECT_NEAR(last_v, p.cutoff_voltage, 0.1);
}

TEST(Battery, SagUnderLoadThenPolarisation) {
  const auto p = cell();
  Battery b(p);
  const FaultTable none;
  for (int k = 0; k < 10; ++k)
    b.step(10.0, 0.1, none, engine::SimTime::from_ms(100 * k));
  const double v_light = b.voltage();
  const double i_light = b.current();
  b.step(350.0, 0.1, none, engine::SimTime::from_ms(1000));
  const double v_heavy = b.voltage();
  const double i_heavy = b.current();
  // Immediate sag = series cells * R * delta i (resistive), within the tiny charge change.
  EXPECT_NEAR(v_light - v_heavy, p.cells_series * p.resistance * (i_heavy - i_light), 0.01);
  EXPECT_NEAR(v_heavy * i_heavy, 350.0, 1e-6);
  // Then the polarisation term (filtered current) pulls it further down over ~30 s.
  for (int k = 0; k < 600; ++k)
    b.step(350.0, 0.1, none, engine::SimTime::from_ms(1100 + 100 * k));
  EXPECT_LT(b.voltage(), v_heavy - 0.05);
}

TEST(Battery, EnergyBookkeeping) {
  const auto p = cell();
  Battery b(p);
  const FaultTable none;
  double demanded = 0.0;
  double vi_dt = 0.0;
  double i_dt = 0.0;
  const double dt = 0.0025;
  for (int k = 0; k < 400 * 120; ++k) {
    const double power = 250.0 + 120.0 * std::sin(0.01 * k);  // a varying flight profile
    b.step(power, dt, none, engine::SimTime::from_ns(2500000LL * k));
    demanded += power * dt;
    vi_dt += b.voltage() * b.current() * dt;
    i_dt += b.current() * dt;
  }
  EXPECT_FALSE(b.power_limited());
  EXPECT_NEAR(b.energy_drawn(), demanded, 1e-6 * demanded);
  EXPECT_NEAR(vi_dt, demanded, 1e-6 * demanded);
  EXPECT_NEAR(b.charge_drawn_ah(), i_dt / 3600.0, 1e-9);
  EXPECT_NEAR(b.state_of_charge(), 1.0 - i_dt / 3600.0 / p.capacity_ah, 1e-9);
  // ~8.3 Wh out of a ~43 Wh pack.
  EXPECT_GT(b.state_of_charge(), 0.7);
  EXPECT_LT(b.state_of_charge(), 0.9);
}

}  // namespace
}  // namespace msh::vehicle
