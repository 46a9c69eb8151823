#include "scenarios/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "autonomy/coordinator.hpp"
#include "engine/rng.hpp"
#include "engine/scheduler.hpp"
#include "scenarios/plan_generator.hpp"
#include "scenarios/sim_connector.hpp"
#include "scenarios/transition_oracle.hpp"
#include "vehicle/vehicle_sim.hpp"

namespace msh::scenarios {
namespace {

using engine::Period;
using engine::SimTime;

// Scheduler phases: the order of DESIGN.md's lockstep loop within one instant.
enum Phase : int {
  kPhaseInject = 0,
  kPhasePhysics = 1,
  kPhaseController = 2,
  kPhaseSensors = 3,
  kPhaseAutonomy = 4,
  kPhaseRecord = 5,
};

// The Healthguard event a physical fault should cause (for detection accuracy / latency).
std::vector<std::string> expected_events(const std::string& component) {
  if (component == "rotor") return {autonomy::events::kActuatorFailure};
  if (component == "battery") {
    return {autonomy::events::kBatteryLow, autonomy::events::kBatteryCritical,
            autonomy::events::kEmergencyBattery};
  }
  if (component == "estimator") return {autonomy::events::kStateEstimatorFailure};
  if (component == "lrf") return {autonomy::events::kAltimeterInconsistent};
  if (component == "link") return {autonomy::events::kLinkLost};
  return {};
}

const char* source_name(autonomy::EventSource s) {
  switch (s) {
    case autonomy::EventSource::kBehaviorTree:
      return "bt";
    case autonomy::EventSource::kHealthguard:
      return "healthguard";
    case autonomy::EventSource::kLandingSiteManager:
      return "lsd";
    case autonomy::EventSource::kLink:
      return "link";
    case autonomy::EventSource::kOperator:
      return "operator";
    case autonomy::EventSource::kInjected:
      return "injected";
  }
  return "unknown";
}

/// One trial: owns the mutable state (MuJoCo's mjData) and wires it together.
class Simulation final : public autonomy::CoordinatorObserver {
 public:
  Simulation(const ScenarioModel& model, const TrialRequest& req, engine::Trace* trace)
      : model_(model),
        req_(req),
        spec_(model.spec()),
        terrain_(model.terrain(req.overrides.terrain_seed)),
        trace_(trace),
        oracle_(model.expected_fsm(),
                // An event must cause its transition within two autonomy periods.
                2 * (1000000000LL / spec_.rates.autonomy_hz) + 1) {
    build_vehicle();
    build_autonomy();
    schedule();
  }

  TrialRecord run() {
    const SimTime limit = SimTime::from_seconds(spec_.max_sim_time_s);
    sched_.set_stop_condition([this] { return done_; });
    sched_.run_until(limit);
    return finish(sched_.now() >= limit && !done_);
  }

  // --- CoordinatorObserver ---
  void on_transition(const autonomy::fsm::TransitionRecord& r) override {
    note_delivery(r);
    if (r.outcome == autonomy::fsm::EventOutcome::kStale) {
      // A BT outcome of a state instance that was already left (re-entered in the same step):
      // the FSM drops it by design, so the oracle must not expect its transition.
      oracle_.on_dropped(r.time, state_, std::string(r.event_name));
    }
    if (r.outcome == autonomy::fsm::EventOutcome::kSelfTransition) {
      oracle_.on_self_transition(r.time, state_, std::string(r.event_name));
    }
    if (r.outcome != autonomy::fsm::EventOutcome::kTransition) {
      trace_->event(SimTime::from_ns(r.time), "fsm", "self", std::string(r.event_name));
      return;
    }
    const std::string from(r.from_name);
    const std::string to(r.to_name);
    const std::string ev(r.event_name);
    trace_->event(SimTime::from_ns(r.time), "fsm", "transition", from + "->" + to + " on " + ev);
    if (from.empty()) {  // initial entry
      state_ = to;
      return;
    }
    const bool ok = oracle_.on_transition(r.time, from, to, ev);
    rec_.transition_rows.push_back({SimTime::from_ns(r.time).seconds(), from, to, ev, ok});
    if (to == "EmergencyLand") emergency_ = true;
    state_ = to;
    state_entered_ = SimTime::from_ns(r.time);
    add_series_row();
  }

  void on_bt_status(std::string_view state, const autonomy::bt::StatusChange& c) override {
    (void)state;
    // Digest every status change (cheap); keep only root-level ones as CSV events.
    trace_->event(SimTime::from_ns(c.stamp), "bt", c.path, autonomy::bt::to_string(c.status));
  }

  /// The autonomy's navigation frame switching to dead reckoning, and its budget running out,
  /// as events of their own (trace and events.csv): not FSM events, but what a reviewer of an
  /// estimator-failure trial needs to see.
  void note_navigation(SimTime now) {
    const autonomy::NavigationFrame& nav = coordinator_->navigation();
    if (nav.dead_reckoning() == nav_dead_reckoning_ && nav.trusted() == nav_trusted_) return;
    const char* name = nullptr;
    const char* detail = nullptr;
    if (nav.dead_reckoning() && !nav_dead_reckoning_) {
      name = "DeadReckoningStarted";
      detail = nav.trusted() ? "position estimate not trusted: dead reckoning on the velocity "
                               "estimate; landing-site map cleared"
                             : "position estimate not trusted and no velocity to integrate";
    } else {
      name = "DeadReckoningExpired";
      detail = "dead reckoning past its budget or the estimate invalid: position not trusted";
    }
    nav_dead_reckoning_ = nav.dead_reckoning();
    nav_trusted_ = nav.trusted();
    trace_->event(now, "navigation", name, detail);
    rec_.events.push_back({now.seconds(), "navigation", name, state_, detail});
  }

  void on_event(const autonomy::Event& e, bool known) override {
    const SimTime t = SimTime::from_ns(e.stamp);
    trace_->event(t, source_name(e.source), e.name, e.detail);
    if (!known) return;
    // Internal BT outcomes are part of the oracle's input too.
    oracle_.on_event(e.stamp, state_, e.name);
    if (e.source == autonomy::EventSource::kBehaviorTree &&
        (e.name == autonomy::events::kSuccess || e.name == autonomy::events::kFailure)) {
      return;  // not listed in events.csv: transitions.csv has them
    }
    rec_.events.push_back({t.seconds(), source_name(e.source), e.name, state_, e.detail});
    if (e.source == autonomy::EventSource::kHealthguard) judge_health_event(e, t);
  }

 private:
  void build_vehicle() {
    vehicle::VehicleSimConfig cfg;
    cfg.params = model_.vehicle_params();
    const auto& o = req_.overrides;
    engine::Rng wind_rng(
        engine::derive_seed(req_.seed, 0, static_cast<std::uint64_t>(engine::Stream::kWind)));
    const double wind = o.wind_mps.value_or(spec_.wind_mps);
    const double dir = wind_rng.uniform(0.0, 2.0 * std::numbers::pi);
    cfg.params.wind.mean_W = {wind * std::cos(dir), wind * std::sin(dir), 0.0};
    cfg.params.wind.gust_sigma = spec_.gust_mps;
    if (o.battery_capacity_scale) {
      cfg.params.battery.capacity_ah *= *o.battery_capacity_scale;
      cfg.params.battery.exp_capacity_ah *= *o.battery_capacity_scale;
      cfg.params.battery.nominal_capacity_ah *= *o.battery_capacity_scale;
    }
    cfg.params.battery.initial_soc = o.initial_soc.value_or(spec_.initial_soc);
    if (o.sensor_noise_scale) {
      const double s = *o.sensor_noise_scale;
      cfg.params.lrf.noise_sigma *= s;
      cfg.params.lrf.noise_per_m *= s;
      cfg.params.camera.range_sigma_per_m *= s;
      cfg.params.estimator.velocity_noise *= s;
    }
    cfg.campaign_seed = req_.seed;
    cfg.trial_index = 0;
    cfg.start_p_W = terrain_->home_W;
    cfg.start_on_ground = true;
    cfg.terrain = terrain_->ode.get();
    const auto& faults = o.faults.empty() ? spec_.faults : o.faults;
    for (const auto& f : faults) {
      if (f.component == "link") {
        link_loss_at_ = SimTime::from_seconds(f.onset_s);
      } else {
        vehicle::Fault vf;
        vf.component = vehicle::FaultTable::parse_component(f.component);
        vf.type = vehicle::FaultTable::parse_type(f.type);
        vf.index = vf.component == vehicle::FaultComponent::kRotor ? f.index : -1;
        vf.onset = SimTime::from_seconds(f.onset_s);
        vf.magnitude = f.magnitude;
        cfg.faults.add(vf);
      }
      if (rec_.fault_kind.empty()) {
        rec_.fault_kind = f.component + "." + f.type;
        rec_.fault_onset_s = f.onset_s;
        rec_.fault_magnitude = f.magnitude;
        fault_component_ = f.component;
        fault_onset_ = SimTime::from_seconds(f.onset_s);
        rec_.detected = expected_events(f.component).empty() ? -1 : 0;
      }
    }
    vehicle_ = std::make_unique<vehicle::VehicleSim>(cfg);
    if (req_.truth_report_offset) vehicle_->set_truth_report_offset(*req_.truth_report_offset);
    vehicle_->set_trace(trace_);
    conn_ = std::make_unique<SimConnector>(vehicle_.get(), terrain_->home_W);
    conn_->set_link_loss(link_loss_at_);
  }

  void build_autonomy() {
    plan_ = model_.plan();
    const auto& o = req_.overrides;
    if (o.waypoints || o.mission_length_m) {
      PlanDispersion d;
      d.waypoints = o.waypoints.value_or(static_cast<int>(plan_.waypoints.size()));
      d.length_m = o.mission_length_m.value_or(plan_.statistics().horizontal_m);
      // Stay 30 m inside the terrain (relative to home).
      const auto& hm = terrain_->terrain.heightmap;
      d.min_xy = hm.min_xy() - terrain_->home_W.head<2>() + Eigen::Vector2d(30, 30);
      d.max_xy = hm.max_xy() - terrain_->home_W.head<2>() - Eigen::Vector2d(30, 30);
      engine::Rng rng(engine::derive_seed(req_.seed, 0,
                                          static_cast<std::uint64_t>(engine::Stream::kDispersion)));
      plan_ = generate_plan(model_.plan(), d, rng);
    }
    rec_.waypoints = static_cast<int>(plan_.waypoints.size());
    rec_.planned_distance_m = plan_.statistics().horizontal_m;
    coordinator_ = std::make_unique<autonomy::Coordinator>(spec_.autonomy_config, *conn_,
                                                           model_.parameters(), plan_);
    coordinator_->set_observer(this);
    injections_ = o.events.empty() ? spec_.events : o.events;
    injected_.assign(injections_.size(), false);
    if (!injections_.empty()) {
      const EventInjection& first = injections_.front();
      rec_.injected_event = first.event;
      if (first.trigger == EventInjection::Trigger::kOnState) rec_.intended_state = first.state;
      rec_.delivered = 0;  // until the FSM applies it
    }
  }

  void schedule() {
    const auto& r = spec_.rates;
    sched_.add_periodic("physics", Period::hz(r.physics_hz), kPhasePhysics, [this](SimTime now) {
      const SimTime dt =
          now - last_physics_ +
          (first_physics_ ? SimTime::from_ns(1000000000 / spec_.rates.physics_hz) : SimTime());
      first_physics_ = false;
      last_physics_ = now;
      if (dt.ns() > 0) vehicle_->step_physics(dt);
      track_truth();
    });
    sched_.add_periodic("controller", Period::hz(r.controller_hz), kPhaseController,
                        [this](SimTime now) { vehicle_->step_controller(now); });
    sched_.add_periodic("lrf", Period::hz(r.lrf_hz), kPhaseSensors, [this](SimTime) {
      conn_->set_range(vehicle_->sample_lrf(*terrain_->caster));
    });
    sched_.add_periodic("camera", Period::hz(r.camera_hz), kPhaseSensors, [this](SimTime) {
      vehicle::DepthCloud cloud;
      if (vehicle_->capture_depth(*terrain_->caster, &cloud)) conn_->push_depth(std::move(cloud));
    });
    sched_.add_periodic("autonomy", Period::hz(r.autonomy_hz), kPhaseAutonomy, [this](SimTime now) {
      inject(now);
      conn_->refresh(now);
      coordinator_->step(now.ns());
      note_navigation(now);
      check_end(now);
    });
    sched_.add_periodic("record", Period::hz(r.trace_hz), kPhaseRecord, [this](SimTime now) {
      vehicle_->record_sample(*trace_);
      if (now >= next_series_) {
        add_series_row();
        next_series_ = now + SimTime::from_whole_seconds(1);
      }
    });
  }

  // Autonomy-level event injection (first campaign): delivered as the Healthguard would.
  void inject(SimTime now) {
    for (std::size_t i = 0; i < injections_.size(); ++i) {
      if (injected_[i]) continue;
      const EventInjection& e = injections_[i];
      bool due = false;
      switch (e.trigger) {
        case EventInjection::Trigger::kAtTime:
          due = now >= SimTime::from_seconds(e.time_s + e.delay_s);
          break;
        case EventInjection::Trigger::kOnState:
          due = state_ == e.state && now >= state_entered_ + SimTime::from_seconds(e.delay_s);
          break;
        case EventInjection::Trigger::kAtWaypoint:
          if (e.waypoint < static_cast<int>(reached_at_.size()) &&
              reached_at_[static_cast<std::size_t>(e.waypoint)]) {
            due = now >= *reached_at_[static_cast<std::size_t>(e.waypoint)] +
                             SimTime::from_seconds(e.delay_s);
          }
          break;
      }
      if (!due) continue;
      injected_[i] = true;
      autonomy::Event ev;
      ev.name = e.event;
      ev.source = autonomy::EventSource::kInjected;
      ev.stamp = now.ns();
      ev.detail = "injected";
      if (i == 0) {  // the first listed injection is the one the trial records
        rec_.injected_time_s = now.seconds();
        injected_at_ns_ = now.ns();
        awaiting_delivery_ = true;
      }
      coordinator_->post_event(ev);
    }
  }

  /// The first listed injection is delivered when the FSM applies it (transition or
  /// self-transition): the state it was applied in is `injected_state`. The Coordinator dispatches
  /// events posted before its step in that step, more urgent ones first, so a Healthguard event of
  /// the same step can move the FSM on before the injected one is applied.
  void note_delivery(const autonomy::fsm::TransitionRecord& r) {
    if (!awaiting_delivery_ || r.event_name != rec_.injected_event || r.from_name.empty() ||
        r.time != injected_at_ns_) {
      return;
    }
    awaiting_delivery_ = false;
    rec_.injected_state = std::string(r.from_name);
    rec_.delivered =
        rec_.intended_state.empty() || rec_.intended_state == rec_.injected_state ? 1 : 0;
  }

  // Ground-truth bookkeeping at physics rate: distance, waypoints reached, airborne.
  void track_truth() {
    const vehicle::TruthState& t = vehicle_->truth();
    if (have_last_p_) distance_ += (t.p_W - last_p_).head<2>().norm();
    last_p_ = t.p_W;
    have_last_p_ = true;
    const Eigen::Vector3d p_home = t.p_W - terrain_->home_W;
    if (reached_at_.size() != plan_.waypoints.size())
      reached_at_.assign(plan_.waypoints.size(), std::nullopt);
    if (next_wp_ < plan_.waypoints.size()) {
      const auto& w = plan_.waypoints[next_wp_];
      const double tol = std::max(3.0, 2.0 * w.acceptance_radius_m);
      bool reached = false;
      switch (w.kind) {
        case autonomy::WaypointKind::kTakeoff:
          reached = p_home.z() >= w.p_W.z() - tol;
          break;
        case autonomy::WaypointKind::kWaypoint:
          reached = (p_home - w.p_W).norm() <= tol;
          break;
        case autonomy::WaypointKind::kLand:
        case autonomy::WaypointKind::kReturnToLaunch:
          reached = (p_home - w.p_W).head<2>().norm() <= tol + 10.0;  // lands at a site nearby
          break;
      }
      if (reached) reached_at_[next_wp_++] = vehicle_->now();
    }
    const double agl = t.p_W.z() - terrain_->terrain.heightmap.height_at(t.p_W.x(), t.p_W.y());
    if (agl > 1.0) airborne_ = true;
  }

  void judge_health_event(const autonomy::Event& e, SimTime t) {
    const auto want = expected_events(fault_component_);
    const bool matches = std::find(want.begin(), want.end(), e.name) != want.end();
    if (matches && t >= fault_onset_) {
      if (rec_.detected == 0) {
        rec_.detected = 1;
        rec_.detection_latency_s = (t - fault_onset_).seconds();
      }
      return;
    }
    // Battery events are true detections when the pack really is that low.
    const bool battery_event = e.name == autonomy::events::kBatteryLow ||
                               e.name == autonomy::events::kBatteryCritical ||
                               e.name == autonomy::events::kEmergencyBattery;
    if (battery_event && vehicle_->battery_truth().state_of_charge < 0.40) return;
    ++rec_.false_alarms;
  }

  void check_end(SimTime now) {
    if (vehicle_->contact().crashed) {
      done_ = true;
      return;
    }
    if (coordinator_->finished()) {
      // The autonomy is done; let the flight controller finish (auto-disarm) for a few seconds.
      if (!finished_at_) finished_at_ = now;
      const bool settled = !vehicle_->fc().armed() || !airborne_;
      if (settled || now - *finished_at_ > SimTime::from_whole_seconds(60)) done_ = true;
    }
  }

  void add_series_row() {
    if (!req_.series) return;
    const auto& t = vehicle_->truth();
    const auto& e = vehicle_->estimate();
    SeriesRow s;
    s.time_s = vehicle_->now().seconds();
    s.x = t.p_W.x();
    s.y = t.p_W.y();
    s.z = t.p_W.z();
    s.est_x = e.p_W.x();
    s.est_y = e.p_W.y();
    s.est_z = e.p_W.z();
    s.agl = t.p_W.z() - terrain_->terrain.heightmap.height_at(t.p_W.x(), t.p_W.y());
    const vehicle::BatteryTruth bat = vehicle_->battery_truth();
    s.soc = bat.state_of_charge;
    s.voltage = bat.voltage;
    s.state = state_;
    rec_.series.push_back(s);
  }

  TrialRecord finish(bool timed_out) {
    oracle_.finish();
    const auto& contact = vehicle_->contact();
    rec_.final_state = std::string(coordinator_->current_state());
    rec_.sim_time_s = sched_.now().seconds();
    rec_.transitions = oracle_.transitions();
    rec_.incorrect_transitions = oracle_.incorrect();
    for (const auto& f : oracle_.findings()) {
      rec_.events.push_back({rec_.sim_time_s, "oracle", "IncorrectTransition", state_, f});
    }
    rec_.distance_flown_m = distance_;
    rec_.energy_used_wh = vehicle_->battery_truth().energy_drawn_j / 3600.0;
    std::size_t reached = 0;
    for (const auto& r : reached_at_)
      reached += r ? 1 : 0;
    rec_.mission_completion =
        plan_.waypoints.empty() ? 0.0 : static_cast<double>(reached) / plan_.waypoints.size();
    const bool on_ground = !airborne_ || contact.touchdowns > 0;
    bool safe_site = true;
    if (airborne_ && contact.touchdowns > 0) {
      rec_.landing_x = contact.touchdown_p_W.x();
      rec_.landing_y = contact.touchdown_p_W.y();
      safe_site = terrain_->hazard->is_safe(rec_.landing_x, rec_.landing_y);
      rec_.landing_verdict = safe_site ? "safe" : "unsafe";
    }
    // Physical harm first (it happened, whatever the trial was for), then whether the trial
    // tested what it was meant to, then how it ended.
    if (contact.crashed) {
      rec_.outcome = Outcome::kCrash;
      rec_.error = "crash: " + contact.crash_reason;
    } else if (!safe_site) {
      rec_.outcome = Outcome::kUnsafeLanding;
      rec_.error = "gentle touchdown on ground the truth hazard map marks unsafe";
    } else if (rec_.delivered == 0) {
      rec_.outcome = Outcome::kInvalid;
      rec_.error = "injected " + rec_.injected_event + " was not delivered in " +
                   (rec_.intended_state.empty() ? std::string("time") : rec_.intended_state) +
                   (rec_.injected_state.empty() ? std::string(" (never applied)")
                                                : " (applied in " + rec_.injected_state + ")");
    } else if (timed_out || !coordinator_->finished() || (airborne_ && !on_ground)) {
      rec_.outcome = Outcome::kHung;  // no final state in time, or one reached in the air
    } else if (emergency_) {
      rec_.outcome = Outcome::kEmergencyLanded;
    } else if (reached == plan_.waypoints.size() && reached > 0) {
      rec_.outcome = Outcome::kCompleted;
    } else {
      rec_.outcome = Outcome::kLandedEarly;
    }
    trace_->event(sched_.now(), "trial", "outcome", outcome_name(rec_.outcome));
    rec_.digest = engine::digest_hex(trace_->digest());
    return std::move(rec_);
  }

  const ScenarioModel& model_;
  TrialRequest req_;
  const ScenarioSpec& spec_;
  std::shared_ptr<const TerrainAssets> terrain_;
  engine::Trace* trace_;
  TransitionOracle oracle_;
  engine::Scheduler sched_;
  std::unique_ptr<vehicle::VehicleSim> vehicle_;
  std::unique_ptr<SimConnector> conn_;
  std::unique_ptr<autonomy::Coordinator> coordinator_;
  autonomy::MissionPlan plan_;
  std::vector<EventInjection> injections_;
  std::vector<bool> injected_;
  bool awaiting_delivery_ = false;   // the first injection is posted, not yet applied
  std::int64_t injected_at_ns_ = 0;  // when it was posted (the step that applies it)
  TrialRecord rec_;
  std::string state_;
  bool nav_dead_reckoning_ = false;
  bool nav_trusted_ = false;
  SimTime state_entered_;
  SimTime last_physics_;
  bool first_physics_ = true;
  SimTime next_series_;
  SimTime link_loss_at_ = SimTime::max();
  std::string fault_component_;
  SimTime fault_onset_ = SimTime::max();
  std::vector<std::optional<SimTime>> reached_at_;
  std::size_t next_wp_ = 0;
  Eigen::Vector3d last_p_ = Eigen::Vector3d::Zero();
  bool have_last_p_ = false;
  double distance_ = 0.0;
  bool airborne_ = false;
  bool emergency_ = false;
  bool done_ = false;
  std::optional<SimTime> finished_at_;
};

}  // namespace

TrialRecord run_trial(const ScenarioModel& model, const TrialRequest& request,
                      engine::Trace* trace) {
  engine::Trace local;
  engine::Trace* t = trace != nullptr ? trace : &local;
  try {
    Simulation sim(model, request, t);
    TrialRecord r = sim.run();
    r.index = request.index;
    r.seed = request.seed;
    return r;
  } catch (const std::exception& e) {
    TrialRecord r;
    r.index = request.index;
    r.seed = request.seed;
    r.outcome = Outcome::kError;
    r.error = e.what();
    r.digest = engine::digest_hex(t->digest());
    return r;
  }
}

}  // namespace msh::scenarios
