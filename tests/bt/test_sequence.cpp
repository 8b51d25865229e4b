// Sequence, SequenceWithMemory and ReactiveSequence (strategy/bt/src/controls.cpp).
#include "bt_test_helpers.h"

using namespace bt_test;
using Lines = std::vector<std::string>;

TEST_CASE("Sequence ticks its children in order and succeeds when all succeed") {
  Factory f = withMocks({{"A", "S"}, {"B", "S"}});
  Tree tree = f.createTreeFromText(wrap("<Sequence><A/><B/></Sequence>"));
  Trace trace;
  tree.addObserver(trace);
  CHECK(tree.tick() == Status::Success);
  CHECK(trace.take() == Lines{"Sequence IDLE RUNNING", "A IDLE SUCCESS", "B IDLE SUCCESS",
                              "A SUCCESS IDLE", "B SUCCESS IDLE", "Sequence RUNNING SUCCESS",
                              "Sequence SUCCESS IDLE"});
}

TEST_CASE("Sequence stops at the first failing child and does not tick the rest") {
  Factory f = withMocks({{"A", "S"}, {"B", "F"}, {"C", "S"}});
  Tree tree = f.createTreeFromText(wrap("<Sequence><A/><B/><C/></Sequence>"));
  CHECK(tree.tick() == Status::Failure);
  CHECK(mock(tree, "C").ticks() == 0);
  CHECK(tree.root().status() == Status::Idle);
}

TEST_CASE("Sequence resumes at its running child without re-ticking the earlier ones") {
  Factory f = withMocks({{"A", "S"}, {"B", "R,S"}});
  Tree tree = f.createTreeFromText(wrap("<Sequence><A/><B/></Sequence>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Success);
  CHECK(mock(tree, "A").ticks() == 1);
  CHECK(mock(tree, "B").ticks() == 2);
}

TEST_CASE("Sequence starts over from the first child after a failure") {
  Factory f = withMocks({{"A", "S"}, {"B", "F,S"}});
  Tree tree = f.createTreeFromText(wrap("<Sequence><A/><B/></Sequence>"));
  CHECK(tree.tick() == Status::Failure);
  CHECK(tree.tick() == Status::Success);
  CHECK(mock(tree, "A").ticks() == 2);
}

TEST_CASE("SequenceWithMemory resumes at the failed child on the next tick") {
  // tickOnce: the yields after A and B (they succeed at once) re-tick within the same call.
  const auto once = [](Tree& t) { return t.tick(0.0, TickMode::Once); };
  Factory f = withMocks({{"A", "S"}, {"B", "F,S"}, {"C", "S"}});
  Tree tree = f.createTreeFromText(wrap("<SequenceWithMemory><A/><B/><C/></SequenceWithMemory>"));
  Trace trace;
  tree.addObserver(trace);
  CHECK(once(tree) == Status::Failure);
  // The failed child is reset to IDLE, the earlier one keeps its SUCCESS.
  CHECK(trace.take() == Lines{"SequenceWithMemory IDLE RUNNING", "A IDLE SUCCESS", "B IDLE FAILURE",
                              "B FAILURE IDLE", "SequenceWithMemory RUNNING FAILURE",
                              "SequenceWithMemory FAILURE IDLE"});
  CHECK(once(tree) == Status::Success);
  CHECK(mock(tree, "A").ticks() == 1);
  CHECK(mock(tree, "B").ticks() == 2);
  CHECK(mock(tree, "C").ticks() == 1);
  // After a success it starts over.
  CHECK(once(tree) == Status::Success);
  CHECK(mock(tree, "A").ticks() == 2);
}

TEST_CASE("ReactiveSequence halts its running child when an earlier condition fails") {
  int halts = 0;
  Factory f = withMocks({{"Cond", "S,F"}});
  f.registerNodeType<Worker>("Work", &halts);
  Tree tree = f.createTreeFromText(wrap("<ReactiveSequence><Cond/><Work/></ReactiveSequence>"));
  Trace trace;
  tree.addObserver(trace);
  CHECK(tree.tick() == Status::Running);
  // The condition is reset to IDLE so that it is evaluated afresh on the next tick.
  CHECK(trace.take() == Lines{"ReactiveSequence IDLE RUNNING", "Cond IDLE SUCCESS",
                              "Work IDLE RUNNING", "Cond SUCCESS IDLE"});
  CHECK(halts == 0);
  CHECK(tree.tick() == Status::Failure);
  CHECK(trace.take() == Lines{"Cond IDLE FAILURE", "Cond FAILURE IDLE", "Work RUNNING IDLE",
                              "ReactiveSequence RUNNING FAILURE", "ReactiveSequence FAILURE IDLE"});
  CHECK(halts == 1);
}

TEST_CASE("ReactiveSequence re-evaluates its conditions on every tick") {
  Factory f = withMocks({{"Cond", "S"}, {"Act", "R"}});
  Tree tree = f.createTreeFromText(wrap("<ReactiveSequence><Cond/><Act/></ReactiveSequence>"));
  for (int i = 0; i < 3; ++i) CHECK(tree.tick() == Status::Running);
  CHECK(mock(tree, "Cond").ticks() == 3);
  CHECK(mock(tree, "Act").ticks() == 3);
}

TEST_CASE("ReactiveSequence halts a later running child when an earlier one starts running") {
  int halts = 0;
  Factory f = withMocks({{"First", "S,R"}});
  f.registerNodeType<Worker>("Work", &halts);
  Tree tree = f.createTreeFromText(wrap("<ReactiveSequence><First/><Work/></ReactiveSequence>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Running);
  CHECK(halts == 1);
  CHECK(tree.findNode("Work")->status() == Status::Idle);
}

TEST_CASE("A Sequence whose children are all skipped is skipped") {
  Factory f = withMocks({{"A", "K"}, {"B", "K"}});
  Tree tree = f.createTreeFromText(wrap("<Sequence><A/><B/></Sequence>"));
  CHECK(tree.tick() == Status::Skipped);
  CHECK(tree.root().status() == Status::Running);  // a skip does not record a status
}
