// Whole-trial benchmark: one full trial of a shipped scenario (model built once, outside the
// timing, as a campaign does). Reports simulated seconds per wall second (real-time factor).
#include <benchmark/benchmark.h>

#include <string>

#include "scenarios/simulation.hpp"

namespace {

void trial(benchmark::State& state, const char* scenario) {
  const auto model = msh::scenarios::ScenarioModel::load(std::string(MSH_SOURCE_DIR) +
                                                         "/scenarios/data/" + scenario);
  double sim_s = 0.0;
  std::string outcome;
  for (auto _ : state) {
    msh::scenarios::TrialRequest req;
    req.seed = model->spec().seed;
    const auto r = msh::scenarios::run_trial(*model, req);
    sim_s += r.sim_time_s;
    outcome = msh::scenarios::outcome_name(r.outcome);
    if (!r.error.empty()) outcome += ": " + r.error;
  }
  state.counters["sim_s_per_trial"] = sim_s / static_cast<double>(state.iterations());
  // Simulated seconds per second of (CPU) time: the real-time factor on one core.
  state.counters["rtf"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.SetLabel(outcome);
}

BENCHMARK_CAPTURE(trial, default, "default.yaml")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(trial, arroyo, "arroyo.yaml")->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(trial, long_range, "long-range.yaml")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace
