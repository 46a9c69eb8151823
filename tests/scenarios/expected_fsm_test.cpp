// The oracle's specification (scenarios/data/expected-fsm.yaml) against what the paper itself
// says (../shared/paper-semantics.yaml, vendored in tests/data/oracle/), and the shipped FSM table
// against the specification.
#include "scenarios/expected_fsm.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "autonomy/fsm/transition_table.hpp"

namespace msh::scenarios {
namespace {

namespace fs = std::filesystem;

const fs::path kSemantics = fs::path(MSH_SOURCE_DIR) / "tests/data/oracle/paper-semantics.yaml";

std::vector<std::string> as_list(const YAML::Node& n) {
  std::vector<std::string> out;
  if (n.IsScalar()) {
    out.push_back(n.as<std::string>());
  } else {
    for (const auto& e : n)
      out.push_back(e.as<std::string>());
  }
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ExpectedFsm, VendoredPaperSemanticsIsTheSharedOne) {
  const fs::path shared = fs::path(MSH_SOURCE_DIR) / "../shared/paper-semantics.yaml";
  if (!fs::exists(shared)) GTEST_SKIP() << shared << " is not beside this checkout";
  EXPECT_EQ(read(shared), read(kSemantics)) << "copy " << shared << " to " << kSemantics;
}

TEST(ExpectedFsm, AgreesWithEveryRuleThePaperStates) {
  const ExpectedFsm& spec = ExpectedFsm::shipped();
  // The file's `silent:` list has plain scalars with ": " inside (not valid YAML); its rules
  // come before it and are what is checked here.
  const std::string text = read(kSemantics);
  const YAML::Node paper = YAML::Load(text.substr(0, text.find("\nsilent:")));
  EXPECT_EQ(spec.states(), as_list(paper["states"]));
  for (const auto& f : as_list(paper["final"]))
    EXPECT_TRUE(spec.is_final(f)) << f;
  int checked = 0;
  for (const auto& rule : paper["rules"]) {
    const std::string id = rule["id"].as<std::string>();
    if (rule["from_to"]) {
      for (const auto& kv : rule["from_to"]) {
        EXPECT_EQ(spec.target(kv.first.as<std::string>(), rule["on"].as<std::string>()),
                  kv.second.as<std::string>())
            << id;
        ++checked;
      }
    }
    if (rule["in"] && rule["to"]) {
      for (const auto& ev : as_list(rule["on"])) {
        for (const auto& st : as_list(rule["in"])) {
          EXPECT_EQ(spec.target(st, ev), rule["to"].as<std::string>())
              << id << ": " << ev << " in " << st;
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 17);  // 7 chain links + 2 + 6 + 1 + 1
}

TEST(ExpectedFsm, EveryStateReachesTheFinalStateAndFinalStatesStay) {
  // Paper lines 111 and 160: from every state, a path to Terminate (here: the tree successes,
  // or failures); nothing leaves a final state.
  const ExpectedFsm& spec = ExpectedFsm::shipped();
  for (const auto& start : spec.states()) {
    for (const char* outcome : {"Success", "Failure"}) {
      std::string s = start;
      for (int i = 0; i < 16 && !spec.is_final(s); ++i) {
        const std::string next = spec.target(s, outcome);
        s = next.empty() ? spec.target(s, "Success") : next;
        ASSERT_FALSE(s.empty()) << start << " has no way on";
      }
      EXPECT_TRUE(spec.is_final(s)) << start << " on " << outcome;
    }
  }
  for (const char* ev : {"Success", "Failure", "BatteryCritical", "LinkLost"})
    EXPECT_EQ(spec.target("Terminate", ev), "");
}

TEST(ExpectedFsm, TheShippedTableAgreesWithTheSpecification) {
  // Static half of the oracle's check: every (state, event) of the FSM's own table and
  // priorities against the independent specification.
  const auto table = autonomy::fsm::TransitionTable::load_file(std::string(MSH_SOURCE_DIR) +
                                                               "/autonomy/data/autonomy.yaml");
  const ExpectedFsm& spec = ExpectedFsm::shipped();
  int compared = 0;
  for (const auto& st : table.states()) {
    const auto sid = table.state_id(st.name);
    for (std::size_t e = 0; e < table.events().size(); ++e) {
      const auto next = table.next(sid, static_cast<autonomy::fsm::EventId>(e));
      const std::string got =
          next == autonomy::fsm::kNone ? "" : table.states()[static_cast<std::size_t>(next)].name;
      EXPECT_EQ(got, spec.target(st.name, table.events()[e]))
          << st.name << " on " << table.events()[e];
      ++compared;
    }
  }
  EXPECT_GT(compared, 8 * 13 - 1);
  const auto& order = table.priority_order();
  for (std::size_t i = 1; i < order.size(); ++i) {
    const std::string& a = table.events()[static_cast<std::size_t>(order[i - 1])];
    const std::string& b = table.events()[static_cast<std::size_t>(order[i])];
    EXPECT_LT(spec.rank(a), spec.rank(b)) << a << " before " << b;
  }
}

}  // namespace
}  // namespace msh::scenarios
