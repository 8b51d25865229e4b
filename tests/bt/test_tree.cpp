// Ticking, reset, clock, observers, dump and active path (strategy/bt/src/tree.cpp, observer.cpp).
#include <memory>

#include "bt_test_helpers.h"

using namespace bt_test;

TEST_CASE("After the root completes the next tick starts over") {
  Factory f = withMocks({{"A", "S"}, {"B", "S"}});
  Tree tree = f.createTreeFromText(wrap("<Sequence><A/><B/></Sequence>"));
  CHECK(tree.tick() == Status::Success);
  CHECK(tree.root().status() == Status::Idle);
  CHECK(tree.tick() == Status::Success);
  CHECK(mock(tree, "A").ticks() == 2);
}

TEST_CASE("tick advances the simulated clock by dt") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<AlwaysSuccess/>"));
  CHECK(tree.nowMs() == 0.0);
  tree.tick(16.5);
  tree.tick(16.5);
  CHECK(tree.nowMs() == 33.0);
  CHECK(tree.tickCount() == 2);
  CHECK_THROWS_WITH(tree.tick(-1.0), "tick: dt must be a finite number of milliseconds >= 0");
}

TEST_CASE("Nodes are numbered depth-first from the root") {
  Factory f;
  Tree tree = f.createTreeFromText(
      wrap("<Sequence><Inverter><AlwaysFailure/></Inverter><AlwaysSuccess/></Sequence>"));
  const auto& nodes = tree.nodes();
  REQUIRE(nodes.size() == 4);
  for (std::size_t i = 0; i < nodes.size(); ++i) CHECK(nodes[i]->uid() == i + 1);
  CHECK(nodes[0] == &tree.root());
  CHECK(nodes[2]->path() == "Sequence/Inverter/AlwaysFailure");
}

TEST_CASE("Sibling nodes with the same name get their index in the path") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<Sequence><AlwaysSuccess/><AlwaysSuccess/></Sequence>"));
  CHECK(tree.nodes()[1]->path() == "Sequence/AlwaysSuccess[0]");
  CHECK(tree.nodes()[2]->path() == "Sequence/AlwaysSuccess[1]");
  CHECK(tree.findNode("Sequence/AlwaysSuccess[1]") == tree.nodes()[2]);
  CHECK(tree.findNode("AlwaysSuccess") == nullptr);  // ambiguous name
  CHECK(tree.findNode("Sequence") == &tree.root());
}

TEST_CASE("dump shows the tree with each node's current status") {
  Factory f = withMocks({{"A", "S"}, {"B", "R"}});
  Tree tree =
      f.createTreeFromText(wrap("<Sequence name=\"main\"><A/><B name=\"wait\"/></Sequence>"));
  CHECK(tree.dump() == "Sequence \"main\" [IDLE]\n  A [IDLE]\n  B \"wait\" [IDLE]\n");
  tree.tick();
  CHECK(tree.dump() == "Sequence \"main\" [RUNNING]\n  A [SUCCESS]\n  B \"wait\" [RUNNING]\n");
}

TEST_CASE("activePath names the chain of nodes the last tick went through") {
  Factory f = withMocks({{"Cond", "F"}, {"Act", "S"}});
  Tree tree = f.createTreeFromText(
      wrap("<Fallback name=\"coach\"><Sequence name=\"first\"><Cond/><Act/></Sequence>"
           "<Sequence name=\"second\"><Act/></Sequence></Fallback>"));
  CHECK(tree.activePath().empty());
  tree.tick();
  CHECK(tree.activePath() == "coach > second > Act: SUCCESS");
  REQUIRE(tree.activeNodes().size() == 3);
}

TEST_CASE("activePath tells anonymous siblings of one type apart by their index") {
  Factory f = withMocks({{"Cond", "F"}, {"Act", "S"}});
  Tree tree = f.createTreeFromText(
      wrap("<Fallback><Sequence><Cond/><Act/></Sequence><Sequence><Act/></Sequence></Fallback>"));
  tree.tick();
  CHECK(tree.activePath() == "Fallback > Sequence[1] > Act: SUCCESS");
}

TEST_CASE("halt stops the running nodes and leaves every node IDLE") {
  int halts = 0;
  Factory f = withMocks({{"A", "S"}});
  f.registerNodeType<Worker>("Work", &halts);
  Tree tree = f.createTreeFromText(wrap("<Sequence><A/><Work/></Sequence>"));
  CHECK(tree.tick() == Status::Running);
  tree.halt();
  CHECK(halts == 1);
  for (const TreeNode* n : tree.nodes()) CHECK(n->status() == Status::Idle);
}

TEST_CASE("Transitions carry the tick number and the simulated time") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<AlwaysSuccess/>"));
  TransitionRecorder recorder;
  tree.addObserver(recorder);
  tree.tick(10);
  tree.tick(10);
  const auto t = recorder.transitions();
  REQUIRE(t.size() == 4);
  CHECK(t[2].tick == 2);
  CHECK(t[2].time_ms == 20.0);
  CHECK(t[2].node == &tree.root());
  CHECK(t[2].from == Status::Idle);
  CHECK(t[2].to == Status::Success);
  CHECK(formatTransition(t[3]) == "2 AlwaysSuccess SUCCESS IDLE");
}

TEST_CASE("A TransitionRecorder with a capacity keeps the most recent transitions") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<AlwaysSuccess/>"));
  TransitionRecorder recorder(3);
  tree.addObserver(recorder);
  for (int i = 0; i < 5; ++i) tree.tick(1);
  const auto t = recorder.transitions();
  REQUIRE(t.size() == 3);
  CHECK(recorder.dropped() == 7);
  CHECK(t[0].tick == 4);
  CHECK(t[2].tick == 5);
  CHECK(t[2].to == Status::Idle);
}

TEST_CASE("Observers and trees can be destroyed in either order") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<AlwaysSuccess/>"));
  {
    TransitionRecorder short_lived;
    tree.addObserver(short_lived);
  }
  tree.tick();  // the destroyed observer was detached
  TransitionRecorder recorder;
  {
    Factory g;
    Tree other = g.createTreeFromText(wrap("<AlwaysFailure/>"));
    other.addObserver(recorder);
    other.tick();
  }
  CHECK(recorder.size() == 2);
  tree.addObserver(recorder);
  tree.removeObserver(recorder);
  tree.tick();
  CHECK(recorder.size() == 2);
}

TEST_CASE("A moved-from tree reports an error instead of crashing") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<AlwaysSuccess/>"));
  Tree moved = std::move(tree);
  CHECK(moved.tick() == Status::Success);
  CHECK_THROWS_WITH(tree.tick(), "the tree is empty (default-constructed or moved from)");
}
