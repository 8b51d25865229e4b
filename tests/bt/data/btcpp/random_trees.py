#!/usr/bin/env python3
"""Seeded generator of random behavior trees for the BehaviorTree.CPP comparison (docs/BT.md).

Writes cases (tree, mocks, ticks) in the format of tests/bt/data/btcpp/README.md, without traces;
the traces come from BehaviorTree.CPP 4.10.0 (see the README). Only node types docs/BT.md lists
as supported, except Delay, Timeout and Sleep (BehaviorTree.CPP runs them on the wall clock).

usage: random_trees.py SEED COUNT > cases.txt
"""
import random
import sys

CONTROLS = ["Sequence", "SequenceWithMemory", "ReactiveSequence", "Fallback", "ReactiveFallback",
            "AsyncSequence", "AsyncFallback", "Parallel", "ParallelAll", "IfThenElse",
            "WhileDoElse", "TryCatch"]
DECORATORS = ["Inverter", "ForceSuccess", "ForceFailure", "Repeat", "RetryUntilSuccessful",
              "KeepRunningUntilFailure", "RunOnce"]
LEAVES = ["AlwaysSuccess", "AlwaysFailure", "Script", "ScriptCondition", "SetBlackboard"]


class Gen:
    def __init__(self, rng):
        self.rng = rng
        self.mocks = []  # (id, statuses)

    def mock(self):
        r = self.rng
        simple = r.random() < 0.2
        ident = ("Simple" if simple else "A") + str(len(self.mocks) + 1)
        letters = "SF" if simple else "SFR"
        statuses = [r.choice(letters) for _ in range(r.randint(1, 4))]
        if not simple and r.random() < 0.05:
            statuses[r.randrange(len(statuses))] = "K"
        self.mocks.append((ident, ",".join(statuses)))
        return ident

    def pre(self):
        r = self.rng
        x = r.random()
        if x < 0.04:
            return ' _skipIf="%s"' % r.choice(["true", "false"])
        if x < 0.07:
            return ' _successIf="%s"' % r.choice(["true", "false"])
        if x < 0.10:
            return ' _failureIf="%s"' % r.choice(["true", "false"])
        if x < 0.12:
            return ' _while="true"'
        if x < 0.15:
            return ' _onSuccess="n := 1"'
        return ""

    def leaf(self, ind):
        r = self.rng
        if r.random() < 0.7:
            return "%s<%s%s/>" % (ind, self.mock(), self.pre())
        kind = r.choice(LEAVES)
        if kind == "Script":
            return '%s<Script code="n := %d"%s/>' % (ind, r.randint(0, 3), self.pre())
        if kind == "ScriptCondition":
            return '%s<ScriptCondition code="%s"/>' % (ind, r.choice(["true", "false"]))
        if kind == "SetBlackboard":
            return '%s<SetBlackboard output_key="s" value="%s"/>' % (ind, r.choice(["a", "b"]))
        return "%s<%s%s/>" % (ind, kind, self.pre())

    def node(self, depth, ind=""):
        r = self.rng
        if depth >= 4 or (depth > 0 and r.random() < 0.2 + 0.15 * depth):
            return self.leaf(ind)
        if r.random() < 0.3:
            kind = r.choice(DECORATORS)
            attrs = ""
            if kind == "Repeat":
                attrs = ' num_cycles="%d"' % r.choice([-1, 1, 2, 3])
            elif kind == "RetryUntilSuccessful":
                attrs = ' num_attempts="%d"' % r.choice([-1, 1, 2, 3])
            elif kind == "RunOnce":
                attrs = ' then_skip="%s"' % r.choice(["true", "false"])
            child = self.node(depth + 1, ind + "  ")
            return "%s<%s%s%s>\n%s\n%s</%s>" % (ind, kind, attrs, self.pre(), child, ind, kind)
        kind = r.choice(CONTROLS)
        if kind in ("IfThenElse", "WhileDoElse"):
            n = r.randint(2, 3)
        elif kind == "TryCatch":
            n = r.randint(2, 4)
        else:
            n = r.randint(1, 4)
        attrs = ""
        if kind == "Parallel":
            attrs = ' success_count="%d" failure_count="%d"' % (
                r.choice([-1, r.randint(1, n)]), r.choice([-1, r.randint(1, n)]))
        elif kind == "ParallelAll":
            attrs = ' max_failures="%d"' % r.choice([-1, r.randint(1, n)])
        elif kind == "TryCatch" and r.random() < 0.5:
            attrs = ' catch_on_halt="true"'
        children = "\n".join(self.node(depth + 1, ind + "  ") for _ in range(n))
        return "%s<%s%s%s>\n%s\n%s</%s>" % (ind, kind, attrs, self.pre(), children, ind, kind)


def main():
    seed, count = int(sys.argv[1]), int(sys.argv[2])
    rng = random.Random(seed)
    for i in range(count):
        g = Gen(rng)
        body = g.node(0, "    ")
        ticks = 10
        args = ["--ticks", str(ticks)] + sum((["--mock", "%s=%s" % m] for m in g.mocks), [])
        print("=== random-%d-%03d" % (seed, i))
        print("args: " + " ".join(args))
        print('<root BTCPP_format="4" main_tree_to_execute="MainTree">')
        print('  <BehaviorTree ID="MainTree">')
        print(body)
        print("  </BehaviorTree>")
        print("</root>")


if __name__ == "__main__":
    main()
