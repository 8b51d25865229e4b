// Decorators (strategy/bt/src/decorators.cpp).
#include "bt_test_helpers.h"

using namespace bt_test;

TEST_CASE("Inverter swaps SUCCESS and FAILURE and passes RUNNING through") {
  Factory f = withMocks({{"A", "S,F,R"}});
  Tree tree = f.createTreeFromText(wrap("<Inverter><A/></Inverter>"));
  CHECK(tree.tick() == Status::Failure);
  CHECK(tree.tick() == Status::Success);
  CHECK(tree.tick() == Status::Running);
}

TEST_CASE("ForceSuccess and ForceFailure override a completed child only") {
  Factory f = withMocks({{"A", "F,R"}, {"B", "S"}});
  Tree yes = f.createTreeFromText(wrap("<ForceSuccess><A/></ForceSuccess>"));
  CHECK(yes.tick() == Status::Success);
  CHECK(yes.tick() == Status::Running);
  Factory g = withMocks({{"B", "S"}});
  Tree no = g.createTreeFromText(wrap("<ForceFailure><B/></ForceFailure>"));
  CHECK(no.tick() == Status::Failure);
}

TEST_CASE("Repeat yields RUNNING after a child that succeeds at once, while cycles remain") {
  Factory f = withMocks({{"A", "S"}});
  Tree tree = f.createTreeFromText(wrap("<Repeat num_cycles=\"3\"><A/></Repeat>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(mock(tree, "A").ticks() == 1);
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Success);  // the last cycle does not yield
  CHECK(mock(tree, "A").ticks() == 3);
}

TEST_CASE("Repeat under tickOnce runs every cycle in one call") {
  Factory f = withMocks({{"A", "S"}});
  Tree tree = f.createTreeFromText(wrap("<Repeat num_cycles=\"3\"><A/></Repeat>"));
  CHECK(tree.tick(0.0, TickMode::Once) == Status::Success);
  CHECK(mock(tree, "A").ticks() == 3);
}

TEST_CASE("Repeat stops at the first failure") {
  Factory f = withMocks({{"A", "S,F,S"}});
  Tree tree = f.createTreeFromText(wrap("<Repeat num_cycles=\"3\"><A/></Repeat>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Failure);
  CHECK(mock(tree, "A").ticks() == 2);
}

TEST_CASE("Repeat does not yield after a child that was RUNNING: it ticks it again at once") {
  Factory f = withMocks({{"A", "R,S"}});
  Tree tree = f.createTreeFromText(wrap("<Repeat num_cycles=\"2\"><A/></Repeat>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Success);  // S after R, then S from IDLE: the last cycle
  CHECK(mock(tree, "A").ticks() == 3);
}

TEST_CASE(
    "Repeat with num_cycles -1 yields after each immediate success, not after a running one") {
  Factory f = withMocks({{"A", "S"}, {"B", "R,S"}});
  Factory g = f;
  Tree tree = f.createTreeFromText(wrap("<Repeat num_cycles=\"-1\"><A/></Repeat>"));
  for (int i = 0; i < 4; ++i) CHECK(tree.tick() == Status::Running);
  CHECK(mock(tree, "A").ticks() == 4);
  Tree b = g.createTreeFromText(wrap("<Repeat num_cycles=\"-1\"><B/></Repeat>"));
  CHECK(b.tick() == Status::Running);  // R
  CHECK(b.tick() == Status::Running);  // S after R (no yield), S from IDLE (yield)
  CHECK(mock(b, "B").ticks() == 3);
}

TEST_CASE("Repeat num_cycles 2147483647 costs two child ticks per tick, and tickOnce is bounded") {
  Factory f;
  f.registerBehaviorTreeFromText(
      wrap("<Repeat num_cycles=\"2147483647\"><AlwaysSuccess/></Repeat>"));
  Tree tree = f.createTree("Main");
  CHECK(tree.tick() == Status::Running);
  Tree once = f.createTree("Main");
  CHECK_THROWS_WITH(once.tick(0.0, TickMode::Once),
                    Catch::Contains("still RUNNING after 100000 root ticks in one call"));
}

TEST_CASE("Repeat reads num_cycles from the blackboard") {
  Factory f = withMocks({{"A", "S"}});
  Tree tree = f.createTreeFromText(wrap("<Repeat num_cycles=\"{n}\"><A/></Repeat>"));
  tree.blackboard().set("n", 5);
  CHECK(tree.tick(0.0, TickMode::Once) == Status::Success);
  CHECK(mock(tree, "A").ticks() == 5);
}

TEST_CASE("RetryUntilSuccessful retries a failing child up to num_attempts times") {
  Factory f = withMocks({{"A", "F,F,S"}, {"B", "F"}});
  Tree ok = f.createTreeFromText(
      wrap("<RetryUntilSuccessful num_attempts=\"3\"><A/></RetryUntilSuccessful>"));
  CHECK(ok.tick() == Status::Running);  // an immediate failure yields while attempts remain
  CHECK(ok.tick() == Status::Running);
  CHECK(ok.tick() == Status::Success);
  CHECK(mock(ok, "A").ticks() == 3);
  Factory g = withMocks({{"B", "F"}});
  Tree ko = g.createTreeFromText(
      wrap("<RetryUntilSuccessful num_attempts=\"3\"><B/></RetryUntilSuccessful>"));
  CHECK(ko.tick(0.0, TickMode::Once) == Status::Failure);
  CHECK(mock(ko, "B").ticks() == 3);
}

TEST_CASE(
    "RetryUntilSuccessful with -1 retries a child that failed after RUNNING in the same tick") {
  Factory f = withMocks({{"A", "R,F,S"}});
  Tree tree = f.createTreeFromText(
      wrap("<RetryUntilSuccessful num_attempts=\"-1\"><A/></RetryUntilSuccessful>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Success);  // F after R: no yield, ticked again: S
  CHECK(mock(tree, "A").ticks() == 3);
}

TEST_CASE("KeepRunningUntilFailure runs while the child succeeds and fails with it") {
  Factory f = withMocks({{"A", "S,R,S,F"}});
  Tree tree = f.createTreeFromText(wrap("<KeepRunningUntilFailure><A/></KeepRunningUntilFailure>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Failure);
}

TEST_CASE("RunOnce ticks its child until it completes once, then is skipped") {
  Factory f = withMocks({{"A", "R,F"}});
  Tree tree = f.createTreeFromText(wrap("<RunOnce><A/></RunOnce>"));
  CHECK(tree.tick() == Status::Running);
  CHECK(tree.tick() == Status::Failure);
  CHECK(tree.tick() == Status::Skipped);
  CHECK(mock(tree, "A").ticks() == 2);
}

TEST_CASE("RunOnce with then_skip false repeats the status it got") {
  Factory f = withMocks({{"A", "F,S"}});
  Tree tree = f.createTreeFromText(wrap("<RunOnce then_skip=\"false\"><A/></RunOnce>"));
  CHECK(tree.tick() == Status::Failure);
  CHECK(tree.tick() == Status::Failure);
  CHECK(mock(tree, "A").ticks() == 1);
}

TEST_CASE("Delay ticks its child once delay_msec of simulated time have passed") {
  Factory f = withMocks({{"A", "S"}});
  Tree tree = f.createTreeFromText(wrap("<Delay delay_msec=\"30\"><A/></Delay>"));
  CHECK(tree.tick(10) == Status::Running);  // t = 10 ms: the delay starts
  CHECK(tree.tick(10) == Status::Running);
  CHECK(tree.tick(10) == Status::Running);
  CHECK(mock(tree, "A").ticks() == 0);
  CHECK(tree.tick(10) == Status::Success);  // t = 40 ms: 30 ms later
  CHECK(mock(tree, "A").ticks() == 1);
  CHECK(tree.tick(10) == Status::Running);  // and it starts again
}

TEST_CASE("Timeout halts a child that runs longer than msec and fails") {
  int halts = 0;
  Factory f;
  f.registerNodeType<Worker>("Work", &halts);
  Tree tree = f.createTreeFromText(wrap("<Timeout msec=\"25\"><Work/></Timeout>"));
  CHECK(tree.tick(10) == Status::Running);
  CHECK(tree.tick(10) == Status::Running);
  CHECK(tree.tick(10) == Status::Running);
  CHECK(halts == 0);
  CHECK(tree.tick(10) == Status::Failure);  // 30 ms >= 25 ms after the first tick
  CHECK(halts == 1);
}

TEST_CASE("Timeout passes through a child that completes in time") {
  Factory f = withMocks({{"A", "R,S"}});
  Tree tree = f.createTreeFromText(wrap("<Timeout msec=\"25\"><A/></Timeout>"));
  CHECK(tree.tick(10) == Status::Running);
  CHECK(tree.tick(10) == Status::Success);
}

TEST_CASE("Delay rejects a negative delay at load time") {
  Factory f = withMocks({{"A", "S"}});
  CHECK_THROWS_WITH(f.createTreeFromText(wrap("<Delay delay_msec=\"-5\"><A/></Delay>"), "d.xml"),
                    "d.xml:1: node 'Delay' (ID Delay): delay_msec must be >= 0, got -5");
}

TEST_CASE("A decorator needs exactly one child") {
  Factory f = withMocks({{"A", "S"}});
  CHECK_THROWS_WITH(f.createTreeFromText(wrap("<Inverter><A/><A/></Inverter>"), "inv.xml"),
                    "inv.xml:1: node 'Inverter' (ID Inverter): wrong number of children: "
                    "needs exactly 1, has 2");
}
