#include "scenarios/scenario_spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "config/input_error.hpp"

namespace msh::scenarios {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  // One directory per test: ctest runs the cases in parallel processes.
  std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  for (char& c : name)
    c = (c == '/') ? '_' : c;
  const fs::path d = fs::temp_directory_path() / ("msh_scenario_spec_" + name);
  fs::create_directories(d);
  for (const char* f : {"plan.yaml", "dem.tif"})
    std::ofstream(d / f) << "x: 1\n";
  // The spec reads the vehicle preset and the autonomy configuration it names.
  fs::copy_file(fs::path(MSH_SOURCE_DIR) / "vehicle/data/msh_hexacopter.yaml", d / "v.yaml",
                fs::copy_options::overwrite_existing);
  std::ofstream(d / "autonomy.yaml") << "states: {Idle: {initial: true}}\n";
  return d;
}

const char* kGood =
    "name: good\n"
    "seed: 9\n"
    "terrain:\n  generate: {size_m: 100}\n  resolution_m: 0.5\n"
    "vehicle:\n  preset: v.yaml\n  overrides: {mass: 20}\n"
    "mission: plan.yaml\n"
    "autonomy:\n  config: autonomy.yaml\n  params: {autonomy.lsd.enabled: false}\n"
    "rates: {physics_hz: 500, autonomy_hz: 25}\n"
    "environment: {wind_mps: 3}\n"
    "battery: {initial_soc: 0.9}\n"
    "events:\n"
    "  - {event: BatteryLow, at_time_s: 100}\n"
    "  - {event: BatteryCritical, on_state: Mission, delay_s: 4}\n"
    "  - {event: StateEstimatorFailure, at_waypoint: 2}\n"
    "faults:\n  - {component: rotor, index: 3, type: degraded, onset_s: 50, magnitude: 0.4}\n"
    "limits: {max_sim_time_s: 900}\n";

TEST(ScenarioSpec, LoadsAllSections) {
  const fs::path d = scratch();
  std::ofstream(d / "good.yaml") << kGood;
  const ScenarioSpec s = load_scenario_spec((d / "good.yaml").string());
  EXPECT_EQ(s.name, "good");
  EXPECT_EQ(s.seed, 9U);
  ASSERT_TRUE(s.terrain_generate.has_value());
  EXPECT_DOUBLE_EQ(s.terrain_generate->size_x, 100.0);
  EXPECT_DOUBLE_EQ(s.vehicle.mass, 20.0);  // the preset with the override applied
  EXPECT_FALSE(s.autonomy_parameters.get<bool>("autonomy.lsd.enabled"));
  EXPECT_TRUE(s.dem_file.empty());
  EXPECT_EQ(s.vehicle_preset, fs::weakly_canonical(d / "v.yaml").string());
  EXPECT_EQ(s.rates.physics_hz, 500);
  EXPECT_EQ(s.rates.autonomy_hz, 25);
  EXPECT_EQ(s.rates.lrf_hz, 20);
  EXPECT_DOUBLE_EQ(s.wind_mps, 3.0);
  EXPECT_DOUBLE_EQ(s.initial_soc, 0.9);
  ASSERT_EQ(s.events.size(), 3U);
  EXPECT_EQ(s.events[1].trigger, EventInjection::Trigger::kOnState);
  EXPECT_EQ(s.events[1].state, "Mission");
  EXPECT_DOUBLE_EQ(s.events[1].delay_s, 4.0);
  EXPECT_EQ(s.events[2].trigger, EventInjection::Trigger::kAtWaypoint);
  EXPECT_EQ(s.events[2].waypoint, 2);
  ASSERT_EQ(s.faults.size(), 1U);
  EXPECT_EQ(s.faults[0].index, 3);
  EXPECT_DOUBLE_EQ(s.max_sim_time_s, 900.0);
}

struct Bad {
  std::string from;  // text in kGood to replace
  std::string to;
  std::string expected;
};

class BadScenario : public ::testing::TestWithParam<Bad> {};

TEST_P(BadScenario, GivesFileLineColumnAndReason) {
  const fs::path d = scratch();
  std::string text = kGood;
  const auto pos = text.find(GetParam().from);
  ASSERT_NE(pos, std::string::npos) << GetParam().from;
  text.replace(pos, GetParam().from.size(), GetParam().to);
  const fs::path f = d / "bad.yaml";
  std::ofstream(f) << text;
  try {
    load_scenario_spec(f.string());
    FAIL() << "no error for " << GetParam().to;
  } catch (const config::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(f.string() + ":", 0), 0U) << what;
    EXPECT_NE(what.find(GetParam().expected), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScenario,
    ::testing::Values(
        Bad{"seed: 9\n", "seed: 9\ncolour: red\n", ":3:1: scenario: unknown key 'colour'"},
        Bad{"seed: 9\n", "seed: nine\n", "seed: cannot read 'nine' as a non-negative integer"},
        Bad{"  generate: {size_m: 100}\n", "  generate: {size_m: 100}\n  dem: dem.tif\n",
            "either 'dem' or 'generate'"},
        Bad{"  generate: {size_m: 100}\n", "  dem: nowhere.tif\n", "dem: file"},
        Bad{"  preset: v.yaml\n", "  preset: missing.yaml\n", "preset: file"},
        Bad{"mission: plan.yaml\n", "", "missing required key 'mission'"},
        Bad{"physics_hz: 500", "physics_hz: 5", "physics_hz: 5 is outside"},
        Bad{"autonomy_hz: 25", "autonomy_hz: 25, bogus_hz: 3", "rates: unknown key 'bogus_hz'"},
        Bad{"{event: BatteryLow, at_time_s: 100}",
            "{event: BatteryLow, at_time_s: 100, at_waypoint: 1}",
            "exactly one of at_time_s, on_state, at_waypoint"},
        Bad{"{event: BatteryLow, at_time_s: 100}", "{at_time_s: 100}",
            "missing required key 'event'"},
        Bad{"component: rotor", "component: tail", "fault component 'tail'"},
        Bad{"initial_soc: 0.9", "initial_soc: 1.5", "initial_soc: 1.5 is outside"},
        Bad{"events:\n  - {event: BatteryLow, at_time_s: 100}\n"
            "  - {event: BatteryCritical, on_state: Mission, delay_s: 4}\n"
            "  - {event: StateEstimatorFailure, at_waypoint: 2}\n",
            "events: 3\n", ":16:9: events: expected a list"},
        Bad{"overrides: {mass: 20}", "overrides: {mas: 20}", ":8:15: unknown key 'mas'"},
        Bad{"size_m: 100}", "size_m: 100, fbm_octaves: 40}",
            ":4:40: terrain.generate.fbm_octaves: 40 is outside"},
        Bad{"{autonomy.lsd.enabled: false}", "{autonomy.lsd.enabled: no}",
            ":12:34: parameter 'autonomy.lsd.enabled': expected a bool, got a scalar 'no'"},
        Bad{"name: good\n", "name: [good\n", "bad.yaml:"}));

TEST(ScenarioSpec, MissingFileIsAClearError) {
  try {
    load_scenario_spec("/nonexistent/s.yaml");
    FAIL();
  } catch (const config::InputError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/s.yaml: no such file");
  }
}

}  // namespace
}  // namespace msh::scenarios
