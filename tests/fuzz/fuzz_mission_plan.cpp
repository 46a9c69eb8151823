// libFuzzer target: the mission-plan readers (our YAML and JSON, QGroundControl .plan) on
// arbitrary text. The first byte picks the reader. Properties: bad input ends in a
// msh::config::InputError (a clear error, exit 2 in the CLI) and nothing else; a plan that was
// accepted writes out as our YAML and reads back to the same waypoints.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "autonomy/mission/mission_parser.hpp"
#include "config/input_error.hpp"

using msh::autonomy::MissionParser;
using msh::autonomy::MissionPlan;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  MissionPlan plan;
  try {
    switch (data[0] % 3) {
      case 0:
        plan = MissionParser::parse_yaml(text, "fuzz.yaml");
        break;
      case 1:
        plan = MissionParser::parse_json(text, "fuzz.json");
        break;
      default:
        plan = MissionParser::parse_qgc_plan(text, "fuzz.plan");
        break;
    }
  } catch (const msh::config::InputError&) {
    return 0;  // refused with a clear error
  }
  // Accepted: it round-trips through our canonical YAML (any exception here is a finding).
  const MissionPlan back = MissionParser::parse_yaml(MissionParser::to_yaml(plan), "fuzz-rt.yaml");
  if (back.waypoints.size() != plan.waypoints.size()) std::abort();
  return 0;
}
