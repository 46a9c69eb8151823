// Deliberately broken: autonomy code must not see simulator headers. The ctest
// build_rules.autonomy_cannot_include_engine passes only if this fails to compile.
#include "engine/sim_time.hpp"

int autonomy_include_violation() {
  return static_cast<int>(msh::engine::SimTime().ns());
}
