#pragma once
#include <algorithm>
#include "engine/rng.hpp"
#include "engine/sim_time.hpp"
#include "vehicle/fault_table.hpp"
#include "vehicle/vehicle_params.hpp"

namespace msh::vehicle {

/// Battery telemetry as the flight controller reports it (BATTERY_STATUS), from the fuel gauge
/// (vehicle/fuel_gauge.hpp), never from the cells' true state.
struct BatteryTelemetry {
  double voltage = 0.0;          // pack [V]
  double current = 0.0;          // out of the pack [A]
  double state_of_charge = 0.0;  // [0..1]
  bool valid = false;
  double consumed_ah = 0.0;     // charge drawn as the gauge counted it [Ah]
  double full_charge_ah = 0.0;  // the gauge's learned full-charge capacity [Ah]
};

/// Li-ion pack after Tremblay & Dessaint 2009 ("Experimental Validation of a Battery Dynamic
/// Model for EV Applications", World Electric Vehicle Journal 3), per cell, discharge:
///   V = E0 - R i - K Q/(Q - it) (it + i*) + A exp(-B it)
/// (charge: the polarisation term on i* becomes K Q/(it + 0.1 Q) i*), it = charge drawn [Ah],
/// i* = current through a first-order filter [A]. E0, K, A come from three datasheet points
/// (full, end of exponential zone, end of nominal zone at the nominal current) with
/// B = 3 / Q_exp, as in Tremblay, Dessaint & Dekkiche 2007; we solve the three point equations of
/// the 2009 form exactly. The pack is cells_series x cells_parallel identical cells.
class Battery {
 public:
  explicit Battery(const BatteryParams& params);

  /// Draws `power` [W] for dt [s]: solves P = V(i) i for the current. When the pack cannot
  /// deliver it (past the maximum-power point, or below cut-off) it delivers what it can.
  void step(double power, double dt, const FaultTable& faults, engine::SimTime now);

  [[nodiscard]] double voltage() const { return voltage_; }  // pack, under load [V]
  [[nodiscard]] double current() const { return current_; }  // pack [A]
  [[nodiscard]] double delivered_power() const { return voltage_ * current_; }           // [W]
  [[nodiscard]] double state_of_charge() const;                                          // [0..1]
  [[nodiscard]] double charge_drawn_ah() const { return it_ * params_.cells_parallel; }  // [Ah]
  [[nodiscard]] double energy_drawn() const { return energy_; }                          // [J]
  [[nodiscard]] bool power_limited() const { return power_limited_; }
  [[nodiscard]] bool cut_off() const { return cut_off_; }
  /// Open-circuit-like voltage of one cell at charge drawn it [Ah] and filtered current i* [A]
  /// with current i [A] (the model equation, exposed for tests).
  [[nodiscard]] double cell_voltage(double it, double i_filtered, double i) const;
  /// Extracted model constants.
  [[nodiscard]] double e0() const { return e0_; }
  [[nodiscard]] double k() const { return k_; }
  [[nodiscard]] double a() const { return a_; }
  [[nodiscard]] double b() const { return b_; }

 private:
  [[nodiscard]] double capacity(const FaultTable& faults, engine::SimTime now) const;
  [[nodiscard]] int series_cells(const FaultTable& faults, engine::SimTime now) const;

  BatteryParams params_;
  double e0_ = 0.0, k_ = 0.0, a_ = 0.0, b_ = 0.0;
  double q_eff_ = 0.0;       // capacity in use [Ah]
  double it_ = 0.0;          // per cell [Ah]
  double i_filtered_ = 0.0;  // per cell [A]
  double voltage_ = 0.0;     // pack [V]
  double current_ = 0.0;     // pack [A]
  double energy_ = 0.0;      // [J]
  bool power_limited_ = false;
  bool cut_off_ = false;
  double cached_dt_ = -1.0;
  double filter_alpha_ = 0.0;
};

/// Fraction [0, 1] of the motors' top speed a pack at `pack_voltage` allows: the motors' Kv is
/// sized for full speed at 90 % of the pack's nominal voltage, below that the top speed follows
/// the voltage (back-EMF limit). The simulated motors apply it; the flight controller's mixer
/// allocates within it (PX4 scales its thrust with the battery voltage likewise).
[[nodiscard]] inline double motor_speed_scale(const BatteryParams& battery, double pack_voltage) {
  const double v_full_speed = 0.9 * battery.cells_series * battery.nominal_voltage;
  return std::clamp(pack_voltage / v_full_speed, 0.0, 1.0);
}

}  // namespace msh::vehicle
