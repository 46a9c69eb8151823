#include "scenarios/terrain_config.hpp"

#include <stdexcept>

#include "config/reader.hpp"

namespace msh::config {
/// `[x, y]`.
template <>
struct Codec<Eigen::Vector2d> {
  static void read(const Node& n, Eigen::Vector2d* out, const std::string& what) {
    read_numbers(n, out->data(), 2, what, "[x, y]");
  }
};
}  // namespace msh::config

namespace msh::scenarios {
namespace {

using config::Range;

// The generator's parameters, each with the range a scenario may give it.
template <class A>
void visit_generator(A& a, terrain::GeneratorParams& p) {
  a("size_x", &p.size_x, Range{4.0, 20000.0});
  a("size_y", &p.size_y, Range{4.0, 20000.0});
  a("center", &p.center);
  a("base_elevation", &p.base_elevation, Range{-1e4, 1e4});
  a("fbm_amplitude", &p.fbm_amplitude, Range{0.0, 1000.0});
  a("fbm_wavelength", &p.fbm_wavelength, Range{0.1, 1e5});
  a("fbm_octaves", &p.fbm_octaves, Range{0, 16});
  a("fbm_roughness", &p.fbm_roughness, Range{0.0, 1.0});
  a("slope_deg", &p.slope_deg, Range{0.0, 60.0});
  a("slope_azimuth_deg", &p.slope_azimuth_deg, Range{-360, 360});
  a("dune_amplitude", &p.dune_amplitude, Range{0.0, 100.0});
  a("dune_wavelength", &p.dune_wavelength, Range{0.1, 1e4});
  a("dune_azimuth_deg", &p.dune_azimuth_deg, Range{-360, 360});
  a("crater_density", &p.crater_density, Range{0.0, 1e6});
  a("crater_sfd_slope", &p.crater_sfd_slope, Range{0.1, 10.0});
  a("crater_min_diameter", &p.crater_min_diameter, Range{0.1, 1e4});
  a("crater_max_diameter", &p.crater_max_diameter, Range{0.1, 1e4});
  a("crater_depth_ratio", &p.crater_depth_ratio, Range{0.0, 1.0});
  a("crater_rim_ratio", &p.crater_rim_ratio, Range{0.0, 1.0});
  a("crater_degradation", &p.crater_degradation, Range{0.0, 1.0});
  a("crater_ejecta_extent", &p.crater_ejecta_extent, Range{1.0, 10.0});
  a("rock_abundance", &p.rock_abundance, Range{0.0, 0.5});
  a("rock_min_diameter", &p.rock_min_diameter, Range{0.01, 100.0});
  a("rock_max_diameter", &p.rock_max_diameter, Range{0.01, 100.0});
  a("rock_height_ratio", &p.rock_height_ratio, Range{0.0, 2.0});
}

}  // namespace

terrain::GeneratorParams parse_generator_params(const config::Node& n, double resolution_m) {
  const std::string what = "terrain.generate";
  if (!n.is_map()) n.fail("generate: expected a map");
  terrain::GeneratorParams p;
  p.resolution = resolution_m;
  config::StructReader r(n, what);
  double size = p.size_x;
  r("size_m", &size, Range{4.0, 20000.0});
  p.size_x = size;
  p.size_y = size;
  visit_generator(r, p);
  r.finish();
  if (p.crater_max_diameter < p.crater_min_diameter) {
    n.fail("crater_max_diameter must be >= crater_min_diameter");
  }
  if (p.rock_max_diameter < p.rock_min_diameter) {
    n.fail("rock_max_diameter must be >= rock_min_diameter");
  }
  // The generator names a bad combination now, not in the first trial.
  try {
    const terrain::TerrainGenerator check(p);
    (void)check;
  } catch (const std::invalid_argument& e) {
    n.fail(what + ": " + e.what());
  }
  return p;
}

}  // namespace msh::scenarios
