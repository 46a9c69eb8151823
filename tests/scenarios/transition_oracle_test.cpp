#include "scenarios/transition_oracle.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace msh::scenarios {
namespace {

namespace fs = std::filesystem;

// One file per test: ctest runs the tests of this binary as parallel processes.
std::string table_file() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p =
      fs::temp_directory_path() / ("msh_oracle_table_" + std::string(info->name()) + ".yaml");
  std::ofstream(p) << "states:\n"
                      "  A:\n    initial: true\n    tree: a.xml\n"
                      "    transitions: {Success: B, BatteryLow: C}\n"
                      "  B:\n    tree: b.xml\n    transitions: {Success: C, BatteryCritical: C}\n"
                      "  C:\n    final: true\n    tree: c.xml\n";
  return p.string();
}

constexpr std::int64_t kTick = 50000000;  // 20 Hz

TEST(TransitionOracle, AcceptsTransitionsTheTableAllowsForReceivedEvents) {
  TransitionOracle o(table_file(), 2 * kTick);
  o.on_event(100, "A", "Success");
  EXPECT_TRUE(o.on_transition(100, "A", "B", "Success"));
  o.on_event(kTick, "B", "BatteryLow");  // no entry in B: a self-transition, fine
  o.on_event(2 * kTick, "B", "BatteryCritical");
  EXPECT_TRUE(o.on_transition(3 * kTick, "B", "C", "BatteryCritical"));
  o.finish();
  EXPECT_EQ(o.transitions(), 2);
  EXPECT_EQ(o.incorrect(), 0) << (o.findings().empty() ? "" : o.findings()[0]);
}

TEST(TransitionOracle, FlagsAWrongTarget) {
  TransitionOracle o(table_file(), 2 * kTick);
  o.on_event(0, "A", "BatteryLow");
  EXPECT_FALSE(o.on_transition(0, "A", "B", "BatteryLow"));
  EXPECT_EQ(o.incorrect(), 1);
  EXPECT_NE(o.findings().at(0).find("table says A --BatteryLow--> C, took B"), std::string::npos);
}

TEST(TransitionOracle, FlagsATransitionWithoutItsEvent) {
  TransitionOracle o(table_file(), 2 * kTick);
  EXPECT_FALSE(o.on_transition(0, "A", "B", "Success"));
  EXPECT_NE(o.findings().at(0).find("never received"), std::string::npos);
}

TEST(TransitionOracle, FlagsAnEventWithNoEntryThatStillMoved) {
  TransitionOracle o(table_file(), 2 * kTick);
  o.on_event(0, "B", "BatteryLow");
  EXPECT_FALSE(o.on_transition(0, "B", "C", "BatteryLow"));
  EXPECT_NE(o.findings().at(0).find("no transition for 'BatteryLow' in B"), std::string::npos);
}

TEST(TransitionOracle, FlagsAMissedTransition) {
  TransitionOracle o(table_file(), 2 * kTick);
  o.on_event(0, "A", "BatteryLow");
  o.on_event(5 * kTick, "A", "Success");  // 5 ticks later the FSM still has not left A
  EXPECT_EQ(o.incorrect(), 1);
  EXPECT_NE(o.findings().at(0).find("missed transition"), std::string::npos);
  TransitionOracle o2(table_file(), 2 * kTick);
  o2.on_event(0, "A", "BatteryLow");
  o2.finish();
  EXPECT_EQ(o2.incorrect(), 1);
}

TEST(TransitionOracle, LowerPriorityEventOfTheSameInstantIsNotMissed) {
  TransitionOracle o(table_file(), 2 * kTick);
  o.on_event(kTick, "A", "Success");
  o.on_event(kTick, "A", "BatteryLow");
  EXPECT_TRUE(o.on_transition(kTick, "A", "C", "BatteryLow"));
  o.finish();
  EXPECT_EQ(o.incorrect(), 0);
}

TEST(TransitionOracle, TwoReEntriesOnTwoEventsOfTheSameInstantAreBothCorrect) {
  const std::filesystem::path p =
      std::filesystem::temp_directory_path() / "msh_oracle_reentry.yaml";
  std::ofstream(p) << "states:\n  L:\n    initial: true\n    tree: l.xml\n"
                      "    transitions: {CheckFailed: L, Success: T}\n"
                      "  T:\n    final: true\n    tree: t.xml\n";
  TransitionOracle o(p.string(), 2 * kTick);
  o.on_event(kTick, "L", "CheckFailed");
  o.on_event(kTick, "L", "CheckFailed");
  EXPECT_TRUE(o.on_transition(kTick, "L", "L", "CheckFailed"));
  EXPECT_TRUE(o.on_transition(kTick, "L", "L", "CheckFailed"));
  // A third re-entry has no event left behind it.
  EXPECT_FALSE(o.on_transition(kTick, "L", "L", "CheckFailed"));
  EXPECT_EQ(o.incorrect(), 1);
}

TEST(TransitionOracle, AStaleOutcomeTheFsmDroppedIsNotMissed) {
  TransitionOracle o(table_file(), 2 * kTick);
  o.on_event(kTick, "A", "Success");
  o.on_dropped(kTick, "A", "Success");
  o.finish();
  EXPECT_EQ(o.incorrect(), 0);
}

TEST(TransitionOracle, ShippedTableIsReadable) {
  TransitionOracle o(std::string(MSH_SOURCE_DIR) + "/autonomy/data/autonomy.yaml", kTick);
  EXPECT_EQ(o.expected("Mission", "BatteryCritical"), "EmergencyLand");
  EXPECT_EQ(o.expected("Mission", "Success"), "Land");
  EXPECT_TRUE(o.is_final("Terminate"));
  EXPECT_FALSE(o.is_final("Land"));
}

}  // namespace
}  // namespace msh::scenarios
