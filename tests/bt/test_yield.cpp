// BehaviorTree.CPP 4.10's interruptible yield, its three tick modes, the Async controls,
// ParallelAll, TryCatch and simple actions (docs/BT.md, "Ticking"). Written from the rules.
#include "bt_test_helpers.h"

using namespace bt_test;
using Lines = std::vector<std::string>;

TEST_CASE("SequenceWithMemory yields after a child that succeeds at once, unless it is the last") {
  Factory f = withMocks({{"A", "S"}, {"B", "S"}, {"C", "S"}});
  Tree tree = f.createTreeFromText(wrap("<SequenceWithMemory><A/><B/><C/></SequenceWithMemory>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(mock(tree, "B").ticks() == 0);
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Success);
  CHECK(mock(tree, "C").ticks() == 1);
}

TEST_CASE("A child that succeeds after RUNNING does not make SequenceWithMemory yield") {
  Factory f = withMocks({{"A", "R,S"}, {"B", "S"}});
  Tree tree = f.createTreeFromText(wrap("<SequenceWithMemory><A/><B/></SequenceWithMemory>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Success);  // A: RUNNING -> SUCCESS, then B in the same tick
  CHECK(mock(tree, "B").ticks() == 1);
}

TEST_CASE("AsyncSequence yields like SequenceWithMemory but starts over after a failure") {
  Factory f = withMocks({{"A", "S"}, {"B", "F,S"}});
  Tree tree = f.createTreeFromText(wrap("<AsyncSequence><A/><B/></AsyncSequence>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Failure);
  CHECK(tree.tick() == Status::Running);  // A again
  CHECK(mock(tree, "A").ticks() == 2);
  CHECK(tree.tick() == Status::Success);
}

TEST_CASE("AsyncFallback yields after a child that fails at once, unless it is the last") {
  Factory f = withMocks({{"A", "F"}, {"B", "F"}});
  Tree tree = f.createTreeFromText(wrap("<AsyncFallback><A/><B/></AsyncFallback>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Failure);
  Factory g = withMocks({{"A", "F"}, {"B", "S"}});
  Tree ok = g.createTreeFromText(wrap("<AsyncFallback><A/><B/></AsyncFallback>"));
  CHECK(ok.tick(0.0, TickMode::Once) == Status::Success);
}

TEST_CASE("Plain Sequence, Fallback, reactive nodes and SubTree never yield") {
  Factory f = withMocks({{"A", "S"}, {"B", "F"}});
  const char* xml =
      "<root BTCPP_format=\"4\" main_tree_to_execute=\"Main\">"
      "<BehaviorTree ID=\"Main\"><Sequence><A/><Fallback><B/><A/></Fallback>"
      "<ReactiveSequence><A/><A/></ReactiveSequence><ReactiveFallback><B/><A/></ReactiveFallback>"
      "<SubTree ID=\"Two\"/><A/></Sequence></BehaviorTree>"
      "<BehaviorTree ID=\"Two\"><Sequence><A/><A/></Sequence></BehaviorTree></root>";
  Tree tree = f.createTreeFromText(xml);
  CHECK(tree.tick() == Status::Success);
}

TEST_CASE("tickExactlyOnce leaves the wake-up pending; tickOnce re-ticks while woken up") {
  Factory f = withMocks({{"A", "S"}, {"B", "S"}, {"C", "R,S"}});
  f.registerBehaviorTreeFromText(wrap("<SequenceWithMemory><A/><B/><C/></SequenceWithMemory>"));
  Tree once = f.createTree("Main");
  CHECK(once.tick(10.0, TickMode::Once) == Status::Running);  // A, B (woken), C: RUNNING
  CHECK(mock(once, "C").ticks() == 1);
  CHECK(once.tickCount() == 1);
  CHECK(once.nowMs() == 10.0);  // re-ticks after a wake-up do not advance the clock
  Tree exact = f.createTree("Main");
  CHECK(exact.tick(10.0) == Status::Running);
  CHECK(mock(exact, "B").ticks() == 0);
}

TEST_CASE("tickWhileRunning ticks until the root completes, advancing the clock each time") {
  Factory f;
  Tree tree = f.createTreeFromText(wrap("<Sleep msec=\"50\"/>"));
  Factory g;
  CHECK(tree.tick(10.0, TickMode::WhileRunning) == Status::Success);
  CHECK(tree.nowMs() == 60.0);  // started at the first tick (10 ms), done 50 ms later
  CHECK(tree.tickCount() == 1);
  Tree forever = g.createTreeFromText(
      wrap("<KeepRunningUntilFailure><AlwaysSuccess/></KeepRunningUntilFailure>"));
  CHECK_THROWS_AS(forever.tick(10.0, TickMode::WhileRunning), TreeError);
}

TEST_CASE("Tick modes parse from their CLI names") {
  CHECK(parseTickMode("exactly-once") == TickMode::ExactlyOnce);
  CHECK(parseTickMode("once") == TickMode::Once);
  CHECK(parseTickMode("while-running") == TickMode::WhileRunning);
  CHECK_FALSE(parseTickMode("twice").has_value());
}

TEST_CASE("A simple action is set RUNNING before its function runs") {
  Factory f;
  Status seen = Status::Idle;
  f.registerSimpleAction("Act", [&seen](TreeNode& node) {
    seen = node.status();
    return Status::Success;
  });
  Tree tree = f.createTreeFromText(wrap("<Act/>"));
  Trace trace;
  tree.addObserver(trace);
  CHECK(tree.tick() == Status::Success);
  CHECK(seen == Status::Running);
  CHECK(trace.take() == Lines{"Act IDLE RUNNING", "Act RUNNING SUCCESS", "Act SUCCESS IDLE"});
}

TEST_CASE("A simple condition goes straight to its result") {
  Factory f;
  f.registerSimpleCondition("Check", [] { return true; });
  Tree tree = f.createTreeFromText(wrap("<Check/>"));
  Trace trace;
  tree.addObserver(trace);
  tree.tick();
  CHECK(trace.take() == Lines{"Check IDLE SUCCESS", "Check SUCCESS IDLE"});
}

TEST_CASE("ParallelAll waits for every child and fails at max_failures failures") {
  Factory f = withMocks({{"A", "R,S"}, {"B", "F"}, {"C", "R,R,S"}});
  const auto xml = [](const char* max) {
    return wrap(std::string("<ParallelAll max_failures=\"") + max +
                "\"><A/><B/><C/></ParallelAll>");
  };
  Factory f2 = f;
  Factory f4 = f;
  Tree one = f.createTreeFromText(xml("1"));
  CHECK(one.tick() == Status::Running);
  CHECK(one.tick() == Status::Running);
  CHECK(one.tick() == Status::Failure);  // all done, one failure
  CHECK(mock(one, "B").ticks() == 1);    // a completed child is not ticked again
  Tree two = f2.createTreeFromText(xml("2"));
  for (int i = 0; i < 2; ++i) two.tick();
  CHECK(two.tick() == Status::Success);
  CHECK_THROWS_WITH(f4.createTreeFromText(xml("4"), "p.xml"),
                    Catch::Contains("max_failures 4 can never be reached with 3 children"));
}

TEST_CASE("TryCatch runs the catch child after a failure and fails whatever it returns") {
  Factory f = withMocks({{"A", "S"}, {"B", "F"}, {"Catch", "R,S"}});
  Tree tree = f.createTreeFromText(wrap("<TryCatch><A/><B/><Catch/></TryCatch>"));
  CHECK(tree.tick() == Status::Running);  // B failed, Catch is RUNNING
  CHECK(tree.tick() == Status::Failure);  // Catch succeeded: still FAILURE
  CHECK(mock(tree, "A").ticks() == 1);    // the try block is not re-ticked meanwhile
  Factory g = withMocks({{"A", "S"}, {"Catch", "S"}});
  Tree ok = g.createTreeFromText(wrap("<TryCatch><A/><A/><Catch/></TryCatch>"));
  CHECK(ok.tick() == Status::Success);
  CHECK(mock(ok, "Catch").ticks() == 0);
  CHECK_THROWS_WITH(g.createTreeFromText(wrap("<TryCatch><A/></TryCatch>"), "t.xml"),
                    Catch::Contains("t.xml:1"));
}

TEST_CASE("TryCatch with catch_on_halt ticks the catch child when halted in the try block") {
  Factory f = withMocks({{"Go", "S,F"}, {"Work", "R"}, {"Catch", "S"}});
  Tree tree = f.createTreeFromText(
      wrap("<ReactiveSequence><Go/><TryCatch catch_on_halt=\"true\"><Work/><Catch/></TryCatch>"
           "</ReactiveSequence>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Failure);  // Go fails: the TryCatch is halted
  CHECK(mock(tree, "Catch").ticks() == 1);
  Factory g = withMocks({{"Go", "S,F"}, {"Work", "R"}, {"Catch", "S"}});
  Tree plain = g.createTreeFromText(
      wrap("<ReactiveSequence><Go/><TryCatch><Work/><Catch/></TryCatch></ReactiveSequence>"));
  plain.tick();
  plain.tick();
  CHECK(mock(plain, "Catch").ticks() == 0);
}

TEST_CASE("A <TreeNodesModel> port named like a node attribute is an error with file:line") {
  Factory f;
  const char* xml =
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>\n"
      "<TreeNodesModel>\n<Action ID=\"X\">\n<input_port name=\"_x\"/>\n</Action>\n"
      "</TreeNodesModel></root>";
  CHECK_THROWS_WITH(f.registerBehaviorTreeFromText(xml, "m.xml"),
                    Catch::StartsWith("m.xml:5:") && Catch::Contains("invalid port name '_x'"));
}
