#include "autonomy/bt/port_info.hpp"

namespace msh::autonomy::bt {

std::string_view to_string(PortDirection d) {
  switch (d) {
    case PortDirection::kInput:
      return "input";
    case PortDirection::kOutput:
      return "output";
    case PortDirection::kInOut:
      return "inout";
  }
  return "?";
}

}  // namespace msh::autonomy::bt
