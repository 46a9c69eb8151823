#pragma once
#include "engine/rng.hpp"
#include "engine/sim_time.hpp"
#include "vehicle/battery.hpp"
#include "vehicle/fault_table.hpp"
#include "vehicle/vehicle_params.hpp"

namespace msh::vehicle {

/// Measurement and estimation errors of the pack's fuel gauge. Current and voltage through a
/// shunt monitor of the TI INA226 class (datasheet SBOS547: gain error 0.1 % max, shunt offset
/// 10 uV max, bus-voltage gain error 0.1 % max) on a 0.25 mOhm, 1 % shunt.
struct FuelGaugeParams {
  double current_gain_sigma = 0.005;     // [-] 1 sigma: the shunt's 1 % tolerance as 2 sigma
  double current_offset_max = 0.04;      // [A] 10 uV / 0.25 mOhm, drawn uniformly in +-max
  double current_noise = 0.02;           // [A] 1 sigma per sample (ADC noise, our estimate)
  double voltage_gain_sigma = 0.0005;    // [-] 1 sigma: INA226's 0.1 % max as 2 sigma
  double voltage_noise = 0.005;          // [V] 1 sigma per sample (our estimate)
  double capacity_sigma = 0.02;          // [-] 1 sigma of the learned full-charge capacity
  double rest_c_rate = 0.05;             // [1/h] at rest below C/20 (our choice) ...
  double rest_time = 60.0;               // [s] ... for this long: the OCV is trusted again
  double voltage_correction_tau = 20.0;  // [s] pull of the SoC towards the voltage-based one
  double correction_period = 0.1;        // [s] how often that SoC is computed
};

/// The pack's fuel gauge as a battery-management system has one: it never sees the cells'
/// charge, only its own current and voltage measurements. State of charge by coulomb counting
/// of the measured current against the capacity it has learned (the true capacity at the start
/// of the flight, off by a drawn learning error; a capacity lost in flight is not known to it),
/// initialised and corrected from the open-circuit voltage when the pack is at rest, through
/// the pack's own Tremblay-Dessaint curve. Under load the SoC is pulled slowly towards the one
/// the voltage implies through that curve at the measured current (the impedance-based
/// correction of gauges such as TI's Impedance Track, with a time constant of our choice). So a
/// capacity lost in flight shows first as voltage under load below what the curve expects,
/// then as a SoC falling faster than the coulombs counted: never as a SoC that "knows".
class FuelGauge {
 public:
  FuelGauge(const BatteryParams& battery, const FuelGaugeParams& params, std::uint64_t seed);

  /// Integrates the measured current of the step just taken by `pack` (dt [s]).
  void step(const Battery& pack, double dt);
  /// BATTERY_STATUS: measured voltage and current, estimated SoC, with the battery-sensor
  /// faults (stuck, noisy) applied.
  [[nodiscard]] BatteryTelemetry telemetry(const Battery& pack, const FaultTable& faults,
                                           engine::SimTime now);
  /// The gauge's SoC estimate [0..1].
  [[nodiscard]] double state_of_charge() const { return soc_; }
  /// The capacity the gauge counts against [Ah] (pack).
  [[nodiscard]] double learned_capacity_ah() const { return capacity_ah_; }
  /// Charge and energy drawn as the gauge counted them from its own measurements (what PX4
  /// reports as BATTERY_STATUS current_consumed / energy_consumed) [Ah], [J].
  [[nodiscard]] double charge_counted_ah() const { return charge_counted_ah_; }
  [[nodiscard]] double energy_counted_j() const { return energy_counted_j_; }

 private:
  /// The SoC at which the curve gives `voltage` [V, pack] under `current` [A, pack] with the
  /// polarisation current `filtered` [A, cell].
  [[nodiscard]] double soc_from_voltage(double voltage, double current, double filtered) const;
  [[nodiscard]] double measured_current(double current) const;

  BatteryParams battery_;
  FuelGaugeParams params_;
  engine::Rng rng_;
  Battery model_;  // the gauge's copy of the pack's curve, at its learned capacity
  double current_gain_ = 1.0;
  double current_offset_ = 0.0;  // [A]
  double voltage_gain_ = 1.0;
  double capacity_ah_ = 0.0;  // learned, pack [Ah]
  double soc_ = 1.0;
  double charge_counted_ah_ = 0.0;
  double energy_counted_j_ = 0.0;
  double i_filtered_ = 0.0;    // measured cell current through the curve's polarisation filter [A]
  double filter_dt_ = -1.0;    // the step the filter factor below is for [s]
  double filter_alpha_ = 0.0;  // 1 - exp(-dt / filter_time_constant)
  double since_correction_ = 0.0;  // [s]
  double rest_for_ = 0.0;          // [s]
  bool initialised_ = false;
  BatteryTelemetry frozen_;
  bool frozen_latched_ = false;
};

}  // namespace msh::vehicle
