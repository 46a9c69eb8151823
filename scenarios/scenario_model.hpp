#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "autonomy/mission/mission_plan.hpp"
#include "autonomy/params.hpp"
#include "scenarios/expected_fsm.hpp"
#include "scenarios/scenario_spec.hpp"
#include "terrain/hazard_map.hpp"
#include "terrain/heightmap_ray_caster.hpp"
#include "terrain/terrain.hpp"
#include "terrain/terrain_generator.hpp"
#include "vehicle/vehicle_params.hpp"

namespace msh::vehicle {
class OdeTerrain;
}

namespace msh::scenarios {

/// Everything expensive about one terrain, built once and shared read-only by trials.
struct TerrainAssets {
  terrain::Terrain terrain;
  std::unique_ptr<terrain::HazardMap> hazard;           // ground truth for landings
  std::unique_ptr<terrain::HeightmapRayCaster> caster;  // sensors
  std::unique_ptr<vehicle::OdeTerrain> ode;             // contacts
  Eigen::Vector3d home_W = Eigen::Vector3d::Zero();     // takeoff point on the ground [m]
  TerrainAssets();
  TerrainAssets(TerrainAssets&&) noexcept;
  TerrainAssets& operator=(TerrainAssets&&) noexcept;
  TerrainAssets(const TerrainAssets&) = delete;
  TerrainAssets& operator=(const TerrainAssets&) = delete;
  ~TerrainAssets();
};

/// The read-only model of a scenario (MuJoCo's mjModel): validated spec, vehicle parameters,
/// mission plan, and terrain assets (per terrain seed, built on first use and cached so a
/// campaign that disperses the terrain seed over a few values builds each terrain once).
/// Thread-safe: trials on any thread share one model.
class ScenarioModel {
 public:
  /// Loads and validates everything the scenario names (terrain parameters, vehicle preset and
  /// overrides, mission plan, autonomy config); errors name the file and place.
  static std::shared_ptr<const ScenarioModel> load(const std::string& scenario_path);

  [[nodiscard]] const ScenarioSpec& spec() const { return spec_; }
  [[nodiscard]] const vehicle::VehicleParams& vehicle_params() const { return spec_.vehicle; }
  [[nodiscard]] const autonomy::MissionPlan& plan() const { return plan_; }
  [[nodiscard]] const terrain::HazardLimits& hazard_limits() const { return limits_; }
  /// The autonomy's parameters: declared defaults, the config's parameter file, then the
  /// scenario's `autonomy.params` overrides.
  [[nodiscard]] const autonomy::ParameterServer& parameters() const {
    return spec_.autonomy_parameters;
  }
  /// What the transition oracle judges against: `autonomy.expected`, or the shipped spec.
  [[nodiscard]] const ExpectedFsm& expected_fsm() const {
    return expected_ ? *expected_ : ExpectedFsm::shipped();
  }
  /// The scenario's terrain (seed = nullopt) or the generated terrain for a dispersed seed.
  [[nodiscard]] std::shared_ptr<const TerrainAssets> terrain(
      std::optional<std::uint64_t> seed = std::nullopt) const;

 private:
  ScenarioModel() = default;
  [[nodiscard]] TerrainAssets build_terrain(std::uint64_t seed) const;

  ScenarioSpec spec_;
  autonomy::MissionPlan plan_;
  terrain::HazardLimits limits_;
  std::optional<ExpectedFsm> expected_;
  std::uint64_t terrain_seed_ = 0;
  mutable std::mutex mu_;
  mutable std::map<std::uint64_t, std::shared_ptr<const TerrainAssets>> cache_;
};

}  // namespace msh::scenarios
