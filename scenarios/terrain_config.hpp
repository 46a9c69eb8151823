#pragma once
#include <yaml-cpp/yaml.h>

#include "terrain/hazard_map.hpp"
#include "terrain/terrain_generator.hpp"

namespace msh::scenarios {

class YamlChecker;

/// Reads a scenario's `terrain.generate` map into generator parameters (keys are the
/// GeneratorParams field names; sizes in metres, angles in degrees). Unknown keys are errors.
terrain::GeneratorParams parse_generator_params(const YamlChecker& yc, const YAML::Node& node,
                                                double resolution_m);

}  // namespace msh::scenarios
