// Mission nodes: load the plan, fly its waypoints, run their tasks, post internal events.
#include "autonomy/nodes/port_warning.hpp"  // first

#include <cmath>
#include <vector>

#include "autonomy/lsd/landing_site_manager.hpp"
#include "autonomy/nodes/flight_nodes.hpp"
#include "autonomy/nodes/node_base.hpp"

namespace msh::autonomy::nodes {
namespace {

const Waypoint* waypoint_at(const MissionContext& ctx, int index) {
  if (ctx.plan == nullptr || index < 0 || static_cast<size_t>(index) >= ctx.plan->waypoints.size())
    return nullptr;
  return &ctx.plan->waypoints[static_cast<size_t>(index)];
}

/// Evaluates a task's condition on the GlobalBlackboard (bool, int, double or string entry).
bool condition_holds(const Condition& c, const GlobalBlackboard& bb) {
  ConditionValue v;
  bool found = true;
  if (const bool* b = bb.get_ptr<bool>(c.key))
    v = *b;
  else if (const int* i = bb.get_ptr<int>(c.key))
    v = static_cast<std::int64_t>(*i);
  else if (const double* d = bb.get_ptr<double>(c.key))
    v = *d;
  else if (const std::string* s = bb.get_ptr<std::string>(c.key))
    v = *s;
  else
    found = false;
  return c.holds(found ? &v : nullptr);
}

/// LoadMission: resets the mission progress on the GlobalBlackboard (mission_index = 0,
/// waypoint_count, home = current position). Failure without a plan.
class LoadMission final : public bt::SyncActionNode {
 public:
  LoadMission(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::SyncActionNode(name, config), ctx_(ctx) {}

 private:
  NodeStatus on_tick() override {
    if (ctx_->plan == nullptr || ctx_->blackboard == nullptr) return NodeStatus::kFailure;
    ctx_->blackboard->set(keys::kMissionIndex, 0);
    ctx_->blackboard->set(keys::kWaypointCount, static_cast<int>(ctx_->plan->waypoints.size()));
    ctx_->blackboard->set(keys::kHome, Eigen::Vector3d(ctx_->connector->telemetry().estimate.p_W));
    return NodeStatus::kSuccess;
  }
  MissionContext* ctx_;
};

/// Base of the actions on the plan's waypoint at the input port `index`.
class WaypointAction : public MissionAction {
 public:
  using MissionAction::MissionAction;
  static PortsList provided_ports() {
    return {bt::input_port<int>("index", "waypoint index in the plan")};
  }

 protected:
  /// The plan's waypoint at `index` (nullptr when there is none).
  [[nodiscard]] const Waypoint* indexed_waypoint() const {
    int index = -1;
    get_input("index", &index);
    return waypoint_at(*ctx_, index);
  }
};

/// FlyToWaypoint index="{@mission_index}": flies to the plan's waypoint at its speed; a
/// takeoff waypoint is already done (Success), land/rtl waypoints are flown at the current
/// altitude (the Land state lands), a terrain-referenced waypoint at its height above the
/// ground (TerrainHold) all the way. Failure when disarmed or out of OFFBOARD.
class FlyToWaypoint final : public WaypointAction {
 public:
  using WaypointAction::WaypointAction;

 private:
  NodeStatus on_start() override {
    const Waypoint* wp = indexed_waypoint();
    if (wp == nullptr) return NodeStatus::kFailure;
    if (wp->kind == WaypointKind::kTakeoff) return NodeStatus::kSuccess;
    target_ = wp->p_W;
    if (wp->kind == WaypointKind::kReturnToLaunch) {
      const auto home = ctx_->blackboard->get<Eigen::Vector3d>(keys::kHome);
      target_ = home.value_or(Eigen::Vector3d::Zero());
    }
    if (wp->kind != WaypointKind::kWaypoint) target_.z() = tm().estimate.p_W.z();
    speed_ = wp->speed_mps > 0.0 ? wp->speed_mps : ctx_->plan->default_speed_mps;
    radius_ = wp->acceptance_radius_m > 0.0 ? wp->acceptance_radius_m
                                            : ctx_->plan->default_acceptance_radius_m;
    if (wp->yaw_rad) yaw_ = *wp->yaw_rad;
    terrain_ =
        wp->kind == WaypointKind::kWaypoint && wp->altitude_ref == AltitudeReference::kTerrain;
    if (terrain_) terrain_hold_.start(wp->p_W.z(), clock());
    return on_running();
  }
  NodeStatus on_running() override {
    if (!tm().armed || tm().mode != FlightMode::kOffboard) return NodeStatus::kFailure;
    const double left =
        terrain_ ? terrain_hold_.fly_towards(vehicle(), ctx_->landing_sites, target_.head<2>(),
                                             speed_, yaw_, cfg(), clock())
                 : cruise_towards(target_, speed_);
    return left <= radius_ ? NodeStatus::kSuccess : NodeStatus::kRunning;
  }
  TerrainHold terrain_hold_;
  bool terrain_ = false;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
  double speed_ = 1.0;
  double radius_ = 1.0;
};

/// ExecuteWaypointTasks index="{@mission_index}": runs the waypoint's tasks in order, each
/// only when its condition holds on the GlobalBlackboard: ScienceTask hovers for its duration
/// (at its heading), LandingSiteSearchTask flies its pattern (telling the LSD manager).
class ExecuteWaypointTasks final : public WaypointAction {
 public:
  using WaypointAction::WaypointAction;

 private:
  NodeStatus on_start() override {
    wp_ = indexed_waypoint();
    if (wp_ == nullptr) return NodeStatus::kFailure;
    task_ = 0;
    task_started_ = false;
    hover_at_ = tm().estimate.p_W;
    return on_running();
  }
  NodeStatus on_running() override {
    if (!tm().armed || tm().mode != FlightMode::kOffboard) return NodeStatus::kFailure;
    while (task_ < wp_->tasks.size()) {
      const Task& task = wp_->tasks[task_];
      if (!task_started_) {
        if (task.condition && !condition_holds(*task.condition, *ctx_->blackboard)) {
          ++task_;  // not assigned: skip it
          continue;
        }
        start_task(task);
      }
      if (!run_task(task)) return NodeStatus::kRunning;
      ++task_;
      task_started_ = false;
    }
    hold(hover_at_);
    return NodeStatus::kSuccess;
  }
  void on_halted() override {
    if (task_started_ && ctx_->landing_sites != nullptr && pattern_.size() > 0)
      ctx_->landing_sites->end_search(clock());
  }
  void start_task(const Task& task) {
    task_started_ = true;
    start_clock();
    pattern_.clear();
    next_point_ = 0;
    if (const auto* search = std::get_if<LandingSiteSearchTask>(&task.payload)) {
      pattern_ = search_pattern(*search, wp_->p_W);
      if (ctx_->landing_sites != nullptr) ctx_->landing_sites->begin_search(clock());
    }
  }
  // One step of the task; true when it is done.
  bool run_task(const Task& task) {
    if (const auto* science = std::get_if<ScienceTask>(&task.payload)) {
      if (science->yaw_rad) yaw_ = *science->yaw_rad;
      hold(hover_at_);
      return elapsed() >= science->duration_s;
    }
    if (next_point_ < pattern_.size()) {
      if (fly_towards(pattern_[next_point_], cfg().search_speed) <= cfg().point_tolerance)
        ++next_point_;
      return false;
    }
    if (ctx_->landing_sites != nullptr) ctx_->landing_sites->end_search(clock());
    return true;
  }
  const Waypoint* wp_ = nullptr;
  size_t task_ = 0;
  bool task_started_ = false;
  Eigen::Vector3d hover_at_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> pattern_;
  size_t next_point_ = 0;
};

/// ExecuteScienceTask duration_s yaw: hovers at the current position for duration_s.
class ExecuteScienceTask final : public MissionAction {
 public:
  using MissionAction::MissionAction;
  static PortsList provided_ports() {
    return {bt::input_port<double>("duration_s", "hover time [s]"),
            bt::optional_input_port<double>("yaw", "heading, ENU [rad]")};
  }

 private:
  NodeStatus on_start() override {
    get_input("duration_s", &duration_);
    get_input("yaw", &yaw_);
    at_ = tm().estimate.p_W;
    start_clock();
    return on_running();
  }
  NodeStatus on_running() override {
    if (!tm().armed || tm().mode != FlightMode::kOffboard) return NodeStatus::kFailure;
    hold(at_);
    return elapsed() >= duration_ ? NodeStatus::kSuccess : NodeStatus::kRunning;
  }
  double duration_ = 0.0;
  Eigen::Vector3d at_ = Eigen::Vector3d::Zero();
};

/// NextWaypoint index="{@mission_index}": index + 1.
class NextWaypoint final : public bt::SyncActionNode {
 public:
  using bt::SyncActionNode::SyncActionNode;
  static PortsList provided_ports() {
    return {bt::bidirectional_port<int>("index", "waypoint index to advance")};
  }

 private:
  NodeStatus on_tick() override {
    int index = 0;
    if (!get_input("index", &index)) return NodeStatus::kFailure;
    set_output("index", index + 1);
    return NodeStatus::kSuccess;
  }
};

/// MissionComplete: every waypoint of the plan was flown (mission_index >= waypoint_count).
class MissionComplete final : public bt::ConditionNode {
 public:
  MissionComplete(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::ConditionNode(name, config), ctx_(ctx) {}

 private:
  NodeStatus on_tick() override {
    const int* index = ctx_->blackboard->get_ptr<int>(keys::kMissionIndex);
    const int* count = ctx_->blackboard->get_ptr<int>(keys::kWaypointCount);
    return index != nullptr && count != nullptr && *index >= *count ? NodeStatus::kSuccess
                                                                    : NodeStatus::kFailure;
  }
  MissionContext* ctx_;
};

/// PostEvent event="Name": raises an internal event for the FSM (e.g. LandingSiteSearchFailed)
/// and succeeds.
class PostEvent final : public bt::SyncActionNode {
 public:
  PostEvent(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::SyncActionNode(name, config), ctx_(ctx) {
    get_input("event", &event_.name);
    event_.source = EventSource::kBehaviorTree;
    event_.detail = "posted by " + this->path();
  }
  static PortsList provided_ports() {
    return {bt::input_port<std::string>("event", "event name (a transition table key)")};
  }

 private:
  NodeStatus on_tick() override {
    if (ctx_->post_event) {
      event_.stamp = ctx_->connector->now();
      ctx_->post_event(event_);
    }
    return NodeStatus::kSuccess;
  }
  MissionContext* ctx_;
  Event event_;
};

}  // namespace

void register_mission_task_nodes(bt::Factory& f, MissionContext* ctx) {
  f.register_node_type<LoadMission>("LoadMission", ctx);
  f.register_node_type<FlyToWaypoint>("FlyToWaypoint", ctx);
  f.register_node_type<ExecuteWaypointTasks>("ExecuteWaypointTasks", ctx);
  f.register_node_type<ExecuteScienceTask>("ExecuteScienceTask", ctx);
  f.register_node_type<NextWaypoint>("NextWaypoint");
  f.register_node_type<MissionComplete>("MissionComplete", ctx);
  f.register_node_type<PostEvent>("PostEvent", ctx);
}

}  // namespace msh::autonomy::nodes
