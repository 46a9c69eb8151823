// `msh run SCENARIO [--seed N] [--out DIR]`: one trial, with its time series.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "montecarlo/campaign_writer.hpp"
#include "msh/commands.hpp"
#include "reports/csv.hpp"
#include "scenarios/simulation.hpp"

namespace msh::app {

void prepare_out_dir(const std::string& option, const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw BadInput(option + " '" + dir.string() + "': cannot create the directory" +
                   (ec ? ": " + ec.message() : std::string()));
  }
}

void write_trial_outputs(const std::filesystem::path& dir, const engine::Trace& trace,
                         const scenarios::TrialRecord& r) {
  std::filesystem::create_directories(dir);
  std::ofstream tf(dir / "trace.csv");
  trace.write_csv(tf);
  std::vector<std::vector<reports::CsvCell>> rows;
  for (const auto& s : r.series) {
    rows.push_back(
        {s.time_s, s.x, s.y, s.z, s.est_x, s.est_y, s.est_z, s.agl, s.soc, s.voltage, s.state});
  }
  reports::CsvWriter::write_atomic(dir / "series.csv", montecarlo::kSeriesHeader, rows);
  rows.clear();
  for (const auto& e : r.events)
    rows.push_back({e.time_s, e.source, e.name, e.state, e.detail});
  reports::CsvWriter::write_atomic(dir / "events.csv",
                                   {"time_s", "source", "name", "state", "detail"}, rows);
  spdlog::info("wrote {}/trace.csv, series.csv, events.csv", dir.string());
}

}  // namespace msh::app

namespace {

namespace fs = std::filesystem;

struct RunArgs {
  std::string scenario;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out;
};

std::function<int()> setup(CLI::App& sub) {
  auto a = std::make_shared<RunArgs>();
  sub.add_option("scenario", a->scenario, "scenario YAML")->required()->check(CLI::ExistingFile);
  sub.add_option("--seed", a->seed, "trial seed (default: the scenario's seed)")
      ->each([a](const std::string&) { a->seed_given = true; });
  sub.add_option("--out", a->out, "write trace.csv, series.csv, events.csv here");
  return [a] {
    if (!a->out.empty()) msh::app::prepare_out_dir("--out", a->out);
    const auto model = msh::scenarios::ScenarioModel::load(a->scenario);
    msh::scenarios::TrialRequest req;
    req.seed = a->seed_given ? a->seed : model->spec().seed;
    msh::engine::Trace trace(!a->out.empty());
    const auto t0 = std::chrono::steady_clock::now();  // measuring our speed only
    const msh::scenarios::TrialRecord r = msh::scenarios::run_trial(*model, req, &trace);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "scenario     %s\nseed         %llu\noutcome      %s\nfinal state  %s\n"
        "sim time     %.1f s\nwall time    %.3f s\nreal-time    %.0fx\n"
        "transitions  %d (%d incorrect)\nlanding      %s\ndigest       %s\n",
        model->spec().name.c_str(), static_cast<unsigned long long>(req.seed),
        msh::scenarios::outcome_name(r.outcome), r.final_state.c_str(), r.sim_time_s, wall,
        wall > 0 ? r.sim_time_s / wall : 0.0, r.transitions, r.incorrect_transitions,
        r.landing_verdict.c_str(), r.digest.c_str());
    if (!r.error.empty()) std::printf("error        %s\n", r.error.c_str());
    if (!a->out.empty()) msh::app::write_trial_outputs(a->out, trace, r);
    return msh::app::trial_exit_code(r);
  };
}

const msh::app::CommandRegistrar kRegistrar{{"run", "run one trial of a scenario", setup}};

}  // namespace
