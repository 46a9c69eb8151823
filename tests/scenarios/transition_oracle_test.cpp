#include "scenarios/transition_oracle.hpp"

#include <gtest/gtest.h>

#include "config/input_error.hpp"

namespace msh::scenarios {
namespace {

// A small specification: A --Success--> B --Success--> C, BatteryLow leaves A for C,
// BatteryCritical leaves B for C, CheckFailed re-enters B. BatteryCritical outranks BatteryLow,
// which outranks the tree outcomes.
const ExpectedFsm& spec() {
  static const ExpectedFsm s = ExpectedFsm::parse(
      "states: [A, B, C]\ninitial: A\nfinal: [C]\n"
      "priorities: [BatteryCritical, BatteryLow, CheckFailed, Success]\n"
      "rules:\n"
      "  - {on: [Success], in: [A], to: B}\n"
      "  - {on: [Success, BatteryCritical], in: [B], to: C}\n"
      "  - {on: [BatteryLow], in: [A], to: C}\n"
      "  - {on: [CheckFailed], in: [B], to: reenter}\n",
      "test.yaml");
  return s;
}

constexpr std::int64_t kTick = 50000000;  // 20 Hz

TEST(TransitionOracle, AcceptsTransitionsTheSpecificationAllowsForReceivedEvents) {
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(100, "A", "Success");
  EXPECT_TRUE(o.on_transition(100, "A", "B", "Success"));
  o.on_event(kTick, "B", "BatteryLow");  // no rule in B: a self-transition, fine
  o.on_self_transition(kTick, "B", "BatteryLow");
  o.on_event(2 * kTick, "B", "BatteryCritical");
  EXPECT_TRUE(o.on_transition(3 * kTick, "B", "C", "BatteryCritical"));
  o.finish();
  EXPECT_EQ(o.transitions(), 2);
  EXPECT_EQ(o.incorrect(), 0) << (o.findings().empty() ? "" : o.findings()[0]);
}

TEST(TransitionOracle, FlagsAWrongTarget) {
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(0, "A", "BatteryLow");
  EXPECT_FALSE(o.on_transition(0, "A", "B", "BatteryLow"));
  EXPECT_EQ(o.incorrect(), 1);
  EXPECT_NE(o.findings().at(0).find("specification says A --BatteryLow--> C, took B"),
            std::string::npos);
}

TEST(TransitionOracle, FlagsATransitionWithoutItsEvent) {
  TransitionOracle o(spec(), 2 * kTick);
  EXPECT_FALSE(o.on_transition(0, "A", "B", "Success"));
  EXPECT_NE(o.findings().at(0).find("never received"), std::string::npos);
}

TEST(TransitionOracle, FlagsAnEventWithNoRuleThatStillMoved) {
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(0, "B", "BatteryLow");
  EXPECT_FALSE(o.on_transition(0, "B", "C", "BatteryLow"));
  EXPECT_NE(o.findings().at(0).find("no transition for 'BatteryLow' in B"), std::string::npos);
}

TEST(TransitionOracle, FlagsAMissedTransition) {
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(0, "A", "BatteryLow");
  o.on_event(5 * kTick, "A", "Success");  // 5 ticks later the FSM still has not left A
  EXPECT_EQ(o.incorrect(), 1);
  EXPECT_NE(o.findings().at(0).find("missed transition"), std::string::npos);
  TransitionOracle o2(spec(), 2 * kTick);
  o2.on_event(0, "A", "BatteryLow");
  o2.finish();
  EXPECT_EQ(o2.incorrect(), 1);
}

TEST(TransitionOracle, FlagsASelfTransitionWhereTheSpecificationLeaves) {
  // A wrong (missing) row in the FSM's table: it stays where the specification moves on.
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(kTick, "A", "BatteryLow");
  o.on_self_transition(kTick, "A", "BatteryLow");
  EXPECT_EQ(o.incorrect(), 1);
  EXPECT_NE(o.findings().at(0).find("says A --BatteryLow--> C"), std::string::npos);
  o.finish();
  EXPECT_EQ(o.incorrect(), 1);  // counted once, not again as missed
}

TEST(TransitionOracle, LowerPriorityEventOfTheSameInstantIsNotMissed) {
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(kTick, "A", "Success");
  o.on_event(kTick, "A", "BatteryLow");
  EXPECT_TRUE(o.on_transition(kTick, "A", "C", "BatteryLow"));
  o.finish();
  EXPECT_EQ(o.incorrect(), 0) << (o.findings().empty() ? "" : o.findings()[0]);
}

TEST(TransitionOracle, FlagsAPriorityInversion) {
  // Both arrive in the same step; the FSM let the tree outcome win over the urgent event.
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(kTick, "A", "BatteryLow");
  o.on_event(kTick, "A", "Success");
  EXPECT_FALSE(o.on_transition(kTick, "A", "B", "Success"));
  ASSERT_EQ(o.incorrect(), 1);
  EXPECT_NE(o.findings().at(0).find("priority: 'BatteryLow'"), std::string::npos);
}

TEST(TransitionOracle, EventsLeftInTheStepApplyInTheNewState) {
  // BatteryCritical and CheckFailed in B: C wins; CheckFailed is then a self-transition in C,
  // not a missed re-entry of B.
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(kTick, "B", "CheckFailed");
  o.on_event(kTick, "B", "BatteryCritical");
  EXPECT_TRUE(o.on_transition(kTick, "B", "C", "BatteryCritical"));
  o.finish();
  EXPECT_EQ(o.incorrect(), 0) << (o.findings().empty() ? "" : o.findings()[0]);
}

TEST(TransitionOracle, TwoReEntriesOnTwoEventsOfTheSameInstantAreBothCorrect) {
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(kTick, "B", "CheckFailed");
  o.on_event(kTick, "B", "CheckFailed");
  EXPECT_TRUE(o.on_transition(kTick, "B", "B", "CheckFailed"));
  EXPECT_TRUE(o.on_transition(kTick, "B", "B", "CheckFailed"));
  // A third re-entry has no event left behind it.
  EXPECT_FALSE(o.on_transition(kTick, "B", "B", "CheckFailed"));
  EXPECT_EQ(o.incorrect(), 1);
}

TEST(TransitionOracle, AStaleOutcomeTheFsmDroppedIsNotMissed) {
  TransitionOracle o(spec(), 2 * kTick);
  o.on_event(kTick, "A", "Success");
  o.on_dropped(kTick, "A", "Success");
  o.finish();
  EXPECT_EQ(o.incorrect(), 0);
}

TEST(ExpectedFsm, BadSpecificationsNameTheirPlace) {
  auto error_of = [](const char* text) {
    try {
      (void)ExpectedFsm::parse(text, "spec.yaml");
    } catch (const config::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const char* head = "states: [A, B]\ninitial: A\nfinal: [B]\npriorities: [X]\n";
  EXPECT_NE(error_of((std::string(head) + "rules:\n  - {on: [X], in: [Q], to: B}\n").c_str())
                .find("spec.yaml:6:"),
            std::string::npos);
  EXPECT_NE(error_of((std::string(head) + "rules:\n  - {on: [X], in: [A], to: B}\n"
                                          "  - {on: [X], in: [A], to: A}\n")
                         .c_str())
                .find("already has a rule"),
            std::string::npos);
  EXPECT_NE(error_of((std::string(head) + "rules: []\nextra: 1\n").c_str()).find("extra"),
            std::string::npos);
}

}  // namespace
}  // namespace msh::scenarios
