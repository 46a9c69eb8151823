// Verifier on the seeded broken configurations in tests/data/fsm: each gives the right
// finding, naming the state/event, with a counter-example path; the good one is clean.
#include "autonomy/fsm/verifier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace msh::autonomy::fsm {
namespace {

const std::string kDir = std::string(MSH_SOURCE_DIR) + "/tests/data/fsm/";

// Stand-in for the BT analysis (the BT-engine-based one is tested in verify_bt_test.cpp):
// never.xml never ends, broken.xml does not load, anything else can succeed and fail.
TreeAnalysis stub_analyzer(const StateSpec& spec) {
  TreeAnalysis a;
  if (spec.tree_file.find("broken.xml") != std::string::npos) {
    a.error = spec.tree_file + ":4: unknown node ID 'NoSuchNode'";
    return a;
  }
  a.loaded = true;
  if (spec.tree_file.find("never.xml") != std::string::npos) {
    a.node = "Never/Sequence/Repeat";
    a.node_path = {"Never", "Sequence", "Repeat"};
    return a;
  }
  a.can_succeed = a.can_fail = true;
  return a;
}

VerifyReport run(const std::string& file) {
  return verify(TransitionTable::load_file(kDir + file), stub_analyzer);
}

std::vector<Finding> of_kind(const VerifyReport& r, FindingKind k) {
  std::vector<Finding> out;
  std::copy_if(r.findings.begin(), r.findings.end(), std::back_inserter(out),
               [k](const Finding& f) { return f.kind == k; });
  return out;
}

std::string all(const VerifyReport& r) {
  std::string s;
  for (const auto& f : r.findings)
    s += format(f) + "\n";
  return s;
}

TEST(Verifier, GoodConfigurationIsClean) {
  const VerifyReport r = run("good.yaml");
  EXPECT_TRUE(r.clean()) << all(r);
  EXPECT_TRUE(r.findings.empty()) << all(r);
}

TEST(Verifier, UnreachableState) {
  const VerifyReport r = run("unreachable.yaml");
  EXPECT_EQ(r.errors(), 1) << all(r);
  const auto f = of_kind(r, FindingKind::kUnreachableState);
  ASSERT_EQ(f.size(), 1U) << all(r);
  EXPECT_EQ(f[0].state, "Orphan");
  EXPECT_EQ(f[0].where.line, 7);
  EXPECT_NE(f[0].message.find("no transition leads to it"), std::string::npos);
}

TEST(Verifier, DeadEndWithPathAndTrap) {
  const VerifyReport r = run("dead_end.yaml");
  const auto f = of_kind(r, FindingKind::kNoPathToFinal);
  ASSERT_EQ(f.size(), 2U) << all(r);
  EXPECT_EQ(f[0].state, "Loiter");
  EXPECT_EQ(f[0].path, (std::vector<std::string>{"Start", "--Success-->", "Loiter"}));
  EXPECT_EQ(f[1].state, "Hover");
  EXPECT_EQ(f[1].path,
            (std::vector<std::string>{"Start", "--Success-->", "Loiter", "--Success-->", "Hover"}));
  EXPECT_NE(f[0].message.find("{Loiter, Hover}"), std::string::npos) << f[0].message;
  EXPECT_EQ(r.errors(), 2) << all(r);
}

TEST(Verifier, MissingOutcomeTransition) {
  const VerifyReport r = run("missing_outcome.yaml");
  EXPECT_EQ(r.errors(), 1) << all(r);
  const auto f = of_kind(r, FindingKind::kMissingOutcomeTransition);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].state, "Work");
  EXPECT_EQ(f[0].event, "Failure");
  EXPECT_EQ(f[0].path, (std::vector<std::string>{"Start", "--Success-->", "Work", "--Failure-->",
                                                 "(no transition)"}));
}

TEST(Verifier, NeverEndingTree) {
  const VerifyReport r = run("never_ending.yaml");
  EXPECT_EQ(r.errors(), 1) << all(r);
  const auto f = of_kind(r, FindingKind::kTreeNeverEnds);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].state, "Work");
  EXPECT_EQ(f[0].node, "Never/Sequence/Repeat");
  EXPECT_EQ(f[0].path, (std::vector<std::string>{"Start", "--Success-->", "Work", "[tree]", "Never",
                                                 "Sequence", "Repeat"}));
}

TEST(Verifier, TransitionOutOfFinalState) {
  const VerifyReport r = run("final_transition.yaml");
  const auto f = of_kind(r, FindingKind::kTransitionFromFinal);
  ASSERT_EQ(f.size(), 1U) << all(r);
  EXPECT_EQ(f[0].state, "End");
  EXPECT_EQ(f[0].event, "BatteryLow");
  EXPECT_EQ(f[0].where.line, 10);
  EXPECT_EQ(r.errors(), 1) << all(r);
}

TEST(Verifier, UnknownEvent) {
  const VerifyReport r = run("unknown_event.yaml");
  EXPECT_EQ(r.errors(), 1) << all(r);
  const auto f = of_kind(r, FindingKind::kUnknownEvent);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].event, "BateryLow");
  EXPECT_EQ(f[0].state, "Start");
  EXPECT_EQ(f[0].where.line, 7);
}

TEST(Verifier, MissingAndBrokenTrees) {
  const VerifyReport r = run("missing_tree.yaml");
  const auto missing = of_kind(r, FindingKind::kMissingTree);
  ASSERT_EQ(missing.size(), 2U) << all(r);
  EXPECT_EQ(missing[0].state, "Start");
  EXPECT_EQ(missing[1].state, "Mid");
  const auto broken = of_kind(r, FindingKind::kTreeLoadError);
  ASSERT_EQ(broken.size(), 1U) << all(r);
  EXPECT_EQ(broken[0].state, "Bad");
  EXPECT_NE(broken[0].message.find("NoSuchNode"), std::string::npos);
  EXPECT_EQ(r.errors(), 3) << all(r);
}

TEST(Verifier, NoFinalStateMeansEveryStateIsADeadEnd) {
  const TransitionTable t = TransitionTable::parse(
      "states:\n  A: {initial: true, transitions: {Success: A, Failure: A}}\n", "x.yaml", "");
  const VerifyReport r = verify(t, {});
  EXPECT_EQ(of_kind(r, FindingKind::kNoFinalState).size(), 1U);
  EXPECT_EQ(of_kind(r, FindingKind::kNoPathToFinal).size(), 1U);
}

TEST(Verifier, FormatShowsKindPlaceAndPath) {
  const VerifyReport r = run("missing_outcome.yaml");
  ASSERT_FALSE(r.findings.empty());
  const std::string s = format(r.findings[0]);
  EXPECT_NE(s.find("error[missing-outcome-transition]"), std::string::npos) << s;
  EXPECT_NE(s.find("missing_outcome.yaml:"), std::string::npos) << s;
  EXPECT_NE(s.find("path: Start --Success--> Work --Failure--> (no transition)"), std::string::npos)
      << s;
}

}  // namespace
}  // namespace msh::autonomy::fsm
