// libFuzzer target: the autonomy's own configuration readers on arbitrary YAML (the first byte
// picks which): parameter overrides (ParameterServer) and the FSM transition table. Property:
// bad input ends in a msh::config::InputError (a clear error naming file:line:col) and nothing
// else.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "autonomy/coordinator.hpp"
#include "autonomy/fsm/transition_table.hpp"
#include "autonomy/params.hpp"
#include "config/input_error.hpp"

using namespace msh::autonomy;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  static const ParameterServer defaults =
      Coordinator::default_parameters(MSH_SOURCE_DIR "/autonomy/data/autonomy.yaml");
  try {
    if (data[0] % 2 == 0) {
      ParameterServer params = defaults;
      params.load_yaml_string(text, "fuzz-params.yaml");
    } else {
      (void)fsm::TransitionTable::parse(text, "fuzz-fsm.yaml", MSH_SOURCE_DIR "/autonomy/data");
    }
  } catch (const msh::config::InputError&) {
    // refused with a clear error
  }
  return 0;
}
