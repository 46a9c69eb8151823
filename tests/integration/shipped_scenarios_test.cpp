// Every shipped scenario flies, and the one over an imported DEM with nodata never lands on it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/rng.hpp"
#include "scenarios/simulation.hpp"

namespace msh::scenarios {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(MSH_SOURCE_DIR) / "scenarios" / "data";

bool safe_outcome(Outcome o) {
  return o == Outcome::kCompleted || o == Outcome::kLandedEarly || o == Outcome::kEmergencyLanded;
}

std::string describe(const TrialRecord& r) {
  std::string s = std::string(outcome_name(r.outcome)) + " in " + r.final_state + " at " +
                  std::to_string(r.sim_time_s) + " s, landing " + r.landing_verdict;
  if (!r.error.empty()) s += " (" + r.error + ")";
  for (const auto& e : r.events)
    s += "\n  event " + e.name + " in " + e.state + ": " + e.detail;
  return s;
}

// A scenario file names a mission (scenarios/data also holds the oracle's expected-fsm.yaml).
bool is_scenario(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("mission:", 0) == 0) return true;
  }
  return false;
}

std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(kData)) {
    if (e.is_regular_file() && e.path().extension() == ".yaml" && is_scenario(e.path()))
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedScenarios, EachFliesOneSafeTrial) {
  const std::vector<fs::path> all = shipped_scenarios();
  // The four shipped at the time of writing; a new one is flown without editing this test.
  ASSERT_GE(all.size(), 4U);
  for (const fs::path& p : all) {
    SCOPED_TRACE(p.filename().string());
    const auto model = ScenarioModel::load(p.string());
    TrialRequest req;
    req.seed = model->spec().seed;
    const TrialRecord r = run_trial(*model, req);
    EXPECT_TRUE(safe_outcome(r.outcome)) << describe(r);
    EXPECT_EQ(r.incorrect_transitions, 0) << describe(r);
  }
}

// The DEM's nodata is unknown ground: no trial lands where the source had no data. The trials
// of a campaign at seed 5 (trial k's seed derive_seed(5, k, 0)): wind and sensor noise put the
// search and its sites in different places. Without the prior map's keep-out, 8 of 40 such
// trials touch down in the nodata hole east of home, 4 of these first 12 (trials 1, 4, 7, 11).
TEST(DemNodata, NeverLandsOnNodata) {
  const auto model = ScenarioModel::load((kData / "dem-nodata.yaml").string());
  const auto terrain = model->terrain();
  const terrain::Terrain& t = terrain->terrain;
  ASSERT_TRUE(t.has_unknown());
  const double unknown =
      static_cast<double>(std::count(t.known.begin(), t.known.end(), std::uint8_t{0})) /
      static_cast<double>(t.known.size());
  EXPECT_GT(unknown, 0.4);  // the shipped DEM is about half nodata
  constexpr std::uint64_t kCampaignSeed = 5;
  constexpr std::uint64_t kTrials = 12;
  for (std::uint64_t k = 0; k < kTrials; ++k) {
    TrialRequest req;
    req.index = k;
    req.seed = engine::derive_seed(kCampaignSeed, k, 0);
    const TrialRecord r = run_trial(*model, req);
    SCOPED_TRACE("seed " + std::to_string(req.seed));
    EXPECT_TRUE(safe_outcome(r.outcome)) << describe(r);
    ASSERT_EQ(r.landing_verdict, "safe") << describe(r);
    ASSERT_TRUE(std::isfinite(r.landing_x) && std::isfinite(r.landing_y));
    const terrain::Heightmap& hm = t.heightmap;
    const int c = static_cast<int>(std::lround((r.landing_x - hm.origin().x()) / hm.resolution()));
    const int rr = static_cast<int>(std::lround((r.landing_y - hm.origin().y()) / hm.resolution()));
    ASSERT_TRUE(c >= 0 && rr >= 0 && c < hm.cols() && rr < hm.rows());
    EXPECT_TRUE(t.is_known(c, rr)) << "landed on nodata at " << r.landing_x << ", " << r.landing_y;
    const terrain::HazardAssessment a = terrain->hazard->assess(r.landing_x, r.landing_y);
    EXPECT_EQ(a.flags & terrain::kHazardUnknown, 0) << describe(r);
  }
}

}  // namespace
}  // namespace msh::scenarios
