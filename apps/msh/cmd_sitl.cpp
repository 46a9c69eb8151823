// `msh sitl SCENARIO --mavlink udp:127.0.0.1:PORT [--speed X] [--duration S] [--link-kill-at S]
//  [--link-kill-for S] [--fault SPEC ...] [--wait-for-peer] [--seed N] [--out FILE]
//  [--trace FILE] [--allow-remote]`: the scenario's vehicle as a PX4-like MAVLink endpoint for
// an external companion (msh-voxl2), until SIGINT/SIGTERM or --duration; prints the
// ground-truth verdict as one JSON line at the end.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hardware/mavlink/transport.hpp"
#include "msh/commands.hpp"
#include "scenarios/sitl_endpoint.hpp"

namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};  // set by SIGINT / SIGTERM (lock-free: async-signal-safe)

extern "C" void on_signal(int /*signal*/) {
  g_stop.store(true);
}

struct SitlArgs {
  std::string scenario;
  std::string mavlink = "udpin:127.0.0.1:14540";
  double speed = 1.0;
  double duration = 0.0;
  std::optional<double> link_kill_at;
  std::optional<double> link_kill_for;
  std::vector<std::string> faults;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::string trace;
  bool allow_remote = false;
  bool samples = false;
  bool wait_for_peer = false;
};

// Parses --fault COMPONENT:TYPE:MAGNITUDE:ONSET_S[:INDEX], e.g. "battery:off:3:25" (three
// series cells lost at 25 s); the components, types and magnitudes of a scenario's `faults:`.
msh::scenarios::FaultInjection parse_fault(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  for (std::string p; std::getline(ss, p, ':');)
    parts.push_back(p);
  const std::string where = "--fault '" + text + "': ";
  if (parts.size() != 4 && parts.size() != 5) {
    throw msh::app::BadInput(where + "expected COMPONENT:TYPE:MAGNITUDE:ONSET_S[:INDEX]");
  }
  const auto number = [&](const std::string& s, const char* what) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != s.size() || !std::isfinite(v)) {
      throw msh::app::BadInput(where + what + " '" + s + "' is not a number");
    }
    return v;
  };
  msh::scenarios::FaultInjection f;
  f.component = parts[0];
  f.type = parts[1];
  if (!msh::scenarios::fault_supported(f.component, f.type)) {
    throw msh::app::BadInput(where + "fault " + f.component + "." + f.type + " is not modelled");
  }
  f.magnitude = number(parts[2], "magnitude");
  f.onset_s = number(parts[3], "onset");
  if (f.onset_s < 0.0) throw msh::app::BadInput(where + "onset must be >= 0 s");
  if (parts.size() == 5) {
    const double i = number(parts[4], "index");
    if (i < 0 || i > 64 || i != std::floor(i)) {
      throw msh::app::BadInput(where + "index must be an integer in 0..64");
    }
    f.index = static_cast<int>(i);
  }
  return f;
}

void write_text(const fs::path& path, const std::string& text) {
  // Atomic: temp + rename, so a reader never sees a partial verdict.
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw msh::app::BadInput("--out/--trace '" + path.string() + "': cannot write");
    f << text;
    if (!f) throw std::runtime_error("'" + path.string() + "': write failed");
  }
  fs::rename(tmp, path);
}

void add_options(CLI::App& sub, SitlArgs* a) {
  sub.add_option("scenario", a->scenario, "scenario YAML")->required()->check(CLI::ExistingFile);
  sub.add_option("--mavlink", a->mavlink,
                 "listen here: udp:HOST:PORT or udpin:HOST:PORT (loopback unless --allow-remote)")
      ->capture_default_str();
  sub.add_flag("--allow-remote", a->allow_remote, "allow a non-loopback listen address");
  sub.add_option("--speed", a->speed,
                 "simulation time per wall-clock time (1 = real time; 0 = as fast as possible)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  sub.add_option("--duration", a->duration, "stop after S seconds of simulation time (0: never)")
      ->check(CLI::Range(0.0, 1e9));
  sub.add_option("--link-kill-at", a->link_kill_at,
                 "from S seconds of simulation time on, no MAVLink traffic in either direction")
      ->check(CLI::Range(0.0, 1e9));
  sub.add_option("--link-kill-for", a->link_kill_for,
                 "the killed link comes back after S seconds of simulation time (default: never)")
      ->check(CLI::Range(1e-3, 1e9));
  sub.add_option("--fault", a->faults,
                 "inject a fault besides the scenario's: COMPONENT:TYPE:MAGNITUDE:ONSET_S[:INDEX], "
                 "e.g. battery:off:3:25 (repeatable)");
  sub.add_option("--seed", a->seed, "vehicle RNG seed (default: the scenario's seed)");
  sub.add_option("--out", a->out, "also write the verdict JSON here");
  sub.add_option("--trace", a->trace, "write the trace (FC events, commands, touchdowns) as CSV");
  sub.add_flag("--samples", a->samples, "sample the vehicle state into the trace");
  sub.add_flag("--wait-for-peer", a->wait_for_peer,
               "start simulation time when the first MAVLink frame arrives (times count from "
               "the companion's start)");
}

int run(const SitlArgs& a) {
  msh::scenarios::SitlConfig cfg;
  cfg.mavlink_url = a.mavlink;
  cfg.allow_remote = a.allow_remote;
  cfg.link_kill_at_s = a.link_kill_at;
  cfg.link_kill_for_s = a.link_kill_for;
  for (const auto& f : a.faults)
    cfg.faults.push_back(parse_fault(f));
  cfg.seed = a.seed;
  cfg.record_samples = a.samples;
  try {
    msh::scenarios::check_sitl_url(cfg.mavlink_url, cfg.allow_remote);
  } catch (const std::invalid_argument& e) {
    throw msh::app::BadInput(e.what());
  }
  std::shared_ptr<const msh::scenarios::ScenarioModel> model;
  try {
    model = msh::scenarios::ScenarioModel::load(a.scenario);
  } catch (const std::exception& e) {
    throw msh::app::BadInput(e.what());
  }
  std::unique_ptr<msh::scenarios::SitlEndpoint> sitl;
  try {
    sitl = std::make_unique<msh::scenarios::SitlEndpoint>(model, cfg);
  } catch (const msh::mavlink::TransportError& e) {
    throw msh::app::BadInput(e.what());
  } catch (const std::invalid_argument& e) {
    throw msh::app::BadInput(e.what());
  }
  g_stop.store(false);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("msh sitl: %s listening on %s (port %u), speed %gx%s\n", model->spec().name.c_str(),
              sitl->describe().c_str(), static_cast<unsigned>(sitl->local_port()), a.speed,
              a.speed == 0.0 ? " (as fast as possible)" : "");
  std::fflush(stdout);
  if (a.wait_for_peer && sitl->wait_for_peer(g_stop)) {
    std::printf("msh sitl: peer heard, simulation time starts\n");
    std::fflush(stdout);
  }
  sitl->run(a.speed, a.duration, g_stop);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  const msh::scenarios::SitlVerdict v = sitl->finish();
  const std::string json = v.to_json();
  std::printf("%s\n", json.c_str());
  std::fflush(stdout);
  if (!a.out.empty()) write_text(a.out, json + "\n");
  if (!a.trace.empty()) {
    std::ostringstream csv;
    sitl->trace().write_csv(csv);
    write_text(a.trace, csv.str());
  }
  return static_cast<int>(msh::app::kExitOk);
}

std::function<int()> setup(CLI::App& sub) {
  auto a = std::make_shared<SitlArgs>();
  add_options(sub, a.get());
  return [a] { return run(*a); };
}

const msh::app::CommandRegistrar kRegistrar{
    {"sitl", "expose a simulated vehicle as a PX4-like MAVLink endpoint", setup}};

}  // namespace
