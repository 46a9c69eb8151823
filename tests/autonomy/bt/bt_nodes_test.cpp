// Semantics of every built-in node, incl. halt and reactive re-evaluation, against
// BehaviorTree.CPP v4's behaviour.
#include <gtest/gtest.h>

#include "autonomy/bt/factory.hpp"
#include "bt_test_helpers.hpp"

namespace msh::autonomy::bt {
namespace {

using testing::ProbeFactory;
constexpr TimeNs kMs = 1'000'000;

class BtNodes : public ::testing::Test {
 protected:
  ProbeFactory pf;
  testing::Probe& p(const std::string& name) { return pf.probes[name]; }
};

TEST_F(BtNodes, SequenceResumesRunningChildAndRestartsAfterFailure) {
  Tree t = pf.build(R"(<Sequence><Act name="A"/><Act name="B"/></Sequence>)");
  p("B").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("A").starts, 1);  // not re-ticked while B runs
  EXPECT_EQ(p("B").runs, 1);
  p("B").running_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(t.root_status(), NodeStatus::kFailure);
  EXPECT_EQ(t.find("A")->status(), NodeStatus::kIdle);  // children reset on completion
  p("B").start_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 2);  // restarted from the first child
}

TEST_F(BtNodes, SequenceSkipsMarkedChildAndAllSkippedIsSkipped) {
  Tree t = pf.build(R"(<Sequence><Act name="A"/><Act name="B"/></Sequence>)");
  p("A").start_result = NodeStatus::kFailure;
  t.find("A")->mark_skipped();
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 0);
  EXPECT_EQ(p("B").starts, 1);
  EXPECT_FALSE(t.find("A")->skip_marked());  // one shot
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  t.find("A")->mark_skipped();
  t.find("B")->mark_skipped();
  EXPECT_EQ(t.tick_once(), NodeStatus::kSkipped);
  EXPECT_EQ(t.root_status(), NodeStatus::kIdle);  // a skipped node stays Idle
}

TEST_F(BtNodes, SkipMarkOnRunningNodeWaitsUntilIdle) {
  Tree t = pf.build(R"(<Sequence><Act name="A"/></Sequence>)");
  p("A").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  t.find("A")->mark_skipped();
  p("A").running_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);  // running node is not skipped
  EXPECT_EQ(p("A").runs, 1);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSkipped);  // the mark applies at the next start
  EXPECT_EQ(p("A").starts, 1);
}

TEST_F(BtNodes, SequenceWithMemoryResumesAtFailedChild) {
  Tree t = pf.build(R"(<SequenceWithMemory><Act name="A"/><Act name="B"/></SequenceWithMemory>)");
  p("B").script = {NodeStatus::kFailure};
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 1);  // not re-run after B failed
  EXPECT_EQ(p("B").starts, 2);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 2);  // a completed sequence starts over
}

TEST_F(BtNodes, ReactiveSequenceReTicksConditionAndHaltsRunningAction) {
  Tree t = pf.build(R"(<ReactiveSequence><Cond name="C"/><Act name="A"/></ReactiveSequence>)");
  p("A").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("C").starts, 2);  // re-evaluated every tick
  EXPECT_EQ(p("A").starts, 1);
  EXPECT_EQ(p("A").runs, 1);
  p("C").start_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(p("A").halts, 1);
  EXPECT_EQ(t.find("A")->status(), NodeStatus::kIdle);
}

TEST_F(BtNodes, ReactiveSequenceHaltsLaterRunningChildWhenEarlierStartsRunning) {
  Tree t = pf.build(R"(<ReactiveSequence><Act name="A"/><Act name="B"/></ReactiveSequence>)");
  p("B").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(t.find("B")->status(), NodeStatus::kRunning);
  p("A").start_result = NodeStatus::kRunning;  // A restarts (it was reset) and now runs
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("B").halts, 1);
  EXPECT_EQ(t.find("B")->status(), NodeStatus::kIdle);
}

TEST_F(BtNodes, FallbackStopsAtFirstSuccess) {
  Tree t = pf.build(R"(<Fallback><Act name="A"/><Act name="B"/><Act name="C"/></Fallback>)");
  p("A").start_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("B").starts, 1);
  EXPECT_EQ(p("C").starts, 0);
  p("B").start_result = NodeStatus::kFailure;
  p("C").start_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(p("C").starts, 1);
}

TEST_F(BtNodes, FallbackResumesRunningChild) {
  Tree t = pf.build(R"(<Fallback><Act name="A"/><Act name="B"/></Fallback>)");
  p("A").start_result = NodeStatus::kFailure;
  p("B").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  p("B").running_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 1);
}

TEST_F(BtNodes, ReactiveFallbackHaltsRunningChildWhenConditionSucceeds) {
  Tree t = pf.build(R"(<ReactiveFallback><Cond name="C"/><Act name="A"/></ReactiveFallback>)");
  p("C").start_result = NodeStatus::kFailure;
  p("A").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("C").starts, 2);
  p("C").start_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").halts, 1);
}

TEST_F(BtNodes, ParallelThresholds) {
  Tree t = pf.build(
      R"(<Parallel success_count="2" failure_count="2"><Act name="A"/><Act name="B"/><Act name="C"/></Parallel>)");
  p("A").start_result = NodeStatus::kRunning;
  p("B").start_result = NodeStatus::kFailure;
  p("C").start_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);  // 1 success, 1 failure so far
  EXPECT_EQ(p("B").starts, 1);
  EXPECT_EQ(p("C").starts, 1);
  p("A").running_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);  // finished children are not re-ticked
  EXPECT_EQ(p("B").starts, 1);
  EXPECT_EQ(p("C").starts, 1);
  // Failure threshold.
  p("A").start_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
}

TEST_F(BtNodes, ParallelDefaultsNeedAllSuccessesAndOneFailure) {
  Tree t = pf.build(R"(<Parallel><Act name="A"/><Act name="B"/></Parallel>)");
  p("A").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  p("A").running_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(t.find("A")->status(), NodeStatus::kIdle);
}

TEST_F(BtNodes, ParallelHaltsRunningChildrenWhenThresholdReached) {
  Tree t = pf.build(R"(<Parallel success_count="1"><Act name="A"/><Act name="B"/></Parallel>)");
  p("A").start_result = NodeStatus::kRunning;
  p("B").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  p("B").running_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").halts, 1);
}

TEST_F(BtNodes, InverterForceSuccessForceFailure) {
  Tree inv = pf.build(R"(<Inverter><Act name="A"/></Inverter>)");
  EXPECT_EQ(inv.tick_once(), NodeStatus::kFailure);
  p("A").start_result = NodeStatus::kFailure;
  EXPECT_EQ(inv.tick_once(), NodeStatus::kSuccess);
  p("A").start_result = NodeStatus::kRunning;
  EXPECT_EQ(inv.tick_once(), NodeStatus::kRunning);

  Tree fs = pf.build(R"(<ForceSuccess><Act name="B"/></ForceSuccess>)");
  p("B").start_result = NodeStatus::kFailure;
  EXPECT_EQ(fs.tick_once(), NodeStatus::kSuccess);
  Tree ff = pf.build(R"(<ForceFailure><Act name="C"/></ForceFailure>)");
  EXPECT_EQ(ff.tick_once(), NodeStatus::kFailure);
  p("C").start_result = NodeStatus::kRunning;
  EXPECT_EQ(ff.tick_once(), NodeStatus::kRunning);
}

TEST_F(BtNodes, RetryUntilSuccessfulRetriesWithinOneTick) {
  Tree t =
      pf.build(R"(<RetryUntilSuccessful num_attempts="3"><Act name="A"/></RetryUntilSuccessful>)");
  p("A").script = {NodeStatus::kFailure, NodeStatus::kFailure};
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 3);
  p("A").script = {NodeStatus::kFailure, NodeStatus::kFailure, NodeStatus::kFailure};
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(p("A").starts, 6);
}

TEST_F(BtNodes, RetryForeverYieldsBetweenAttempts) {
  Tree t =
      pf.build(R"(<RetryUntilSuccessful num_attempts="-1"><Act name="A"/></RetryUntilSuccessful>)");
  p("A").start_result = NodeStatus::kFailure;
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("A").starts, 5);
  p("A").start_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
}

TEST_F(BtNodes, RepeatRunsCyclesAndStopsOnFailure) {
  Tree t = pf.build(R"(<Repeat num_cycles="3"><Act name="A"/></Repeat>)");
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 3);
  p("A").script = {NodeStatus::kSuccess, NodeStatus::kFailure};
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(p("A").starts, 5);
  // A running child suspends the count.
  p("A").start_result = NodeStatus::kRunning;
  p("A").running_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);  // cycle 2 started
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 8);
}

TEST_F(BtNodes, TimeoutFailsAndHaltsChildOnScriptedClock) {
  Tree t = pf.build(R"(<Timeout msec="100"><Act name="A"/></Timeout>)");
  p("A").start_result = NodeStatus::kRunning;
  pf.clock_ns = 1000 * kMs;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  pf.clock_ns += 99 * kMs;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("A").halts, 0);
  pf.clock_ns += 1 * kMs;
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(p("A").halts, 1);
  EXPECT_EQ(p("A").runs, 1);  // not ticked after the deadline
  // Restarts with a fresh deadline; a child finishing in time passes its result.
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  pf.clock_ns += 50 * kMs;
  p("A").running_result = NodeStatus::kSuccess;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
}

TEST_F(BtNodes, DelayWaitsOnScriptedClock) {
  Tree t = pf.build(R"(<Delay delay_msec="200"><Act name="A"/></Delay>)");
  pf.clock_ns = 5 * kMs;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  pf.clock_ns += 199 * kMs;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("A").starts, 0);
  pf.clock_ns += 1 * kMs;
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 1);
  // The delay starts again for the next run.
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("A").starts, 1);
}

TEST_F(BtNodes, DelayHaltedRestartsTheWait) {
  Tree t = pf.build(R"(<Delay delay_msec="10"><Act name="A"/></Delay>)");
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  pf.clock_ns += 20 * kMs;
  t.halt();
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(p("A").starts, 0);
}

TEST_F(BtNodes, TimeoutWithoutClockIsRuntimeError) {
  Factory f;
  f.register_behavior_tree_from_text(
      R"(<root BTCPP_format="4"><BehaviorTree ID="T"><Timeout msec="5"><AlwaysSuccess/></Timeout></BehaviorTree></root>)");
  Tree t = f.create_main_tree();
  EXPECT_THROW(t.tick_once(), RuntimeError);
}

TEST_F(BtNodes, RunOnceThenSkipOrRepeatResult) {
  Tree t = pf.build(R"(<Sequence><RunOnce><Act name="A"/></RunOnce><Act name="B"/></Sequence>)");
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(p("A").starts, 1);
  EXPECT_EQ(p("B").starts, 2);
  Tree u = pf.build(R"(<RunOnce then_skip="false"><Act name="C"/></RunOnce>)");
  p("C").start_result = NodeStatus::kFailure;
  EXPECT_EQ(u.tick_once(), NodeStatus::kFailure);
  p("C").start_result = NodeStatus::kSuccess;
  EXPECT_EQ(u.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(p("C").starts, 1);
}

TEST_F(BtNodes, AlwaysSuccessAlwaysFailure) {
  Tree a = pf.build(R"(<AlwaysSuccess/>)");
  EXPECT_EQ(a.tick_once(), NodeStatus::kSuccess);
  Tree b = pf.build(R"(<Sequence><AlwaysSuccess/><AlwaysFailure/></Sequence>)");
  EXPECT_EQ(b.tick_once(), NodeStatus::kFailure);
}

TEST_F(BtNodes, TreeHaltHaltsRunningDescendants) {
  Tree t = pf.build(
      R"(<Parallel success_count="2"><Sequence><Act name="A"/></Sequence><Inverter><Act name="B"/></Inverter></Parallel>)");
  p("A").start_result = NodeStatus::kRunning;
  p("B").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  t.halt();
  EXPECT_EQ(p("A").halts, 1);
  EXPECT_EQ(p("B").halts, 1);
  for (const TreeNode* n : t.nodes())
    EXPECT_EQ(n->status(), NodeStatus::kIdle) << n->path();
}

TEST_F(BtNodes, SyncActionReturningRunningIsRuntimeError) {
  pf.factory.register_simple_action("Bad", [](TreeNode&) { return NodeStatus::kRunning; });
  Tree t = pf.build(R"(<Bad/>)");
  EXPECT_THROW(t.tick_once(), RuntimeError);
}

TEST_F(BtNodes, TickWhileRunningStopsAtMaxTicks) {
  Tree t = pf.build(R"(<Act name="A"/>)");
  p("A").start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_while_running(4), NodeStatus::kRunning);
  EXPECT_EQ(p("A").runs, 3);
}

}  // namespace
}  // namespace msh::autonomy::bt

namespace msh::autonomy::bt {
namespace {

TEST(BtNodesSkip, TimeoutWithSkippedChildRestartsItsDeadline) {
  testing::ProbeFactory pf;
  Tree t = pf.build(R"(<Timeout msec="10"><Act name="A"/></Timeout>)");
  pf.probes["A"].start_result = NodeStatus::kRunning;
  t.find("A")->mark_skipped();
  EXPECT_EQ(t.tick_once(), NodeStatus::kSkipped);
  pf.clock_ns += 50'000'000;  // long after a deadline that must not exist any more
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(pf.probes["A"].starts, 1);
}

TEST(BtNodesSkip, ReactiveSequenceSkipsMarkedCondition) {
  testing::ProbeFactory pf;
  Tree t = pf.build(R"(<ReactiveSequence><Cond name="C"/><Act name="A"/></ReactiveSequence>)");
  pf.probes["C"].start_result = NodeStatus::kFailure;
  t.find("C")->mark_skipped();
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);
  EXPECT_EQ(pf.probes["C"].starts, 0);
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
}

}  // namespace
}  // namespace msh::autonomy::bt

namespace msh::autonomy::bt {
namespace {

constexpr TimeNs kMsec = 1'000'000;

TEST(BtNodesMore, IfThenElseRunsTheChosenBranchToCompletion) {
  testing::ProbeFactory pf;
  Tree t =
      pf.build(R"(<IfThenElse><Cond name="C"/><Act name="Then"/><Act name="Else"/></IfThenElse>)");
  pf.probes["Then"].start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  pf.probes["C"].start_result = NodeStatus::kFailure;  // not re-evaluated while Then runs
  pf.probes["Then"].running_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kFailure);
  EXPECT_EQ(pf.probes["C"].starts, 1);
  EXPECT_EQ(t.tick_once(), NodeStatus::kSuccess);  // condition fails: the else branch
  EXPECT_EQ(pf.probes["Else"].starts, 1);
  Tree two = pf.build(R"(<IfThenElse><AlwaysFailure/><Act name="X"/></IfThenElse>)");
  EXPECT_EQ(two.tick_once(), NodeStatus::kFailure);
}

TEST(BtNodesMore, WhileDoElseReEvaluatesAndHaltsTheOtherBranch) {
  testing::ProbeFactory pf;
  Tree t =
      pf.build(R"(<WhileDoElse><Cond name="C"/><Act name="Do"/><Act name="Else"/></WhileDoElse>)");
  pf.probes["Do"].start_result = NodeStatus::kRunning;
  pf.probes["Else"].start_result = NodeStatus::kRunning;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  pf.probes["C"].start_result = NodeStatus::kFailure;
  EXPECT_EQ(t.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(pf.probes["Do"].halts, 1);
  EXPECT_EQ(pf.probes["Else"].starts, 1);
}

TEST(BtNodesMore, KeepRunningUntilFailureAndSleep) {
  testing::ProbeFactory pf;
  Tree k = pf.build(R"(<KeepRunningUntilFailure><Act name="A"/></KeepRunningUntilFailure>)");
  EXPECT_EQ(k.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(k.tick_once(), NodeStatus::kRunning);
  EXPECT_EQ(pf.probes["A"].starts, 2);
  pf.probes["A"].start_result = NodeStatus::kFailure;
  EXPECT_EQ(k.tick_once(), NodeStatus::kFailure);

  Tree s = pf.build(R"(<Sleep msec="30"/>)");
  pf.clock_ns = 0;
  EXPECT_EQ(s.tick_once(), NodeStatus::kRunning);
  pf.clock_ns = 29 * kMsec;
  EXPECT_EQ(s.tick_once(), NodeStatus::kRunning);
  pf.clock_ns = 30 * kMsec;
  EXPECT_EQ(s.tick_once(), NodeStatus::kSuccess);
}

TEST(BtNodesMore, IfThenElseChildCountIsLoadError) {
  testing::ProbeFactory pf;
  try {
    Tree t = pf.build(R"(<IfThenElse><AlwaysSuccess/></IfThenElse>)");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.message(), "node 'IfThenElse' must have 2 to 3 children, has 1");
  }
}

}  // namespace
}  // namespace msh::autonomy::bt
