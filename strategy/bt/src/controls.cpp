// Control nodes, with BehaviorTree.CPP 4.x semantics (see docs/BT.md for the few deviations).
#include <algorithm>

#include "builtins.h"

namespace vsss::bt::detail {

namespace {

constexpr Status opposite(Status s) {
  return s == Status::Success ? Status::Failure : Status::Success;
}

// Sequence (Decides = FAILURE) and Fallback (Decides = SUCCESS): ticks the children in order;
// the first child that returns `Decides` ends it with that status, otherwise it ends with the
// opposite once every child has; SKIPPED if every child was skipped. The Async forms yield: a
// child that was IDLE and gives the opposite status, when it is not the last, makes the node
// emit the wake-up signal and return RUNNING (the next child is ticked on the next tick).
template <Status Decides, bool Async>
class Chain : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override {
    const std::size_t n = children_.size();
    if (!isActive(status())) skipped_ = 0;
    setStatus(Status::Running);
    while (current_ < n) {
      TreeNode& child = *children_[current_];
      const Status before = child.status();
      const Status s = child.executeTick();
      if (s == Status::Running) return s;
      if (s == Decides) {
        resetChildren();
        current_ = 0;
        return s;
      }
      ++current_;
      if (s == Status::Skipped) {
        ++skipped_;
      } else if (Async && before == Status::Idle && current_ < n) {
        emitWakeUpSignal();
        return Status::Running;
      }
    }
    const bool all_skipped = skipped_ == n;
    resetChildren();
    current_ = 0;
    skipped_ = 0;
    return all_skipped ? Status::Skipped : opposite(Decides);
  }
  void halt() override {
    current_ = 0;
    skipped_ = 0;
    ControlNode::halt();
  }

 private:
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};
using Sequence = Chain<Status::Failure, false>;
using Fallback = Chain<Status::Success, false>;
using AsyncSequence = Chain<Status::Failure, true>;
using AsyncFallback = Chain<Status::Success, true>;

// Like Sequence, but a failure keeps the position: the next tick resumes at the failed child.
// A halt keeps it too (as in BehaviorTree.CPP). It yields like AsyncSequence.
class SequenceWithMemory : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override {
    const std::size_t n = children_.size();
    if (!isActive(status())) skipped_ = 0;
    setStatus(Status::Running);
    while (current_ < n) {
      TreeNode& child = *children_[current_];
      const Status before = child.status();
      const Status s = child.executeTick();
      if (s == Status::Running) return s;
      if (s == Status::Failure) {
        for (std::size_t i = current_; i < n; ++i) haltChild(i);
        return s;
      }
      ++current_;
      if (s == Status::Skipped) {
        ++skipped_;
      } else if (before == Status::Idle && current_ < n) {
        emitWakeUpSignal();
        return Status::Running;
      }
    }
    const bool all_skipped = skipped_ == n;
    resetChildren();
    current_ = 0;
    skipped_ = 0;
    return all_skipped ? Status::Skipped : Status::Success;
  }

 private:
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
};

// ReactiveSequence and ReactiveFallback: tick every child from the first each time; a child
// returning `Decides` ends it (halting the running one), a running child halts the others.
template <Status Decides>
class ReactiveChain : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override {
    bool all_skipped = true;
    setStatus(Status::Running);
    for (std::size_t i = 0; i < children_.size(); ++i) {
      const Status s = children_[i]->executeTick();
      all_skipped = all_skipped && s == Status::Skipped;
      if (s == Status::Running) {
        for (std::size_t j = 0; j < children_.size(); ++j) {
          if (j != i) haltChild(j);
        }
        return s;
      }
      if (s == Decides) {
        resetChildren();
        return s;
      }
      if (s == Status::Skipped) haltChild(i);
    }
    resetChildren();
    return all_skipped ? Status::Skipped : opposite(Decides);
  }
};
using ReactiveSequence = ReactiveChain<Status::Failure>;
using ReactiveFallback = ReactiveChain<Status::Success>;

// Negative thresholds count from the number of children: -1 means all of them.
std::size_t threshold(int value, std::size_t children) {
  if (value >= 0) return static_cast<std::size_t>(value);
  const auto n = static_cast<long long>(children) + value + 1;
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

class Parallel : public ControlNode {
 public:
  Parallel(const std::string& name, const NodeConfig& config)
      : ControlNode(name, config),
        success_count_(input<int>("success_count")),
        failure_count_(input<int>("failure_count")) {}

  void onLoaded() override {
    completed_.assign(children_.size(), false);
    if (port("success_count")->entry == nullptr && port("failure_count")->entry == nullptr) {
      checkThresholds(success_count_.get(), failure_count_.get());
    }
  }

 protected:
  Status tick() override {
    const int success_setting = success_count_.get();
    const int failure_setting = failure_count_.get();
    checkThresholds(success_setting, failure_setting);
    const std::size_t n = children_.size();
    const std::size_t need_success = threshold(success_setting, n);
    const std::size_t need_failure = threshold(failure_setting, n);
    setStatus(Status::Running);
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!completed_[i]) {
        const Status s = children_[i]->executeTick();
        if (s == Status::Skipped) ++skipped;
        if (s == Status::Success) {
          completed_[i] = true;
          ++successes_;
        }
        if (s == Status::Failure) {
          completed_[i] = true;
          ++failures_;
        }
      }
      if (successes_ >= need_success ||
          (success_setting < 0 && successes_ + skipped >= need_success)) {
        clear();
        resetChildren();
        return Status::Success;
      }
      if (n - failures_ < need_success || failures_ == need_failure) {
        clear();
        resetChildren();
        return Status::Failure;
      }
    }
    return skipped == n ? Status::Skipped : Status::Running;
  }
  void halt() override {
    clear();
    ControlNode::halt();
  }

 private:
  void checkThresholds(int success_setting, int failure_setting) const {
    const std::size_t n = children_.size();
    if (threshold(success_setting, n) > n) {
      fail("success_count " + std::to_string(success_setting) + " can never be reached with " +
           std::to_string(n) + " children");
    }
    if (threshold(failure_setting, n) > n) {
      fail("failure_count " + std::to_string(failure_setting) + " can never be reached with " +
           std::to_string(n) + " children");
    }
  }
  void clear() {
    std::fill(completed_.begin(), completed_.end(), false);
    successes_ = 0;
    failures_ = 0;
  }

  Input<int> success_count_;
  Input<int> failure_count_;
  std::vector<bool> completed_;
  std::size_t successes_ = 0;
  std::size_t failures_ = 0;
};

// Ticks every unfinished child each tick until all have completed (skipped ones are ticked
// again); then FAILURE if at least max_failures failed (negative counts from the number of
// children), else SUCCESS.
class ParallelAll : public ControlNode {
 public:
  ParallelAll(const std::string& name, const NodeConfig& config)
      : ControlNode(name, config), max_failures_(input<int>("max_failures")) {}

  void onLoaded() override {
    completed_.assign(children_.size(), false);
    if (port("max_failures")->entry == nullptr) failureThreshold(max_failures_.get());
  }

 protected:
  Status tick() override {
    const std::size_t n = children_.size();
    const std::size_t need_failures = failureThreshold(max_failures_.get());
    setStatus(Status::Running);
    std::size_t skipped = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (completed_[i]) continue;
      const Status s = children_[i]->executeTick();
      if (s == Status::Skipped) ++skipped;
      if (s == Status::Success || s == Status::Failure) {
        completed_[i] = true;
        ++done_;
        if (s == Status::Failure) ++failures_;
      }
    }
    if (skipped == n) return Status::Skipped;
    if (skipped + done_ < n) return Status::Running;
    resetChildren();
    const Status result = failures_ >= need_failures ? Status::Failure : Status::Success;
    clear();
    return result;
  }
  void halt() override {
    clear();
    ControlNode::halt();
  }

 private:
  std::size_t failureThreshold(int setting) const {
    const std::size_t n = children_.size();
    const std::size_t t = threshold(setting, n);
    if (t > n) {
      fail("max_failures " + std::to_string(setting) + " can never be reached with " +
           std::to_string(n) + " children");
    }
    return t;
  }
  void clear() {
    std::fill(completed_.begin(), completed_.end(), false);
    done_ = 0;
    failures_ = 0;
  }

  Input<int> max_failures_;
  std::vector<bool> completed_;
  std::size_t done_ = 0;
  std::size_t failures_ = 0;
};

// The children but the last are a Sequence (the try block); when one fails, the last child
// (the catch block) runs until it completes and TryCatch returns FAILURE whatever it returned.
// With catch_on_halt, halting a running try block ticks the catch block once.
class TryCatch : public ControlNode {
 public:
  TryCatch(const std::string& name, const NodeConfig& config)
      : ControlNode(name, config), catch_on_halt_(input<bool>("catch_on_halt")) {}

 protected:
  Status tick() override {
    const std::size_t tries = children_.size() - 1;
    if (!isActive(status())) {
      skipped_ = 0;
      in_catch_ = false;
    }
    setStatus(Status::Running);
    if (!in_catch_) {
      while (current_ < tries) {
        const Status s = children_[current_]->executeTick();
        if (s == Status::Running) return s;
        if (s == Status::Failure) {
          resetChildren();
          current_ = 0;
          in_catch_ = true;
          break;
        }
        if (s == Status::Skipped) ++skipped_;
        ++current_;
      }
      if (!in_catch_) {
        const bool all_skipped = skipped_ == tries;
        resetChildren();
        current_ = 0;
        skipped_ = 0;
        return all_skipped ? Status::Skipped : Status::Success;
      }
    }
    if (children_.back()->executeTick() == Status::Running) return Status::Running;
    resetChildren();
    current_ = 0;
    in_catch_ = false;
    return Status::Failure;
  }
  void halt() override {
    if (catch_on_halt_.get() && !in_catch_ && isActive(status())) {
      for (std::size_t i = 0; i + 1 < children_.size(); ++i) haltChild(i);
      if (children_.back()->executeTick() == Status::Running) haltChild(children_.size() - 1);
    }
    current_ = 0;
    skipped_ = 0;
    in_catch_ = false;
    ControlNode::halt();
  }

 private:
  Input<bool> catch_on_halt_;
  std::size_t current_ = 0;
  std::size_t skipped_ = 0;
  bool in_catch_ = false;
};

class IfThenElse : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override {
    setStatus(Status::Running);
    if (branch_ == 0) {
      const Status condition = children_[0]->executeTick();
      if (condition == Status::Running) return condition;
      if (condition == Status::Skipped) fail("the condition (first child) returned SKIPPED");
      if (condition == Status::Success) {
        branch_ = 1;
      } else if (children_.size() == 3) {
        branch_ = 2;
      } else {
        return condition;  // FAILURE, the condition child keeps its status (as BT.CPP does)
      }
    }
    const Status s = children_[branch_]->executeTick();
    if (s == Status::Running) return s;
    resetChildren();
    branch_ = 0;
    return s;
  }
  void halt() override {
    branch_ = 0;
    ControlNode::halt();
  }

 private:
  std::size_t branch_ = 0;
};

// The condition is ticked every time; switching branch halts the other one.
class WhileDoElse : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override {
    setStatus(Status::Running);
    const Status condition = children_[0]->executeTick();
    if (condition == Status::Running) return condition;
    if (condition == Status::Skipped) {
      resetChildren();  // BehaviorTree.CPP resets them, then fails (returning IDLE)
      fail("the condition (first child) returned SKIPPED");
    }
    Status s = Status::Failure;
    if (condition == Status::Success) {
      if (children_.size() == 3) haltChild(2);
      s = children_[1]->executeTick();
    } else if (children_.size() == 3) {
      haltChild(1);
      s = children_[2]->executeTick();
    }
    if (s == Status::Running) return s;
    resetChildren();
    return s;
  }
};

NodeManifest twoOrThree(NodeManifest m) {
  m.min_children = 2;
  m.max_children = 3;
  return m;
}

NodeManifest atLeastTwo(NodeManifest m) {
  m.min_children = 2;
  return m;
}

}  // namespace

void registerControlNodes(Factory& f) {
  addBuiltin<Sequence>(
      f, builtinManifest<Sequence>("Sequence", {}, "Ticks the children in order until one fails."));
  addBuiltin<SequenceWithMemory>(
      f, builtinManifest<SequenceWithMemory>(
             "SequenceWithMemory", {},
             "A Sequence that, after a failure, resumes at the child that failed."));
  addBuiltin<ReactiveSequence>(
      f, builtinManifest<ReactiveSequence>(
             "ReactiveSequence", {},
             "Re-ticks every child from the first on each tick; a failure halts the running one."));
  addBuiltin<Fallback>(f, builtinManifest<Fallback>(
                              "Fallback", {}, "Ticks the children in order until one succeeds."));
  addBuiltin<ReactiveFallback>(
      f, builtinManifest<ReactiveFallback>(
             "ReactiveFallback", {},
             "Re-ticks every child from the first on each tick; a success halts the running one."));
  addBuiltin<Parallel>(
      f, builtinManifest<Parallel>(
             "Parallel",
             {InputPort<int>("success_count", -1,
                             "successes needed to succeed; negative counts from the number of "
                             "children (-1: all)"),
              InputPort<int>("failure_count", 1,
                             "failures needed to fail; negative counts from the number of "
                             "children")},
             "Ticks all children each tick until enough succeed or fail."));
  addBuiltin<AsyncSequence>(
      f, builtinManifest<AsyncSequence>(
             "AsyncSequence", {},
             "A Sequence that returns RUNNING after each child that succeeds at once."));
  addBuiltin<AsyncFallback>(
      f, builtinManifest<AsyncFallback>(
             "AsyncFallback", {},
             "A Fallback that returns RUNNING after each child that fails at once."));
  addBuiltin<ParallelAll>(
      f, builtinManifest<ParallelAll>(
             "ParallelAll",
             {InputPort<int>("max_failures", 1,
                             "failures that make it fail; negative counts from the number of "
                             "children")},
             "Ticks all children until every one has completed."));
  addBuiltin<TryCatch>(
      f, atLeastTwo(builtinManifest<TryCatch>(
             "TryCatch",
             {InputPort<bool>("catch_on_halt", false,
                              "also run the last child when the node is halted in the try block")},
             "Runs the children but the last as a Sequence; on a failure runs the last one, "
             "then fails.")));
  addBuiltin<IfThenElse>(
      f, twoOrThree(builtinManifest<IfThenElse>(
             "IfThenElse", {},
             "If the first child succeeds tick the second, else the third (or fail).")));
  addBuiltin<WhileDoElse>(
      f, twoOrThree(builtinManifest<WhileDoElse>(
             "WhileDoElse", {},
             "Ticks the first child every tick: the second runs while it succeeds, the third "
             "while it fails.")));
}

}  // namespace vsss::bt::detail
