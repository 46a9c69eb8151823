// TransitionTable parsing: good tables, and bad ones each with the right file:line:col error.
#include "autonomy/fsm/transition_table.hpp"

#include <gtest/gtest.h>

#include <string>

#include "config/input_error.hpp"

namespace msh::autonomy::fsm {
namespace {

TransitionTable parse(const std::string& text) {
  return TransitionTable::parse(text, "t.yaml", "/cfg");
}

// Expects parse(text) to throw with a message starting "t.yaml:<line>:<col>: " and containing
// `what`.
void expect_error(const std::string& text, int line, int col, const std::string& what) {
  try {
    parse(text);
    FAIL() << "no error for:\n" << text;
  } catch (const config::InputError& e) {
    const std::string msg = e.what();
    const std::string where = "t.yaml:" + std::to_string(line) + ":" + std::to_string(col) + ": ";
    EXPECT_EQ(msg.rfind(where, 0), 0U) << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  }
}

constexpr const char* kGood = R"(parameters: p.yaml
events: [Custom]
priorities: [BatteryCritical, BatteryLow]
states:
  A:
    initial: true
    tree: trees/a.xml
    transitions: {Success: B, Custom: A, Bogus: B}
  B:
    final: true
)";

TEST(TransitionTable, ParsesStatesTransitionsAndPaths) {
  const TransitionTable t = parse(kGood);
  ASSERT_EQ(t.states().size(), 2U);
  EXPECT_EQ(t.initial(), t.state_id("A"));
  EXPECT_TRUE(t.states()[1].final);
  EXPECT_EQ(t.states()[0].tree_file, "/cfg/trees/a.xml");
  EXPECT_EQ(t.parameters_file(), "/cfg/p.yaml");
  EXPECT_EQ(t.next(t.state_id("A"), t.event_id("Success")), t.state_id("B"));
  EXPECT_EQ(t.next(t.state_id("A"), t.event_id("Custom")), t.state_id("A"));
  EXPECT_EQ(t.next(t.state_id("A"), t.event_id("Failure")), kNone);
  EXPECT_NE(t.event_id("Custom"), kNone);
  // Unknown events are kept for the verifier, with their place.
  ASSERT_EQ(t.unknown_events().size(), 1U);
  EXPECT_EQ(t.unknown_events()[0].name, "Bogus");
  EXPECT_EQ(t.unknown_events()[0].where.line, 8);
}

TEST(TransitionTable, PrioritiesRankListedFirstThenTheRest) {
  const TransitionTable t = parse(kGood);
  EXPECT_EQ(t.priority(t.event_id("BatteryCritical")), 0);
  EXPECT_EQ(t.priority(t.event_id("BatteryLow")), 1);
  EXPECT_EQ(t.priority(t.event_id("Success")), 2);
  EXPECT_EQ(t.priority(t.event_id("Custom")), 2);
}

TEST(TransitionTable, Errors) {
  expect_error("states: {A: {initial: true, colour: red}}\n", 1, 29, "unknown key 'colour'");
  expect_error("stats: {}\n", 1, 1, "unknown key 'stats'");
  expect_error("states:\n  A: {initial: true}\n  A: {}\n", 3, 3, "duplicate");
  expect_error("states:\n  A: {initial: yes please}\n", 2, 16, "true or false");
  expect_error("states:\n  A: {final: true}\n", 2, 3, "no state has 'initial: true'");
  expect_error("states:\n  A: {initial: true}\n  B: {initial: true}\n", 3, 3, "second initial");
  expect_error("states:\n  A: {initial: true, transitions: {Success: Nowhere}}\n", 2, 45,
               "unknown state 'Nowhere'");
  expect_error("states:\n  A: {initial: true, transitions: [Success]}\n", 2, 35, "mapping");
  expect_error("priorities: [BatteryLow, BatteryLow]\nstates: {A: {initial: true}}\n", 1, 26,
               "listed twice");
  expect_error("events: [BatteryLow]\nstates: {A: {initial: true}}\n", 1, 10, "already defined");
  expect_error("states: {A: {initial: true}\n", 2, 1, "");  // YAML syntax error
  expect_error("- a\n- b\n", 1, 1, "mapping");
}

TEST(TransitionTable, MissingFileIsAnError) {
  EXPECT_THROW(TransitionTable::load_file("/nonexistent/autonomy.yaml"), config::InputError);
}

}  // namespace
}  // namespace msh::autonomy::fsm
