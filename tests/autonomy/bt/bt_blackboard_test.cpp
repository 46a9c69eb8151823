// Blackboard typing, scoping (subtree remap, _autoremap, {@key}), GlobalBlackboard, ports.
#include <gtest/gtest.h>

#include <Eigen/Core>

#include "autonomy/blackboard.hpp"
#include "autonomy/bt/factory.hpp"
#include "bt_test_helpers.hpp"

namespace msh::autonomy::bt {
namespace {

using testing::ProbeFactory;

TEST(BtBlackboard, TypedEntriesAndMismatch) {
  auto bb = Blackboard::create();
  bb->set("flag", true);
  bb->set("count", 3);
  bb->set("speed", 2.5);
  bb->set<std::string>("mode", "offboard");
  bb->set("p", Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(bb->get<bool>("flag"), true);
  EXPECT_EQ(bb->get<int>("count"), 3);
  EXPECT_DOUBLE_EQ(*bb->get<double>("speed"), 2.5);
  EXPECT_EQ(bb->get<std::string>("mode"), "offboard");
  EXPECT_EQ(*bb->get_ptr<Eigen::Vector3d>("p"), Eigen::Vector3d(1, 2, 3));
  EXPECT_FALSE(bb->get<int>("missing").has_value());
  EXPECT_THROW(bb->set("count", 1.0), BlackboardError);
  EXPECT_THROW((void)bb->get<double>("count"), BlackboardError);
  bb->set<std::string>("text_number", "42");
  EXPECT_EQ(bb->get<int>("text_number"), 42);  // string entries parse on read
  EXPECT_EQ(bb->keys().front(), "count");
}

TEST(BtBlackboard, RemapAutoremapAndRoot) {
  auto root = Blackboard::create();
  auto mid = Blackboard::create(root);
  auto leaf = Blackboard::create(mid);
  root->set("g", 1);
  mid->set("m", 2);
  leaf->add_remap("inner", "m");
  EXPECT_EQ(leaf->get<int>("inner"), 2);
  EXPECT_FALSE(leaf->get<int>("m").has_value());  // no autoremap: private
  EXPECT_EQ(leaf->get<int>("@g"), 1);
  leaf->set_autoremap(true);
  EXPECT_EQ(leaf->get<int>("m"), 2);
  leaf->set("_private", 5);
  EXPECT_FALSE(mid->get<int>("_private").has_value());  // '_' keys are never autoremapped
  leaf->set("new_key", 9);                              // created where the remap sends it
  EXPECT_EQ(mid->get<int>("new_key"), 9);
  EXPECT_EQ(root.get(), leaf->root());
}

TEST(BtPorts, LiteralsDefaultsAndReferences) {
  ProbeFactory pf;
  pf.factory.register_simple_action(
      "Probe",
      [](TreeNode& n) {
        const auto v = n.get_input<Eigen::Vector3d>("target");
        n.set_output("sum", v->sum() + n.get_input<double>("gain").value());
        n.set_output("flag", n.get_input<bool>("enabled").value());
        return NodeStatus::kSuccess;
      },
      {input_port<Eigen::Vector3d>("target", "goal"), input_port<double>("gain", 0.5, "gain"),
       input_port<bool>("enabled", true, "on"), output_port<double>("sum"),
       output_port<bool>("flag")});
  Tree t = pf.build(R"(<Probe target="1;2;3.5" sum="{s}" flag="{=}"/>)");
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_DOUBLE_EQ(*t.blackboard()->get<double>("s"), 7.0);
  EXPECT_EQ(t.blackboard()->get<bool>("flag"), true);  // {=}: same name as the port
  const PortBinding* gain = t.root()->port("gain");
  ASSERT_NE(gain, nullptr);
  EXPECT_TRUE(gain->from_default);
  EXPECT_EQ(gain->text, "0.500000");
  EXPECT_EQ(t.root()->port("target")->text, "1;2;3.5");
  EXPECT_EQ(t.root()->port("sum")->key, "s");
}

TEST(BtPorts, InputFromBlackboardSeesLaterWrites) {
  ProbeFactory pf;
  Tree t = pf.build(R"(<IsPositive value="{v}"/>)");
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);  // never written
  t.blackboard()->set("v", 3);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  t.blackboard()->set("v", -1);
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
}

TEST(BtPorts, EntriesArePreCreatedWithTheirType) {
  ProbeFactory pf;
  Tree t = pf.build(R"(<Sequence><SetInt out="{x}"/><IsPositive value="{x}"/></Sequence>)");
  const BlackboardEntry* e = t.blackboard()->find_entry("x");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->type_name, "int");
  EXPECT_FALSE(e->has_value);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(e->sequence, 1U);
}

constexpr const char* kSubtrees = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Writer" out="{result}"/>
      <SubTree ID="Reader" value="{result}"/>
      <SubTree ID="Reader" value="5" name="literal"/>
      <SubTree ID="Auto" _autoremap="true"/>
      <SubTree ID="Private"/>
      <SubTree ID="Global"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Writer"><SetInt value="11" out="{out}"/></BehaviorTree>
  <BehaviorTree ID="Reader"><IsPositive value="{value}"/></BehaviorTree>
  <BehaviorTree ID="Auto"><SetInt value="21" out="{shared}"/></BehaviorTree>
  <BehaviorTree ID="Private"><SetInt value="31" out="{hidden}"/></BehaviorTree>
  <BehaviorTree ID="Global"><SetInt value="{@altitude}" out="{@progress}"/></BehaviorTree>
</root>)";

TEST(BtBlackboard, SubtreeRemapLiteralAutoremapAndGlobal) {
  ProbeFactory pf;
  GlobalBlackboard global;
  global.set("altitude", 12);
  Tree t = pf.factory.create_tree_from_text(kSubtrees, global.scope());
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(t.blackboard()->get<int>("result"), 11);   // written through the remap
  EXPECT_EQ(t.blackboard()->get<int>("shared"), 21);   // _autoremap
  EXPECT_FALSE(t.blackboard()->find_entry("hidden"));  // private to its subtree
  EXPECT_EQ(global.get<int>("progress"), 12);          // {@key} is the global scope
  EXPECT_TRUE(global.has("progress"));
  EXPECT_FALSE(global.has("result"));
  // The literal given to the subtree's port was parsed into the port type.
  const TreeNode* lit = t.find("Main/Sequence/literal/IsPositive");
  ASSERT_NE(lit, nullptr);
  EXPECT_EQ(lit->port("value")->entry->type_name, "int");
  const SubTreeNode* sub = dynamic_cast<const SubTreeNode*>(t.find("literal"));
  ASSERT_NE(sub, nullptr);
  EXPECT_EQ(sub->subtree_id(), "Reader");
}

TEST(BtBlackboard, GlobalSharedAcrossTrees) {
  ProbeFactory pf;
  GlobalBlackboard global;
  Tree a = pf.build(R"(<SetInt value="4" out="{@sites}"/>)", global.scope());
  Tree b = pf.build(R"(<IsPositive value="{@sites}"/>)", global.scope());
  EXPECT_EQ(b.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(a.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(b.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(*global.get_ptr<int>("sites"), 4);
  EXPECT_EQ(global.keys(), std::vector<std::string>{"sites"});
}

}  // namespace
}  // namespace msh::autonomy::bt
