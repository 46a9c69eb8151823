#include "vehicle/battery.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace msh::vehicle {

Battery::Battery(const BatteryParams& p) : params_(p) {
  // Three datasheet points of the constant-current (i = i* = I_nom) discharge curve:
  //   V(0) = V_full, V(Q_exp) = V_exp, V(Q_nom) = V_nom, with B = 3 / Q_exp
  // (the exponential zone has decayed to e^-3 at its end, Tremblay et al. 2007). The model is
  // linear in (E0, K, A) for a fixed B, so the three equations are solved exactly.
  const double q = p.capacity_ah;
  const double i = p.nominal_current;
  b_ = 3.0 / p.exp_capacity_ah;
  Eigen::Matrix3d m;
  Eigen::Vector3d rhs;
  const double pts[3][2] = {{0.0, p.full_voltage},
                            {p.exp_capacity_ah, p.exp_voltage},
                            {p.nominal_capacity_ah, p.nominal_voltage}};
  for (int r = 0; r < 3; ++r) {
    const double it = pts[r][0];
    m(r, 0) = 1.0;                       // E0
    m(r, 1) = -q / (q - it) * (it + i);  // K
    m(r, 2) = std::exp(-b_ * it);        // A
    rhs[r] = pts[r][1] + p.resistance * i;
  }
  const Eigen::Vector3d x = m.fullPivLu().solve(rhs);
  e0_ = x[0];
  k_ = x[1];
  a_ = x[2];
  q_eff_ = q;
  it_ = (1.0 - p.initial_soc) * q;
  voltage_ = p.cells_series * cell_voltage(it_, 0.0, 0.0);
}

double Battery::cell_voltage(double it, double i_filtered, double i) const {
  const double q = q_eff_;
  const double itc = std::min(it, 0.9999 * q);
  const double pol =
      i_filtered >= 0.0 ? k_ * q / (q - itc) * i_filtered : k_ * q / (itc + 0.1 * q) * i_filtered;
  return e0_ - params_.resistance * i - pol - k_ * q / (q - itc) * itc + a_ * std::exp(-b_ * itc);
}

double Battery::capacity(const FaultTable& faults, engine::SimTime now) const {
  if (const Fault* f = faults.active(FaultComponent::kBattery, FaultType::kDegraded, -1, now)) {
    return params_.capacity_ah * (1.0 - f->magnitude);
  }
  return params_.capacity_ah;
}

int Battery::series_cells(const FaultTable& faults, engine::SimTime now) const {
  if (const Fault* f = faults.active(FaultComponent::kBattery, FaultType::kOff, -1, now)) {
    const int lost = std::max(1, static_cast<int>(std::lround(f->magnitude)));
    return std::max(0, params_.cells_series - lost);
  }
  return params_.cells_series;
}

double Battery::state_of_charge() const {
  return std::clamp(1.0 - it_ / q_eff_, 0.0, 1.0);
}

void Battery::step(double power, double dt, const FaultTable& faults, engine::SimTime now) {
  if (dt != cached_dt_) {
    cached_dt_ = dt;
    filter_alpha_ = 1.0 - std::exp(-dt / params_.filter_time_constant);
  }
  int ns = params_.cells_series;
  if (!faults.empty()) {
    // A capacity drop keeps the charge already drawn: SoC falls by the lost fraction.
    q_eff_ = std::max(1e-6, capacity(faults, now));
    ns = series_cells(faults, now);
  }
  const double np = params_.cells_parallel;
  power_limited_ = false;
  double i_cell = 0.0;
  // Open-circuit part at the present state (the filtered current is the previous state's).
  const double e = cell_voltage(it_, i_filtered_, 0.0);
  if (cut_off_ || ns == 0 || it_ >= 0.9999 * q_eff_ || e <= params_.cutoff_voltage) {
    cut_off_ = true;
  } else if (power > 0.0) {
    const double p_cell = power / (ns * np);
    const double r = params_.resistance;
    const double disc = e * e - 4.0 * r * p_cell;
    if (disc < 0.0) {
      power_limited_ = true;
      i_cell = e / (2.0 * r);  // maximum-power point
    } else {
      i_cell = (e - std::sqrt(disc)) / (2.0 * r);
    }
    if (e - r * i_cell < params_.cutoff_voltage) {
      // Past the cell's cut-off under this load: the protection circuit opens the pack.
      cut_off_ = true;
      i_cell = 0.0;
    }
  }
  const double v_cell = cut_off_ ? 0.0 : e - params_.resistance * i_cell;
  voltage_ = ns * v_cell;
  current_ = i_cell * np;
  energy_ += voltage_ * current_ * dt;
  it_ += i_cell * dt / 3600.0;
  i_filtered_ += filter_alpha_ * (i_cell - i_filtered_);
}

}  // namespace msh::vehicle
