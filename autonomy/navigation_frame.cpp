#include "autonomy/navigation_frame.hpp"

namespace msh::autonomy {

void DeadReckoningConfig::declare_parameters(ParameterServer* p) {
  const DeadReckoningConfig d;
  p->declare("autonomy.dead_reckoning.enabled", d.enabled,
             "dead-reckon on the velocity estimate once the position is not trusted");
  // 60 s: an emergency descent from 50 m at 1.2 m/s plus a divert, with margin; at the assumed
  // velocity error that is 3 m of absolute error (docs/autonomy.md).
  p->declare("autonomy.dead_reckoning.max_s", d.max_s, 0.0, 3600.0,
             "dead reckoning trusted this long after the switch [s]");
  p->declare("autonomy.dead_reckoning.velocity_sigma", d.velocity_sigma, 0.0, 10.0,
             "velocity error assumed for the dead-reckoning sigma growth [m/s]");
}

DeadReckoningConfig DeadReckoningConfig::from_params(const ParameterServer& p) {
  DeadReckoningConfig c;
  c.enabled = p.get<bool>("autonomy.dead_reckoning.enabled");
  c.max_s = p.get<double>("autonomy.dead_reckoning.max_s");
  c.velocity_sigma = p.get<double>("autonomy.dead_reckoning.velocity_sigma");
  return c;
}

NavigationFrame::NavigationFrame(Connector& inner, const DeadReckoningConfig& config,
                                 double min_confidence)
    : inner_(inner), config_(config), min_confidence_(min_confidence) {}

void NavigationFrame::update() {
  const VehicleTelemetry& in = inner_.telemetry();
  tm_ = in;
  switched_ = false;
  const PoseEstimate& est = in.estimate;
  if (!active_) {
    const bool untrusted = est.valid && est.confidence < min_confidence_;
    if (!config_.enabled || !untrusted || !in.armed) return;
    active_ = true;
    trusted_ = true;
    switched_ = true;
    switched_at_ = in.stamp;
    p_dr_ = est.p_W;
    v_last_ = est.v_W;
    last_stamp_ = in.stamp;
    sigma0_ = est.position_sigma;
  } else if (!est.valid) {
    lost_ = true;  // nothing to integrate: p_dr stays, never trusted again
  } else if (in.stamp > last_stamp_) {
    const double dt = static_cast<double>(in.stamp - last_stamp_) * 1e-9;
    if (!lost_) p_dr_ += 0.5 * (v_last_ + est.v_W) * dt;
    v_last_ = est.v_W;
    last_stamp_ = in.stamp;
  }
  const double age = static_cast<double>(in.stamp - switched_at_) * 1e-9;
  trusted_ = !lost_ && age <= config_.max_s;
  if (est.valid) offset_ = est.p_W - p_dr_;
  history_[history_head_] = Stamped{in.stamp, offset_};
  history_head_ = (history_head_ + 1) % kHistory;
  if (history_count_ < kHistory) ++history_count_;

  tm_.estimate.p_W = p_dr_;
  tm_.estimate.position_sigma = sigma0_ + config_.velocity_sigma * age;
  tm_.estimate.dead_reckoned = trusted_;
}

bool NavigationFrame::send_setpoint(const Setpoint& setpoint) {
  if (!active_) return inner_.send_setpoint(setpoint);
  Setpoint sp = setpoint;
  sp.p_W += offset_;
  return inner_.send_setpoint(sp);
}

bool NavigationFrame::poll_depth_frame(DepthFrame* frame) {
  while (inner_.poll_depth_frame(frame)) {
    if (!active_) return true;
    if (frame->stamp < switched_at_) continue;  // posed before the switch: inconsistent
    // The offset of the newest telemetry at or before the frame's stamp (else the oldest).
    Eigen::Vector3d off = offset_;
    for (std::size_t k = 1; k <= history_count_; ++k) {
      const Stamped& h = history_[(history_head_ + kHistory - k) % kHistory];
      off = h.offset;
      if (h.stamp <= frame->stamp) break;
    }
    frame->p_WC -= off;
    return true;
  }
  return false;
}

}  // namespace msh::autonomy
