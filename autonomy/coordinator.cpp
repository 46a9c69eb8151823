#include "autonomy/coordinator.hpp"

#include <cmath>
#include <optional>

#include "autonomy/fsm/bt_state.hpp"
#include "autonomy/lsd/landing_site_manager.hpp"
#include "autonomy/nodes/register_mission_nodes.hpp"

namespace msh::autonomy {

void CoordinatorConfig::declare_parameters(ParameterServer* p) {
  const CoordinatorConfig d;
  // 20 Hz: the rate the paper's VOXL2 autonomy ticks its trees (well above PX4's 2 Hz
  // OFFBOARD setpoint minimum, COM_OF_LOSS_T 0.5 s).
  p->declare("autonomy.bt_rate_hz", d.bt_rate_hz, 1.0, 1000.0, "BT tick rate [Hz]");
  p->declare("autonomy.lsd.enabled", d.lsd_enabled, "run the Landing Site Manager");
  p->declare("autonomy.lsd.max_slope_deg", d.lsd_max_slope_deg, 0.1, 89.9,
             "steepest ground slope of a landing site [deg] (LsdParams::max_slope)");
}

CoordinatorConfig CoordinatorConfig::from_params(const ParameterServer& p) {
  CoordinatorConfig c;
  c.bt_rate_hz = p.get<double>("autonomy.bt_rate_hz");
  c.lsd_enabled = p.get<bool>("autonomy.lsd.enabled");
  c.lsd_max_slope_deg = p.get<double>("autonomy.lsd.max_slope_deg");
  return c;
}

void Coordinator::declare_parameters(ParameterServer* params) {
  CoordinatorConfig::declare_parameters(params);
  nodes::MissionNodeConfig::declare_parameters(params);
  DeadReckoningConfig::declare_parameters(params);
  HealthguardConfig::declare_parameters(params);
}

ParameterServer Coordinator::default_parameters(const std::string& config_path) {
  ParameterServer params;
  declare_parameters(&params);
  const fsm::TransitionTable table = fsm::TransitionTable::load_file(config_path);
  if (!table.parameters_file().empty()) params.load_yaml_file(table.parameters_file());
  return params;
}

// Forwards FSM records and BT status changes to the observer, keeps the transition log.
class Coordinator::Relay final : public fsm::FsmObserver {
 public:
  explicit Relay(Coordinator* c) : c_(c) {}
  void on_event(const fsm::TransitionRecord& r) override {
    // The log is bounded (a pathological re-entry loop must not grow memory without end);
    // the observer still sees every record.
    if (r.outcome == fsm::EventOutcome::kTransition &&
        c_->transitions_.size() < kMaxRecordedTransitions)
      c_->transitions_.push_back(r);
    if (c_->observer_ != nullptr) c_->observer_->on_transition(r);
  }

 private:
  Coordinator* c_;
};

Coordinator::Coordinator(const std::string& config_path, Connector& connector,
                         const ParameterServer& params, MissionPlan plan, const Options& options)
    : table_(fsm::TransitionTable::load_file(config_path)),
      connector_(connector),
      config_(CoordinatorConfig::from_params(params)),
      nav_(connector, DeadReckoningConfig::from_params(params),
           nodes::MissionNodeConfig::from_params(params).min_confidence),
      plan_(std::move(plan)),
      healthguard_(HealthguardConfig::from_params(params)),
      queue_(table_, 64) {
  if (config_.lsd_enabled) {
    lsd::LsdParams lp;
    lp.max_slope = config_.lsd_max_slope_deg * M_PI / 180.0;
    lsd_ = std::make_unique<lsd::LandingSiteManager>(lp);
  }
  context_.connector = &nav_;
  context_.blackboard = &blackboard_;
  context_.plan = &plan_;
  context_.landing_sites = lsd_.get();
  context_.config = nodes::MissionNodeConfig::from_params(params);
  context_.energy = &healthguard_.energy_model();
  context_.capacity_fallback_ah = healthguard_.config().battery_capacity_ah;
  context_.post_event = [this](const Event& e) { queue(e, fsm_ ? fsm_->epoch() : 0); };
  nodes::register_mission_nodes(factory_, &context_);
  if (options.customize_factory) options.customize_factory(factory_);
  factory_.set_clock([this] { return connector_.now(); });

  bt_period_ = static_cast<TimeNs>(std::llround(1e9 / config_.bt_rate_hz));
  scratch_events_.reserve(16);
  transitions_.reserve(256);

  // One BtState per row, each tree under the GlobalBlackboard, observed for the trace.
  std::vector<std::unique_ptr<fsm::State>> states;
  for (const fsm::StateSpec& spec : table_.states()) {
    if (spec.tree_file.empty())
      throw config::InputError(spec.where.str() + ": state '" + spec.name + "' names no tree");
    factory_.register_behavior_tree_from_file(spec.tree_file);
    const std::string id = spec.tree_id.empty() ? factory_.main_tree_id() : spec.tree_id;
    bt::Tree tree = factory_.create_tree(id, blackboard_.scope());
    auto state = std::make_unique<fsm::BtState>(spec.name, std::move(tree));
    const std::string* name = &spec.name;
    state->tree().add_status_observer([this, name](const bt::StatusChange& change) {
      if (observer_ != nullptr) observer_->on_bt_status(*name, change);
    });
    states.push_back(std::move(state));
  }
  fsm_ = std::make_unique<fsm::Fsm>(table_, std::move(states));
  relay_ = std::make_unique<Relay>(this);
  fsm_->set_observer(relay_.get());
}

Coordinator::~Coordinator() = default;

bool Coordinator::finished() const {
  return fsm_->finished();
}

void Coordinator::queue(const Event& event, std::uint64_t epoch) {
  const fsm::EventId id = table_.event_id(event.name);
  if (observer_ != nullptr) observer_->on_event(event, id != fsm::kNone);
  if (id == fsm::kNone) return;
  fsm::QueuedEvent q;
  q.event = id;
  q.source = event.source;
  q.stamp = event.stamp;
  q.measurement = event.measurement;
  q.epoch = event.source == EventSource::kBehaviorTree ? epoch : fsm::Fsm::kAnyEpoch;
  queue_.push(q);
}

void Coordinator::post_event(const Event& event) {
  queue(event, fsm::Fsm::kAnyEpoch);
}

void Coordinator::dispatch_pending(TimeNs now) {
  fsm::QueuedEvent e;
  while (queue_.pop(&e))
    fsm_->dispatch(e.event, now, e.epoch);
}

void Coordinator::run_lsd() {
  if (!lsd_) return;
  bool updated = false;
  while (nav_.poll_depth_frame(&frame_)) {
    lsd_->update(frame_);
    updated = true;
  }
  if (updated) blackboard_.set(nodes::keys::kLandingSites, lsd_->sites());
  for (const Event& e : lsd_->take_events())
    queue(e, fsm::Fsm::kAnyEpoch);
}

void Coordinator::step(TimeNs now) {
  if (!started_) {
    started_ = true;
    fsm_->start(now);
    next_tick_ = now;
  }
  // The navigation frame first: at the switch to dead reckoning the landing-site map, built on
  // frames posed by the drifting estimate, is dropped (NavigationFrame).
  nav_.update();
  if (nav_.switched() && lsd_) {
    lsd_->clear_map();
    blackboard_.set(nodes::keys::kLandingSites, lsd_->sites());
  }
  // External events: Healthguard (on the estimator's own telemetry), LSD.
  scratch_events_.clear();
  const VehicleTelemetry& tm = connector_.telemetry();
  const PoseEstimate& nav = nav_.telemetry().estimate;
  // The landing-site map's ground where the range finder's beam met it: the altimeter's second
  // reference. The map is in the navigation frame; its height is handed over in the
  // estimator's (z offset).
  std::optional<double> map_ground;
  if (lsd_ && nav.valid) {
    map_ground = lsd_->ground_height(nav.p_W.head<2>() + tm.range.ground_offset_W);
    if (map_ground) *map_ground += tm.estimate.p_W.z() - nav.p_W.z();
  }
  healthguard_.set_map_ground(map_ground);
  healthguard_.step(now, tm, &scratch_events_);
  for (const Event& e : scratch_events_)
    queue(e, fsm::Fsm::kAnyEpoch);
  run_lsd();
  dispatch_pending(now);

  // The current state's tree, at the BT rate; its outcome is applied in the same step.
  if (now >= next_tick_) {
    while (next_tick_ <= now)
      next_tick_ += bt_period_;
    const std::uint64_t epoch = fsm_->epoch();
    const fsm::TickResult r = fsm_->tick(now);
    // Events the tree's nodes raised through the Landing Site Manager during this tick (a
    // failed final check) compete with the tree's own outcome by priority, in this step.
    if (lsd_) {
      for (const Event& e : lsd_->take_events())
        queue(e, fsm::Fsm::kAnyEpoch);
    }
    if (r.completed && !fsm_->finished()) {
      Event outcome;
      outcome.name = r.status == fsm::StateStatus::kSuccess ? events::kSuccess : events::kFailure;
      outcome.source = EventSource::kBehaviorTree;
      outcome.stamp = now;
      queue(outcome, epoch);
    }
    dispatch_pending(now);
  }
}

}  // namespace msh::autonomy
