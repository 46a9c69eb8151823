#pragma once
#include <cstdint>

#include <Eigen/Core>

#include "terrain/terrain.hpp"

namespace msh::terrain {

/// Parameters of the procedural Mars terrain (filled from the scenario YAML). Lengths in metres.
struct GeneratorParams {
  // Grid.
  double size_x = 256.0;                             // east-west extent [m]
  double size_y = 256.0;                             // north-south extent [m]
  double resolution = 0.25;                          // cell size [m]
  Eigen::Vector2d center = Eigen::Vector2d::Zero();  // world xy of the map centre [m]
  double base_elevation = 0.0;                       // [m]

  // Fractal base: fractional Brownian motion of value noise (Musgrave, in Ebert et al. 2003,
  // "Texturing and Modeling", ch. 16). Octave i has wavelength fbm_wavelength / 2^i and
  // amplitude fbm_amplitude * fbm_roughness^i (roughness = 2^-H for a Hurst exponent H).
  double fbm_amplitude = 1.5;    // amplitude of the first octave [m]
  double fbm_wavelength = 64.0;  // wavelength of the first octave [m]
  int fbm_octaves = 6;
  double fbm_roughness = 0.5;  // persistence, in (0, 1)

  // Regional slope (a plane) and dunes (sinusoidal ridges, crest-to-trough 2 * amplitude).
  double slope_deg = 0.0;          // [deg]
  double slope_azimuth_deg = 0.0;  // downhill direction, clockwise from north [deg]
  double dune_amplitude = 0.0;     // [m]; 0 disables dunes
  double dune_wavelength = 20.0;   // [m]
  double dune_azimuth_deg = 0.0;   // direction of the crest-normal, clockwise from north [deg]

  // Craters. Size-frequency distribution: cumulative power law N(>=D) = N0 (D / Dmin)^-b,
  // truncated to [Dmin, Dmax]; b ~ 2 for decametre-scale craters near equilibrium on Mars
  // (Hartmann 1984, Icarus 60, 56-74; Hartmann 2005, Icarus 174, 294-320).
  double crater_density = 400.0;      // N0: craters with D >= crater_min_diameter per km^2
  double crater_sfd_slope = 2.0;      // b (cumulative)
  double crater_min_diameter = 2.0;   // [m]
  double crater_max_diameter = 60.0;  // [m]
  // Fresh simple craters: depth d = 0.196 D^1.010, rim height h = 0.036 D^1.014 (Pike 1977,
  // "Size-dependence in the shape of fresh impact craters on the Moon", in Impact and
  // Explosion Cratering, 489-509): d/D ~ 0.2 and h/D ~ 0.036 at these sizes.
  double crater_depth_ratio = 0.196;
  double crater_rim_ratio = 0.036;
  // Each crater's depth and rim are scaled by a freshness uniform in [1 - degradation, 1].
  double crater_degradation = 0.6;
  // Ejecta thickness falls as (r / R)^-3 (McGetchin, Settle & Head 1973, EPSL 20, 226-236),
  // out to crater_ejecta_extent crater radii.
  double crater_ejecta_extent = 3.0;

  // Rocks. Cumulative fractional area covered by rocks of diameter >= D:
  // F_k(D) = k exp(-q(k) D), q(k) = 1.79 + 0.152 / k, D in metres (Golombek & Rapp 1997,
  // JGR 102(E2), 4117-4129). Rock height ~ 0.5 D (Golombek et al. 2003, JGR 108(E12), 8086).
  double rock_abundance = 0.05;     // k, total fractional area covered by rocks; 0 disables
  double rock_min_diameter = 0.25;  // [m]
  double rock_max_diameter = 2.5;   // [m]
  double rock_height_ratio = 0.5;
};

/// Golombek & Rapp (1997) cumulative fractional area of rocks with diameter >= d [m].
double rock_cumulative_area(double k, double d);

/// Procedural Mars terrain: fBm base + regional slope + dunes + craters + rocks. Pure function
/// of (params, seed): the same seed gives the same heights bit for bit.
class TerrainGenerator {
 public:
  /// Throws std::invalid_argument naming the offending parameter.
  explicit TerrainGenerator(const GeneratorParams& params);

  /// Generates the terrain for this seed (use engine::derive_seed(.., Stream::kTerrain)).
  [[nodiscard]] Terrain generate(std::uint64_t seed) const;

  [[nodiscard]] const GeneratorParams& params() const { return params_; }

  /// Expected number of craters over the map (the Poisson mean the generator draws from).
  [[nodiscard]] double expected_crater_count() const;
  /// Expected number of rocks over the map.
  [[nodiscard]] double expected_rock_count() const;

 private:
  GeneratorParams params_;
};

}  // namespace msh::terrain
