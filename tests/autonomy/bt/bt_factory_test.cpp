// Factory features: Groot2 files, substitution hook, status observer, structure visiting,
// outcome analysis.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "autonomy/blackboard.hpp"
#include "autonomy/bt/factory.hpp"
#include "autonomy/bt/outcomes.hpp"
#include "bt_test_helpers.hpp"

namespace msh::autonomy::bt {
namespace {

using testing::ProbeFactory;

std::string data_path(const char* file) {
  return std::string(MSH_SOURCE_DIR) + "/tests/data/bt/" + file;
}

TEST(BtFactory, Groot2FileWithIncludeAndTreeNodesModelLoads) {
  ProbeFactory pf;
  Tree t = pf.factory.create_tree_from_file(data_path("groot2_land.xml"));
  EXPECT_EQ(t.id(), "Land");
  EXPECT_EQ(pf.factory.registered_behavior_trees(),
            (std::vector<std::string>{"EmergencyDescend", "Land"}));
  ASSERT_NE(t.find("BatteryOk"), nullptr);
  EXPECT_EQ(t.find("BatteryOk")->category(), NodeCategory::kCondition);
  EXPECT_EQ(t.find("GoToSite")->registration_id(), "Act");
  EXPECT_EQ(t.root()->name(), "land_root");
  EXPECT_EQ(t.find("RapidDescent")->path(),
            "Land/land_root/Fallback/EmergencyDescend/Sequence/RapidDescent");
  pf.probes["Descend"].start_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(pf.probes["RapidDescent"].starts, 1);
  EXPECT_EQ(t.blackboard()->get<int>("landed"), 3);  // autoremapped subtree wrote 1 first
  EXPECT_EQ(t.find("Descend")->config().line, 11);
}

TEST(BtFactory, StructureIsVisitable) {
  ProbeFactory pf;
  Tree t = pf.build(
      R"(<Sequence><Repeat num_cycles="2"><Act name="A"/></Repeat><IsPositive value="{v}"/></Sequence>)");
  std::vector<std::string> seen;
  t.visit([&](const TreeNode& n, int depth) {
    std::string line = std::string(static_cast<std::size_t>(depth), ' ') +
                       std::string(to_string(n.category())) + ":" + n.registration_id();
    for (const PortBinding& b : n.config().ports)
      line += " " + b.info.name + "=" + b.text;
    seen.push_back(line);
  });
  EXPECT_EQ(seen, (std::vector<std::string>{"Control:Sequence", " Decorator:Repeat num_cycles=2",
                                            "  Action:Act", " Condition:IsPositive value={v}"}));
  EXPECT_EQ(t.nodes().size(), 4U);
  EXPECT_EQ(t.nodes()[2]->uid(), 3);
  EXPECT_EQ(t.root()->children().size(), 2U);
}

TEST(BtFactory, SubstitutionByIdNameAndPath) {
  ProbeFactory pf;
  pf.factory.register_behavior_tree_from_text(
      R"(<root BTCPP_format="4" main_tree_to_execute="M"><BehaviorTree ID="M">
           <Sequence><IsPositive value="{v}"/><Act name="Arm"/><Act name="Takeoff"/></Sequence>
         </BehaviorTree></root>)");
  int double_ticks = 0;
  pf.factory.add_substitution_rule("IsPositive", "AlwaysSuccess");  // by registration ID
  pf.factory.add_substitution_rule("M/*/Takeoff", [&](const std::string& name,
                                                      const NodeConfig& c) {
    EXPECT_EQ(c.registration_id, "Act");
    return std::unique_ptr<TreeNode>(std::make_unique<SimpleActionNode>(name, c, [&](TreeNode&) {
      ++double_ticks;
      return NodeStatus::kSuccess;
    }));
  });
  pf.factory.add_substitution_rule("Arm", "AlwaysFailure");  // by name
  Tree t = pf.factory.create_main_tree();
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);  // v unset, but IsPositive was replaced
  EXPECT_EQ(pf.probes["Arm"].starts, 0);
  pf.factory.clear_substitution_rules();
  pf.factory.add_substitution_rule("Arm", "AlwaysSuccess");
  Tree u = pf.factory.create_main_tree();
  u.blackboard()->set("v", 1);
  EXPECT_EQ(u.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(pf.probes["Takeoff"].starts, 1);
  EXPECT_EQ(double_ticks, 0);
  pf.factory.add_substitution_rule("x", "NoSuchNode");
  pf.factory.clear_substitution_rules();
  pf.factory.add_substitution_rule("*Takeoff", "NoSuchNode");
  EXPECT_THROW((void)pf.factory.create_main_tree(), LoadError);
}

TEST(BtFactory, SubstitutedBuilderIsUsed) {
  ProbeFactory pf;
  int ticks = 0;
  pf.factory.add_substitution_rule("Act", [&](const std::string& name, const NodeConfig& c) {
    return std::unique_ptr<TreeNode>(std::make_unique<SimpleActionNode>(name, c, [&](TreeNode&) {
      ++ticks;
      return NodeStatus::kFailure;
    }));
  });
  Tree t = pf.build(R"(<Fallback><Act name="A"/><AlwaysSuccess/></Fallback>)");
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(ticks, 1);
  EXPECT_EQ(pf.probes["A"].starts, 0);
}

TEST(BtFactory, ObserverSeesEveryTransitionWithTimestamps) {
  ProbeFactory pf;
  Tree t = pf.build(R"(<Sequence><Act name="A"/><Cond name="B"/></Sequence>)");
  pf.probes["A"].start_result = NodeStatus::kRunning;
  std::vector<std::string> log;
  const int id = t.add_status_observer([&](const StatusChange& c) {
    log.push_back(std::to_string(c.uid) + " " + std::string(c.path) + " " +
                  std::string(to_string(c.previous)) + "->" + std::string(to_string(c.status)) +
                  " @" + std::to_string(c.stamp));
  });
  pf.clock_ns = 10;
  t.tick_once();
  pf.clock_ns = 20;
  pf.probes["A"].running_result = NodeStatus::kSuccess;
  t.tick_once();
  const std::string root = t.id() + "/Sequence";
  EXPECT_EQ(log, (std::vector<std::string>{
                     "1 " + root + " IDLE->RUNNING @10", "2 " + root + "/A IDLE->RUNNING @10",
                     "2 " + root + "/A RUNNING->SUCCESS @20", "3 " + root + "/B IDLE->SUCCESS @20",
                     "2 " + root + "/A SUCCESS->IDLE @20", "3 " + root + "/B SUCCESS->IDLE @20",
                     "1 " + root + " RUNNING->SUCCESS @20"}));
  t.remove_status_observer(id);
  t.tick_once();
  EXPECT_EQ(log.size(), 7U);
}

TEST(BtFactory, ObserverSeesSkip) {
  ProbeFactory pf;
  Tree t = pf.build(R"(<Sequence><Act name="A"/><Act name="B"/></Sequence>)");
  std::vector<std::string> log;
  t.add_status_observer([&](const StatusChange& c) {
    log.push_back(std::string(c.name) + ":" + std::string(to_string(c.status)));
  });
  t.find("A")->mark_skipped();
  t.tick_once();
  EXPECT_EQ(log[1], "A:SKIPPED");
  EXPECT_EQ(log[2], "B:SUCCESS");
}

TEST(BtFactory, RegistrationErrors) {
  Factory f;
  EXPECT_THROW(f.register_simple_action("Sequence", [](TreeNode&) { return NodeStatus::kSuccess; }),
               std::logic_error);
  EXPECT_THROW(f.register_simple_action("X", [](TreeNode&) { return NodeStatus::kSuccess; },
                                        {input_port<int>("a"), input_port<int>("a")}),
               std::logic_error);
  EXPECT_THROW(f.register_simple_action("Action", [](TreeNode&) { return NodeStatus::kSuccess; }),
               std::logic_error);
  const NodeManifest* m = f.manifest("Parallel");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->ports.size(), 2U);
  EXPECT_EQ(m->ports[0].name, "success_count");
  EXPECT_EQ(m->ports[0].default_text, "-1");
}

struct OutcomeCase {
  const char* xml;
  bool can_succeed;
  bool can_fail;
  bool forever;
  const char* forever_suffix;  // end of forever_path
};

class BtOutcomes : public ::testing::TestWithParam<OutcomeCase> {};

TEST_P(BtOutcomes, Analysis) {
  const OutcomeCase& c = GetParam();
  ProbeFactory pf;
  Tree t = pf.build(c.xml);
  const TreeOutcomes o = analyze_outcomes(t);
  EXPECT_EQ(o.can_succeed, c.can_succeed) << c.xml;
  EXPECT_EQ(o.can_fail, c.can_fail) << c.xml;
  EXPECT_EQ(o.can_run_forever, c.forever) << c.xml;
  const std::string suffix = c.forever_suffix;
  EXPECT_TRUE(
      o.forever_path.size() >= suffix.size() &&
      o.forever_path.compare(o.forever_path.size() - suffix.size(), suffix.size(), suffix) == 0)
      << o.forever_path;
}

INSTANTIATE_TEST_SUITE_P(
    Trees, BtOutcomes,
    ::testing::Values(
        OutcomeCase{"<Act/>", true, true, false, ""},
        OutcomeCase{"<AlwaysSuccess/>", true, false, false, ""},
        OutcomeCase{"<Sequence><Act/><AlwaysFailure/></Sequence>", false, true, false, ""},
        OutcomeCase{"<Fallback><AlwaysFailure/><Inverter><AlwaysFailure/></Inverter></Fallback>",
                    true, false, false, ""},
        OutcomeCase{"<ForceFailure><Act/></ForceFailure>", false, true, false, ""},
        OutcomeCase{
            "<Sequence><Cond/><Repeat num_cycles=\"-1\" name=\"Loop\"><Act/></Repeat></Sequence>",
            false, true, true, "/Loop"},
        OutcomeCase{"<Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat>", false, false, true,
                    "/Repeat"},
        OutcomeCase{
            "<Timeout msec=\"1000\"><Repeat num_cycles=\"-1\"><AlwaysSuccess/></Repeat></Timeout>",
            false, true, false, ""},
        OutcomeCase{
            "<RetryUntilSuccessful num_attempts=\"-1\"><AlwaysFailure/></RetryUntilSuccessful>",
            false, false, true, "/RetryUntilSuccessful"},
        OutcomeCase{"<RetryUntilSuccessful num_attempts=\"3\"><Act/></RetryUntilSuccessful>", true,
                    true, false, ""},
        OutcomeCase{
            "<Sequence><AlwaysFailure/><Repeat num_cycles=\"-1\"><Act/></Repeat></Sequence>", false,
            true, false, ""},
        OutcomeCase{"<Parallel success_count=\"1\"><Repeat "
                    "num_cycles=\"-1\"><Act/></Repeat><AlwaysSuccess/></Parallel>",
                    true, true, false, ""},
        OutcomeCase{"<Parallel><Repeat "
                    "num_cycles=\"-1\"><AlwaysSuccess/></Repeat><AlwaysSuccess/></Parallel>",
                    false, false, true, "/Parallel/Repeat"},
        OutcomeCase{"<IfThenElse><Act/><AlwaysSuccess/></IfThenElse>", true, true, false, ""},
        OutcomeCase{"<IfThenElse><AlwaysSuccess/><AlwaysSuccess/><AlwaysFailure/></IfThenElse>",
                    true, false, false, ""},
        OutcomeCase{"<WhileDoElse><Act/><KeepRunningUntilFailure><AlwaysSuccess/>"
                    "</KeepRunningUntilFailure><AlwaysFailure/></WhileDoElse>",
                    false, true, true, "/KeepRunningUntilFailure"},
        OutcomeCase{"<Sleep msec=\"5\"/>", true, false, false, ""},
        OutcomeCase{"<Parallel success_count=\"2\" "
                    "failure_count=\"2\"><Act/><Act/><AlwaysFailure/></Parallel>",
                    true, true, false, ""}));

}  // namespace
}  // namespace msh::autonomy::bt

namespace msh::autonomy::bt {
namespace {

TEST(BtOutcomesHints, LeafOutcomesChangeTheAnalysis) {
  testing::ProbeFactory pf;
  pf.factory.set_leaf_outcomes("Act", {true, false});
  Tree t = pf.build(R"(<Sequence><Act/><Act/></Sequence>)");
  const TreeOutcomes o = analyze_outcomes(t);
  EXPECT_TRUE(o.can_succeed);
  EXPECT_FALSE(o.can_fail);
  EXPECT_THROW(pf.factory.set_leaf_outcomes("Sequence", {}), std::logic_error);
  EXPECT_THROW(pf.factory.set_leaf_outcomes("Nope", {}), std::logic_error);
  const TreeOutcomes sub = analyze_outcomes(*t.root()->children()[0]);
  EXPECT_FALSE(sub.can_fail);
}

TEST(BtOutcomesHints, RunOnceCanSkip) {
  testing::ProbeFactory pf;
  Tree t = pf.build(R"(<RunOnce><Act/></RunOnce>)");
  EXPECT_TRUE(analyze_outcomes(t).can_skip);
}

TEST(BtFactoryTypes, GlobalEntryTypeConflictIsLoadErrorWithLine) {
  testing::ProbeFactory pf;
  GlobalBlackboard global;
  global.set("sites", 2.5);
  try {
    Tree t = pf.factory.create_tree_from_text(
        "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"M\">\n<IsPositive value=\"{@sites}\"/>\n"
        "</BehaviorTree>\n</root>",
        global.scope(), "typed.xml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()),
              "typed.xml:3: blackboard type mismatch: entry 'sites' has type double, but port "
              "'value' of 'IsPositive' is int");
  }
}

TEST(BtPortsPtr, GetInputPtrDoesNotCopy) {
  testing::ProbeFactory pf;
  const std::string* seen = nullptr;
  pf.factory.register_simple_action("Say",
                                    [&seen](TreeNode& n) {
                                      seen = n.get_input_ptr<std::string>("text");
                                      return NodeStatus::kSuccess;
                                    },
                                    {input_port<std::string>("text", "words")});
  Tree t = pf.build(R"(<Say text="a fairly long sentence beyond SSO"/>)");
  t.tick_once();
  ASSERT_NE(seen, nullptr);
  EXPECT_EQ(*seen, "a fairly long sentence beyond SSO");
  EXPECT_EQ(seen, t.root()->port("text")->literal.get_if<std::string>());
}

}  // namespace
}  // namespace msh::autonomy::bt

namespace msh::autonomy::bt {
namespace {

TEST(BtFactoryFiles, SameFileTwiceIsRegisteredOnce) {
  testing::ProbeFactory pf;
  const std::string dir = std::string(MSH_SOURCE_DIR) + "/tests/data/bt/";
  pf.factory.register_behavior_tree_from_file(dir + "groot2_land.xml");
  EXPECT_EQ(pf.factory.main_tree_id(), "Land");
  pf.factory.register_behavior_tree_from_file(dir + "groot2_included.xml");  // already included
  EXPECT_EQ(pf.factory.main_tree_id(), "EmergencyDescend");
  pf.factory.register_behavior_tree_from_file(dir + "../bt/groot2_land.xml");
  EXPECT_EQ(pf.factory.main_tree_id(), "Land");
  EXPECT_EQ(pf.factory.registered_behavior_trees().size(), 2U);
}

}  // namespace
}  // namespace msh::autonomy::bt
