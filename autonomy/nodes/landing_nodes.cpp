// Landing nodes: choose a site (closest / most confident), final check, search pattern.
#include "autonomy/nodes/port_warning.hpp"  // first

#include <cmath>
#include <limits>
#include <vector>

#include "autonomy/lsd/landing_site_manager.hpp"
#include "autonomy/nodes/node_base.hpp"
#include "autonomy/prior_map.hpp"

namespace msh::autonomy::nodes {
namespace {

/// The sites published on the GlobalBlackboard (nullptr or empty: none known).
const std::vector<lsd::LandingSite>* published_sites(const MissionContext& ctx) {
  return ctx.blackboard->get_ptr<std::vector<lsd::LandingSite>>(keys::kLandingSites);
}

/// Whether the prior map (the orbital DEM the mission was planned on) has data under the
/// site's footprint, widened by the tolerance a landing reaches its site within: a site over
/// the map's nodata is unknown ground, whatever LSD saw. True without a prior map.
bool over_known_ground(const MissionContext& ctx, const lsd::LandingSite& site) {
  const PriorMap* map = ctx.connector->prior_map();
  if (map == nullptr) return true;
  const double footprint = ctx.landing_sites != nullptr
                               ? ctx.landing_sites->params().footprint_radius
                               : lsd::LsdParams{}.footprint_radius;
  return map->footprint_known(site.position.head<2>(), footprint + ctx.config.point_tolerance);
}

/// Whether a published site may still be offered: the blackboard copy is refreshed once per
/// Coordinator step, so a site the final check rejected this step is still listed there.
bool usable(const MissionContext& ctx, const lsd::LandingSite& site) {
  return (ctx.landing_sites == nullptr || !ctx.landing_sites->is_rejected(site.id)) &&
         over_known_ground(ctx, site);
}

/// True if at least one published site is usable and within `max_distance` (horizontal) of
/// p_W.
bool any_usable(const MissionContext& ctx, const Eigen::Vector3d& p_W, double max_distance) {
  const auto* sites = published_sites(ctx);
  if (sites == nullptr) return false;
  for (const auto& s : *sites) {
    if (usable(ctx, s) && (s.position - p_W).head<2>().norm() <= max_distance) return true;
  }
  return false;
}

/// SelectLandingSite strategy="closest|most_confident": picks a site among those published
/// (ties: lower id, as the Landing Site Manager) and writes its id and position; Failure when
/// there is none.
class SelectLandingSite final : public bt::SyncActionNode {
 public:
  SelectLandingSite(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::SyncActionNode(name, config), ctx_(ctx) {}
  static PortsList provided_ports() {
    return {bt::input_port<std::string>("strategy", "closest", "closest | most_confident"),
            bt::input_port<double>("max_distance", 1e9,
                                   "only sites within this horizontal distance [m]"),
            bt::output_port<int>("site_id", "chosen site id"),
            bt::output_port<Eigen::Vector3d>("site_position", "chosen site, world ENU [m]")};
  }

 private:
  NodeStatus on_tick() override {
    std::string strategy = "closest";
    get_input("strategy", &strategy);
    const bool closest = strategy == "closest";
    if (!closest && strategy != "most_confident") fail("unknown strategy '" + strategy + "'");
    const auto* sites = published_sites(*ctx_);
    if (sites == nullptr || sites->empty()) return NodeStatus::kFailure;
    const Eigen::Vector3d p = ctx_->connector->telemetry().estimate.p_W;
    double max_distance = 1e9;
    get_input("max_distance", &max_distance);
    const lsd::LandingSite* best = nullptr;
    double best_key = std::numeric_limits<double>::infinity();
    for (const lsd::LandingSite& s : *sites) {
      if (!usable(*ctx_, s)) continue;
      if ((s.position - p).head<2>().norm() > max_distance) continue;
      const double key = closest ? (s.position - p).head<2>().squaredNorm() : -s.confidence;
      if (best == nullptr || key < best_key || (key == best_key && s.id < best->id)) {
        best = &s;
        best_key = key;
      }
    }
    if (best == nullptr) return NodeStatus::kFailure;
    set_output("site_id", best->id);
    set_output("site_position", best->position);
    return NodeStatus::kSuccess;
  }
  MissionContext* ctx_;
};

/// FinalSiteCheck site_id="{id}": the Landing Site Manager's final check (a failed site is
/// rejected for good and it raises LandingSiteCheckFailed). Without a manager the check
/// passes if the site is still published.
class FinalSiteCheck final : public bt::SyncActionNode {
 public:
  FinalSiteCheck(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::SyncActionNode(name, config), ctx_(ctx) {}
  static PortsList provided_ports() { return {bt::input_port<int>("site_id", "site to check")}; }

 private:
  NodeStatus on_tick() override {
    int id = -1;
    if (!get_input("site_id", &id)) return NodeStatus::kFailure;
    if (ctx_->landing_sites != nullptr) {
      const lsd::FinalCheckResult r = ctx_->landing_sites->final_check(id, ctx_->connector->now());
      return r.ok ? NodeStatus::kSuccess : NodeStatus::kFailure;
    }
    const auto* sites = published_sites(*ctx_);
    if (sites == nullptr) return NodeStatus::kFailure;
    for (const auto& s : *sites)
      if (s.id == id) return NodeStatus::kSuccess;
    return NodeStatus::kFailure;
  }
  MissionContext* ctx_;
};

/// LandingSiteSearch altitude radius spacing [max_distance]: descends to the (lower) search
/// altitude while flying `radius` ahead along the heading, then flies a lawnmower pattern
/// around the start position; Success as soon as a usable site within max_distance (default
/// twice the radius) of the vehicle is published, Failure when the pattern is done without
/// one. The forward leg comes first because the depth camera looks ahead, tilted down: going
/// straight ahead it sees new ground every frame, at the heights where it resolves rocks,
/// while the lawnmower's first legs (towards the pattern's far corner, and back along rows
/// already seen) show little new. A far site (the takeoff point, seen at low height) does not
/// end the search: it is not within this landing's reach.
class LandingSiteSearch final : public MissionAction {
 public:
  using MissionAction::MissionAction;
  static PortsList provided_ports() {
    return {
        bt::optional_input_port<double>("altitude", "search altitude [m]"),
        bt::optional_input_port<double>("radius", "pattern radius [m]"),
        bt::optional_input_port<double>("spacing", "row spacing [m]"),
        bt::optional_input_port<double>("max_distance", "a site this close ends the search [m]")};
  }

 private:
  NodeStatus on_start() override {
    LandingSiteSearchTask task;
    task.altitude_m = cfg().search_altitude;
    task.radius_m = cfg().search_radius;
    task.spacing_m = cfg().search_spacing;
    get_input("altitude", &task.altitude_m);
    get_input("radius", &task.radius_m);
    get_input("spacing", &task.spacing_m);
    max_distance_ = 2.0 * task.radius_m;
    get_input("max_distance", &max_distance_);
    const Eigen::Vector3d centre = tm().estimate.p_W;
    yaw_ = heading();
    const Eigen::Vector3d ahead(std::cos(yaw_), std::sin(yaw_), 0.0);
    points_.clear();
    // Glide down along the heading (the camera sweeps the ground ahead as it gets lower).
    points_.push_back(Eigen::Vector3d(centre.x(), centre.y(), task.altitude_m) +
                      task.radius_m * ahead);
    for (const auto& p : search_pattern(task, centre))
      points_.push_back(p);
    next_ = 0;
    if (ctx_->landing_sites != nullptr) ctx_->landing_sites->begin_search(clock());
    return on_running();
  }
  NodeStatus on_running() override {
    if (!tm().armed || tm().mode != FlightMode::kOffboard) return finish(false);
    if (any_usable(*ctx_, tm().estimate.p_W, max_distance_)) return finish(true);
    if (next_ >= points_.size()) return finish(false);
    if (fly_towards(points_[next_], cfg().search_speed) <= cfg().point_tolerance) ++next_;
    return NodeStatus::kRunning;
  }
  void on_halted() override {
    if (ctx_->landing_sites != nullptr) ctx_->landing_sites->end_search(clock());
  }
  NodeStatus finish(bool found) {
    // end_search raises NoLandingSitesFound when nothing at all is offered; a site offered
    // beyond reach does not make this search a success.
    if (ctx_->landing_sites != nullptr) ctx_->landing_sites->end_search(clock());
    return found ? NodeStatus::kSuccess : NodeStatus::kFailure;
  }
  std::vector<Eigen::Vector3d> points_;
  size_t next_ = 0;
  double max_distance_ = 0.0;  // [m]
};

}  // namespace

void register_landing_nodes(bt::Factory& f, MissionContext* ctx) {
  f.register_node_type<SelectLandingSite>("SelectLandingSite", ctx);
  f.register_node_type<FinalSiteCheck>("FinalSiteCheck", ctx);
  f.register_node_type<LandingSiteSearch>("LandingSiteSearch", ctx);
}

}  // namespace msh::autonomy::nodes
