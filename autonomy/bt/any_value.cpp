#include "autonomy/bt/any_value.hpp"

#include <cxxabi.h>

#include <cstdlib>

namespace msh::autonomy::bt {

std::string demangle(const std::type_info& info) {
  int status = 0;
  char* out = abi::__cxa_demangle(info.name(), nullptr, nullptr, &status);
  std::string name = (status == 0 && out != nullptr) ? std::string(out) : std::string(info.name());
  std::free(out);  // NOLINT(cppcoreguidelines-no-malloc): allocated by __cxa_demangle
  return name;
}

}  // namespace msh::autonomy::bt
