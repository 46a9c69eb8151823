// The verifier with the real BT analysis (bt::analyze_outcomes) and the shipped node types:
// the shipped configuration is clean, the seeded never-ending tree is caught with its node.
#include <gtest/gtest.h>

#include <string>

#include "autonomy/fsm/bt_analyzer.hpp"
#include "autonomy/fsm/verifier.hpp"
#include "autonomy/nodes/register_mission_nodes.hpp"

namespace msh::autonomy::fsm {
namespace {

VerifyReport verify_file(const std::string& path) {
  static nodes::MissionContext context;
  return verify(TransitionTable::load_file(path), make_bt_analyzer([](bt::Factory& f) {
                  nodes::register_mission_nodes(f, &context);
                }));
}

std::string all(const VerifyReport& r) {
  std::string s;
  for (const auto& f : r.findings)
    s += format(f) + "\n";
  return s;
}

TEST(VerifyWithBt, ShippedConfigurationIsClean) {
  const VerifyReport r = verify_file(std::string(MSH_SOURCE_DIR) + "/autonomy/data/autonomy.yaml");
  EXPECT_TRUE(r.findings.empty()) << all(r);
}

TEST(VerifyWithBt, NeverEndingTreeNamesTheRepeat) {
  const VerifyReport r =
      verify_file(std::string(MSH_SOURCE_DIR) + "/tests/data/fsm/never_ending.yaml");
  ASSERT_EQ(r.errors(), 1) << all(r);
  const Finding* f = nullptr;
  for (const auto& x : r.findings)
    if (x.kind == FindingKind::kTreeNeverEnds) f = &x;
  ASSERT_NE(f, nullptr) << all(r);
  EXPECT_EQ(f->state, "Work");
  EXPECT_NE(f->node.find("Repeat"), std::string::npos) << f->node;
  ASSERT_GE(f->path.size(), 4U);
  EXPECT_EQ(f->path[0], "Start");
  EXPECT_EQ(f->path[2], "Work");
  EXPECT_EQ(f->path[3], "[tree]");
}

TEST(VerifyWithBt, UnloadableTreeIsReportedWithItsError) {
  const VerifyReport r =
      verify_file(std::string(MSH_SOURCE_DIR) + "/tests/data/fsm/missing_tree.yaml");
  bool found = false;
  for (const auto& f : r.findings)
    if (f.kind == FindingKind::kTreeLoadError) {
      found = true;
      EXPECT_EQ(f.state, "Bad");
      EXPECT_NE(f.message.find("NoSuchNode"), std::string::npos) << f.message;
      EXPECT_NE(f.message.find("broken.xml:4"), std::string::npos) << f.message;
    }
  EXPECT_TRUE(found) << all(r);
}

}  // namespace
}  // namespace msh::autonomy::fsm
