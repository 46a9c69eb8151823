#pragma once
#include <functional>
#include <memory>
#include <string>

#include "config/reader.hpp"

#include "terrain/ray_caster.hpp"
#include "vehicle/vehicle_sim.hpp"

namespace msh::vehicle::testing {

inline VehicleParams preset(const std::string& name, const std::string& overrides = "") {
  auto p = load_vehicle_params(preset_path(MSH_SOURCE_DIR, name));
  if (!overrides.empty()) apply_vehicle_overrides(&p, config::Node::parse(overrides, "test"));
  return p;
}

inline VehicleSimConfig config(const VehicleParams& p, std::uint64_t trial = 1) {
  VehicleSimConfig c;
  c.params = p;
  // These are flight tests: they start with the sensors up (the estimator's initialisation
  // and the range finder's boot have their own tests, sensors_test.cpp / estimator_test.cpp).
  c.params.estimator.init_time = 0.0;
  c.params.lrf.startup_time = 0.0;
  c.campaign_seed = 42;
  c.trial_index = trial;
  return c;
}

/// Drives a VehicleSim at 400 Hz physics + controller, streaming an OFFBOARD setpoint at 20 Hz
/// while `streaming` is set.
class Flyer {
 public:
  explicit Flyer(const VehicleSimConfig& c) : sim(std::make_unique<VehicleSim>(c)) {
    sim->step_controller(sim->now());
  }
  static constexpr std::int64_t kStepNs = 2500000;  // 400 Hz
  void run(double seconds, const std::function<void()>& each_step = {}) {
    const auto n = static_cast<std::int64_t>(seconds * 400.0 + 0.5);
    for (std::int64_t i = 0; i < n; ++i) {
      sim->step_physics(engine::SimTime::from_ns(kStepNs));
      if (streaming && (sim->now().ns() / kStepNs) % 20 == 0) sim->fc().send_setpoint(sp);
      sim->step_controller(sim->now());
      if (each_step) each_step();
    }
  }
  /// Arms and enters OFFBOARD with a position setpoint at `p`.
  bool takeoff_offboard(const Eigen::Vector3d& p, double yaw = 0.0) {
    sp.type = Setpoint::Type::kPosition;
    sp.p_W = p;
    sp.yaw = yaw;
    streaming = true;
    run(0.5);
    return sim->fc().request_mode(FlightMode::kOffboard) && sim->fc().arm();
  }
  std::unique_ptr<VehicleSim> sim;
  Setpoint sp;
  bool streaming = false;
};

/// z = height plane, optionally tilted: z = h + sx x + sy y.
class PlaneCaster : public terrain::RayCaster {
 public:
  PlaneCaster(double h, double sx = 0.0, double sy = 0.0) : h_(h), sx_(sx), sy_(sy) {}
  [[nodiscard]] terrain::RayHit cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                     double max_range) const override {
    terrain::RayHit r;
    const Eigen::Vector3d n(-sx_, -sy_, 1.0);
    const double denom = n.dot(d);
    if (std::fabs(denom) < 1e-12) return r;
    const double t = (h_ - n.dot(o)) / denom;  // n.p = h on the plane
    const double dist = t * d.norm();
    if (t < 0.0 || dist > max_range) return r;
    r.hit = true;
    r.point = o + t * d;
    r.distance = dist;
    return r;
  }

 private:
  double h_, sx_, sy_;
};

}  // namespace msh::vehicle::testing
