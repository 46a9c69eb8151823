// The energy check of PreChecks (autonomy/healthguard/energy_model.hpp).
#include "autonomy/healthguard/energy_model.hpp"
#include "autonomy/nodes/node_base.hpp"

namespace msh::autonomy::nodes {

namespace {

/// CheckMissionEnergy: fails, and records why in MissionContext::refusal, when the whole plan
/// from home, the Land state's search and landing and the reserve need more energy than the
/// battery has above its floor. Succeeds when they fit, and when nothing can be priced (no
/// energy model, no capacity): then the in-flight margin and the SoC levels still watch.
class CheckMissionEnergy final : public bt::ConditionNode {
 public:
  CheckMissionEnergy(const std::string& name, const bt::NodeConfig& config, MissionContext* ctx)
      : bt::ConditionNode(name, config), ctx_(ctx) {}

 private:
  NodeStatus on_tick() override {
    if (ctx_->energy == nullptr || ctx_->plan == nullptr || !ctx_->energy->configured()) {
      ctx_->energy_estimate = "no energy model";
      return NodeStatus::kSuccess;
    }
    const EnergyModel& model = *ctx_->energy;
    StatsOptions speeds;
    speeds.climb_rate_mps = ctx_->config.climb_speed;
    speeds.descent_rate_mps = ctx_->config.descend_speed;
    speeds.search_speed_mps = ctx_->config.search_speed;
    const double flight_s = model.plan_time_s(*ctx_->plan, 0, Eigen::Vector3d::Zero(), speeds);
    const EnergyEstimate e = model.estimate(
        flight_s, true, 0.0, ctx_->connector->telemetry().battery, ctx_->capacity_fallback_ah);
    ctx_->energy_estimate = e.describe();
    if (e.feasible()) return NodeStatus::kSuccess;
    ctx_->refusal = "the plan, a landing-site search and a landing " + e.describe();
    return NodeStatus::kFailure;
  }
  MissionContext* ctx_;
};

}  // namespace

void register_energy_nodes(bt::Factory& f, MissionContext* ctx) {
  f.register_node_type<CheckMissionEnergy>("CheckMissionEnergy", ctx);
}

}  // namespace msh::autonomy::nodes
