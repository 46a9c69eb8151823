#include "vehicle/fuel_gauge.hpp"

#include <algorithm>
#include <cmath>

namespace msh::vehicle {
namespace {

BatteryParams at_capacity(BatteryParams p, double scale) {
  p.capacity_ah *= scale;
  p.exp_capacity_ah *= scale;
  p.nominal_capacity_ah *= scale;
  return p;
}

}  // namespace

FuelGauge::FuelGauge(const BatteryParams& battery, const FuelGaugeParams& params,
                     std::uint64_t seed)
    : battery_(battery), params_(params), rng_(seed), model_(battery) {
  // One draw per statement (DESIGN.md); the order is fixed.
  const double gi = rng_.normal();
  const double oi = rng_.uniform(-1.0, 1.0);
  const double gv = rng_.normal();
  const double gc = rng_.normal();
  current_gain_ = 1.0 + params_.current_gain_sigma * gi;
  current_offset_ = params_.current_offset_max * oi;
  voltage_gain_ = 1.0 + params_.voltage_gain_sigma * gv;
  const double learned = std::max(0.5, 1.0 + params_.capacity_sigma * gc);
  model_ = Battery(at_capacity(battery, learned));
  capacity_ah_ = battery.capacity_ah * learned * battery.cells_parallel;
}

double FuelGauge::measured_current(double current) const {
  return current_gain_ * current + current_offset_;
}

double FuelGauge::soc_from_voltage(double voltage, double current, double filtered) const {
  // The gauge's curve is monotone in the charge drawn: bisection, 40 halvings (< 1e-12).
  const double i_cell = current / battery_.cells_parallel;
  const double v_cell = voltage / battery_.cells_series;
  const double q = capacity_ah_ / battery_.cells_parallel;
  double lo = 0.0;
  double hi = q;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (model_.cell_voltage(mid, filtered, i_cell) > v_cell) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::clamp(1.0 - 0.5 * (lo + hi) / q, 0.0, 1.0);
}

void FuelGauge::step(const Battery& pack, double dt) {
  const double i = measured_current(pack.current());
  const double v = voltage_gain_ * pack.voltage();
  const double i_cell = i / battery_.cells_parallel;
  if (!initialised_) {
    // The pack has rested before the flight: the first reading sets the SoC.
    initialised_ = true;
    i_filtered_ = 0.0;  // rested: no polarisation yet
    soc_ = pack.cut_off() ? 0.0 : soc_from_voltage(v, i, i_filtered_);
  }
  if (dt != filter_dt_) {  // the physics step is fixed: one exp per trial, not per step
    filter_dt_ = dt;
    filter_alpha_ = 1.0 - std::exp(-dt / battery_.filter_time_constant);
  }
  i_filtered_ += filter_alpha_ * (i_cell - i_filtered_);
  soc_ = std::clamp(soc_ - i * dt / 3600.0 / capacity_ah_, 0.0, 1.0);
  charge_counted_ah_ += i * dt / 3600.0;
  energy_counted_j_ += v * i * dt;
  if (pack.cut_off()) return;
  const double rest_current = params_.rest_c_rate * capacity_ah_;
  rest_for_ = std::abs(i) < rest_current ? rest_for_ + dt : 0.0;
  since_correction_ += dt;
  if (since_correction_ < params_.correction_period) return;
  const double soc_v = soc_from_voltage(v, i, i_filtered_);
  if (rest_for_ >= params_.rest_time) {
    soc_ = soc_v;  // relaxed: the open-circuit voltage is the state of charge
  } else {
    const double gain = 1.0 - std::exp(-since_correction_ / params_.voltage_correction_tau);
    soc_ = std::clamp(soc_ + gain * (soc_v - soc_), 0.0, 1.0);
  }
  since_correction_ = 0.0;
}

BatteryTelemetry FuelGauge::telemetry(const Battery& pack, const FaultTable& faults,
                                      engine::SimTime now) {
  const double nv = rng_.normal();
  const double ni = rng_.normal();
  BatteryTelemetry t;
  t.voltage = voltage_gain_ * pack.voltage() + params_.voltage_noise * nv;
  t.current = measured_current(pack.current()) + params_.current_noise * ni;
  t.state_of_charge = soc_;
  t.consumed_ah = charge_counted_ah_;
  t.full_charge_ah = capacity_ah_;
  t.valid = true;
  if (faults.empty()) return t;
  if (faults.active(FaultComponent::kBattery, FaultType::kStuck, -1, now)) {
    if (!frozen_latched_) frozen_ = t;
    frozen_latched_ = true;
    return frozen_;
  }
  frozen_latched_ = false;
  if (const Fault* f = faults.active(FaultComponent::kBattery, FaultType::kNoisy, -1, now)) {
    const double n = rng_.normal();
    t.voltage += f->magnitude * n;
  }
  return t;
}

}  // namespace msh::vehicle
