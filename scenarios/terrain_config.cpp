#include "scenarios/terrain_config.hpp"

#include "scenarios/yaml_checker.hpp"

namespace msh::scenarios {

terrain::GeneratorParams parse_generator_params(const YamlChecker& yc, const YAML::Node& n,
                                                double resolution_m) {
  yc.require_map(n, "terrain.generate",
                 {"size_m",
                  "size_x",
                  "size_y",
                  "center",
                  "base_elevation",
                  "fbm_amplitude",
                  "fbm_wavelength",
                  "fbm_octaves",
                  "fbm_roughness",
                  "slope_deg",
                  "slope_azimuth_deg",
                  "dune_amplitude",
                  "dune_wavelength",
                  "dune_azimuth_deg",
                  "crater_density",
                  "crater_sfd_slope",
                  "crater_min_diameter",
                  "crater_max_diameter",
                  "crater_depth_ratio",
                  "crater_rim_ratio",
                  "crater_degradation",
                  "crater_ejecta_extent",
                  "rock_abundance",
                  "rock_min_diameter",
                  "rock_max_diameter",
                  "rock_height_ratio"});
  terrain::GeneratorParams p;
  p.resolution = resolution_m;
  const double size = yc.number_in(n, "size_m", p.size_x, 4.0, 20000.0);
  p.size_x = yc.number_in(n, "size_x", size, 4.0, 20000.0);
  p.size_y = yc.number_in(n, "size_y", size, 4.0, 20000.0);
  if (const YAML::Node c = n["center"]) {
    if (!c.IsSequence() || c.size() != 2) yc.fail(c, "center: expected [x, y]");
    p.center = {yc.as<double>(c[0], "center"), yc.as<double>(c[1], "center")};
  }
  p.base_elevation = yc.number_in(n, "base_elevation", p.base_elevation, -1e4, 1e4);
  p.fbm_amplitude = yc.number_in(n, "fbm_amplitude", p.fbm_amplitude, 0.0, 1000.0);
  p.fbm_wavelength = yc.number_in(n, "fbm_wavelength", p.fbm_wavelength, 0.1, 1e5);
  p.fbm_octaves = static_cast<int>(yc.number_in(n, "fbm_octaves", p.fbm_octaves, 0, 16));
  p.fbm_roughness = yc.number_in(n, "fbm_roughness", p.fbm_roughness, 0.0, 1.0);
  p.slope_deg = yc.number_in(n, "slope_deg", p.slope_deg, 0.0, 60.0);
  p.slope_azimuth_deg = yc.number_in(n, "slope_azimuth_deg", p.slope_azimuth_deg, -360, 360);
  p.dune_amplitude = yc.number_in(n, "dune_amplitude", p.dune_amplitude, 0.0, 100.0);
  p.dune_wavelength = yc.number_in(n, "dune_wavelength", p.dune_wavelength, 0.1, 1e4);
  p.dune_azimuth_deg = yc.number_in(n, "dune_azimuth_deg", p.dune_azimuth_deg, -360, 360);
  p.crater_density = yc.number_in(n, "crater_density", p.crater_density, 0.0, 1e6);
  p.crater_sfd_slope = yc.number_in(n, "crater_sfd_slope", p.crater_sfd_slope, 0.1, 10.0);
  p.crater_min_diameter = yc.number_in(n, "crater_min_diameter", p.crater_min_diameter, 0.1, 1e4);
  p.crater_max_diameter = yc.number_in(n, "crater_max_diameter", p.crater_max_diameter, 0.1, 1e4);
  p.crater_depth_ratio = yc.number_in(n, "crater_depth_ratio", p.crater_depth_ratio, 0.0, 1.0);
  p.crater_rim_ratio = yc.number_in(n, "crater_rim_ratio", p.crater_rim_ratio, 0.0, 1.0);
  p.crater_degradation = yc.number_in(n, "crater_degradation", p.crater_degradation, 0.0, 1.0);
  p.crater_ejecta_extent =
      yc.number_in(n, "crater_ejecta_extent", p.crater_ejecta_extent, 1.0, 10.0);
  p.rock_abundance = yc.number_in(n, "rock_abundance", p.rock_abundance, 0.0, 0.5);
  p.rock_min_diameter = yc.number_in(n, "rock_min_diameter", p.rock_min_diameter, 0.01, 100.0);
  p.rock_max_diameter = yc.number_in(n, "rock_max_diameter", p.rock_max_diameter, 0.01, 100.0);
  p.rock_height_ratio = yc.number_in(n, "rock_height_ratio", p.rock_height_ratio, 0.0, 2.0);
  if (p.crater_max_diameter < p.crater_min_diameter) {
    yc.fail(n, "crater_max_diameter must be >= crater_min_diameter");
  }
  if (p.rock_max_diameter < p.rock_min_diameter) {
    yc.fail(n, "rock_max_diameter must be >= rock_min_diameter");
  }
  return p;
}

}  // namespace msh::scenarios
