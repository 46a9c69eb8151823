#pragma once
#include <cstdint>
#include <memory>

#include "autonomy/connector.hpp"
#include "autonomy/prior_map.hpp"
#include "engine/sim_time.hpp"
#include "vehicle/depth_camera.hpp"
#include "vehicle/range_finder.hpp"

namespace msh::vehicle {
class VehicleSim;
}
namespace msh::terrain {
struct Terrain;
}

namespace msh::scenarios {

/// The autonomy's Connector over the simulated vehicle and its sensors, in lockstep: the
/// clock is simulation time, telemetry is refreshed by the Simulation right before each
/// autonomy step, commands go straight to the simulated PX4-like flight controller, and depth
/// frames arrive when the camera task captured one. Link faults are modelled here (the
/// in-process link otherwise never drops).
///
/// Like PX4's local frame, the autonomy's frame has its origin where the vehicle booted (the
/// home point on the ground): positions are shifted by `origin_W` here and only here.
class SimConnector final : public autonomy::Connector {
 public:
  SimConnector(vehicle::VehicleSim* vehicle, const Eigen::Vector3d& origin_W)
      : vehicle_(vehicle), origin_W_(origin_W) {}

  [[nodiscard]] autonomy::TimeNs now() const override { return now_.ns(); }
  [[nodiscard]] const autonomy::VehicleTelemetry& telemetry() const override { return tm_; }
  bool request_mode(autonomy::FlightMode mode) override;
  bool arm() override;
  bool disarm() override;
  bool send_setpoint(const autonomy::Setpoint& setpoint) override;
  bool poll_depth_frame(autonomy::DepthFrame* frame) override;
  [[nodiscard]] const autonomy::PriorMap* prior_map() const override { return prior_map_.get(); }

  /// The prior map the autonomy may read (nullptr: none), in its frame (prior_map_from).
  void set_prior_map(std::shared_ptr<const autonomy::PriorMap> map) { prior_map_ = std::move(map); }
  /// Rebuilds telemetry from the vehicle's estimate, FC, battery, ESCs and the latest LRF.
  void refresh(engine::SimTime now);
  /// A new LRF sample (from the sensor task).
  void set_range(const vehicle::LrfReading& reading) { range_ = reading; }
  /// A new depth frame (from the camera task); replaces an unconsumed one.
  void push_depth(vehicle::DepthCloud&& cloud);
  /// Link fault: from `t` on, no telemetry updates reach the autonomy (heartbeat ages).
  void set_link_loss(engine::SimTime t) { link_loss_at_ = t; }
  /// Commands the autonomy sent (for the trace and tests).
  [[nodiscard]] std::uint64_t commands_sent() const { return commands_; }

 private:
  vehicle::VehicleSim* vehicle_;
  Eigen::Vector3d origin_W_;
  engine::SimTime now_;
  engine::SimTime last_heartbeat_;
  engine::SimTime link_loss_at_ = engine::SimTime::max();
  autonomy::VehicleTelemetry tm_;
  vehicle::LrfReading range_;
  vehicle::DepthCloud depth_;
  bool depth_ready_ = false;
  std::uint64_t commands_ = 0;
  std::shared_ptr<const autonomy::PriorMap> prior_map_;
};

/// The prior map a mission over `terrain` is planned on: the DEM's known mask (its nodata is
/// the orbital map's), shifted into the autonomy's frame (origin at origin_W, as SimConnector's
/// positions). nullptr when every cell is known (generated terrain, a DEM without nodata).
std::shared_ptr<const autonomy::PriorMap> prior_map_from(const terrain::Terrain& terrain,
                                                         const Eigen::Vector3d& origin_W);

}  // namespace msh::scenarios
