#pragma once
#include "terrain/terrain_generator.hpp"

namespace msh::config {
class Node;
}

namespace msh::scenarios {

/// Reads a scenario's `terrain.generate` map into generator parameters (keys are the
/// GeneratorParams field names, `size_m` setting both sizes; sizes in metres, angles in
/// degrees) and checks them with the generator. Unknown keys and out-of-range values are
/// config::InputErrors at their place.
terrain::GeneratorParams parse_generator_params(const config::Node& node, double resolution_m);

}  // namespace msh::scenarios
