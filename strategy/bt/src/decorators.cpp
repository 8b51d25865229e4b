// Decorators and the SubTree node, with BehaviorTree.CPP 4.x semantics. Delay and Timeout run on
// the tree's simulated clock.
#include "builtins.h"

namespace vsss::bt::detail {

Status SubTreeNode::tick() {
  if (status() == Status::Idle) setStatus(Status::Running);
  const Status s = child_->executeTick();
  if (isCompleted(s)) resetChild();
  return s;
}

namespace {

class Inverter : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override {
    setStatus(Status::Running);
    const Status s = child_->executeTick();
    if (s == Status::Success || s == Status::Failure) {
      resetChild();
      return s == Status::Success ? Status::Failure : Status::Success;
    }
    return s;
  }
};

// ForceSuccess / ForceFailure: a completed child gives `Forced`.
template <Status Forced>
class Force : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override {
    setStatus(Status::Running);
    const Status s = child_->executeTick();
    if (isCompleted(s)) {
      resetChild();
      return Forced;
    }
    return s;
  }
};

// Re-ticks a succeeding child until it has succeeded num_cycles times (-1: forever). A child
// that succeeds at once (it was IDLE) while cycles remain makes it yield: wake-up signal and
// RUNNING, so one tickExactlyOnce ticks the child at most twice whatever num_cycles is.
class Repeat : public DecoratorNode {
 public:
  Repeat(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config), cycles_(input<int>("num_cycles")) {}

 protected:
  Status tick() override {
    const int cycles = cycles_.get();
    bool more = count_ < cycles || cycles == -1;
    setStatus(Status::Running);
    while (more) {
      const Status before = child_->status();
      const Status s = child_->executeTick();
      if (s == Status::Success) {
        ++count_;
        more = count_ < cycles || cycles == -1;
        resetChild();
        if (before == Status::Idle && more) {
          emitWakeUpSignal();
          return Status::Running;
        }
      } else if (s == Status::Failure) {
        count_ = 0;
        resetChild();
        return s;
      } else {
        if (s == Status::Skipped) resetChild();  // the count is kept
        return s;
      }
    }
    count_ = 0;
    return Status::Success;
  }
  void halt() override {
    count_ = 0;
    DecoratorNode::halt();
  }

 private:
  Input<int> cycles_;
  std::int64_t count_ = 0;
};

// Re-ticks a failing child up to num_attempts times (-1: forever); yields like Repeat on a
// child that fails at once while attempts remain.
class RetryUntilSuccessful : public DecoratorNode {
 public:
  RetryUntilSuccessful(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config), attempts_(input<int>("num_attempts")) {}

 protected:
  Status tick() override {
    int attempts = attempts_.get();
    bool more = tries_ < attempts || attempts == -1;
    setStatus(Status::Running);
    while (more) {
      const Status before = child_->status();
      const Status s = child_->executeTick();
      if (s == Status::Success) {
        tries_ = 0;
        resetChild();
        return s;
      }
      if (s != Status::Failure) {
        if (s == Status::Skipped) resetChild();
        return s;
      }
      ++tries_;
      attempts = attempts_.get();  // the child may have changed it
      more = tries_ < attempts || attempts == -1;
      resetChild();
      if (before == Status::Idle && more) {
        emitWakeUpSignal();
        return Status::Running;
      }
    }
    tries_ = 0;
    return Status::Failure;
  }
  void halt() override {
    tries_ = 0;
    DecoratorNode::halt();
  }

 private:
  Input<int> attempts_;
  std::int64_t tries_ = 0;
};

class KeepRunningUntilFailure : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override {
    setStatus(Status::Running);
    const Status s = child_->executeTick();
    if (s == Status::Failure) {
      resetChild();
      return s;
    }
    if (s == Status::Success) resetChild();
    return Status::Running;
  }
};

class RunOnce : public DecoratorNode {
 public:
  RunOnce(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config), then_skip_(input<bool>("then_skip")) {}

 protected:
  Status tick() override {
    if (done_) return then_skip_.get() ? Status::Skipped : result_;
    setStatus(Status::Running);
    const Status s = child_->executeTick();
    if (isCompleted(s)) {
      done_ = true;
      result_ = s;
      resetChild();
    }
    return s;
  }

 private:
  Input<bool> then_skip_;
  bool done_ = false;
  Status result_ = Status::Idle;
};

int nonNegative(const TreeNode& node, const Input<int>& port, const char* name) {
  const int v = port.get();
  if (v < 0) node.fail(std::string(name) + " must be >= 0, got " + std::to_string(v));
  return v;
}

// Ticks the child once delay_msec of simulated time have passed since the first tick.
class Delay : public DecoratorNode {
 public:
  Delay(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config), delay_(input<int>("delay_msec")) {
    if (delay_.hasValue() && port("delay_msec")->entry == nullptr) {
      nonNegative(*this, delay_, "delay_msec");
    }
  }

 protected:
  Status tick() override {
    const int delay = nonNegative(*this, delay_, "delay_msec");
    if (!started_) {
      started_ = true;
      start_ms_ = nowMs();
      setStatus(Status::Running);
    }
    if (nowMs() - start_ms_ < delay) return Status::Running;
    const Status s = child_->executeTick();
    if (isCompleted(s)) {
      started_ = false;
      resetChild();
    }
    return s;
  }
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 private:
  Input<int> delay_;
  bool started_ = false;
  double start_ms_ = 0.0;
};

// Fails (halting the child) when the child is still RUNNING msec of simulated time after the
// first tick; 0 never times out.
class Timeout : public DecoratorNode {
 public:
  Timeout(const std::string& name, const NodeConfig& config)
      : DecoratorNode(name, config), msec_(input<int>("msec")) {
    if (msec_.hasValue() && port("msec")->entry == nullptr) nonNegative(*this, msec_, "msec");
  }

 protected:
  Status tick() override {
    const int msec = nonNegative(*this, msec_, "msec");
    if (!started_) {
      started_ = true;
      start_ms_ = nowMs();
      setStatus(Status::Running);
    }
    if (msec > 0 && nowMs() - start_ms_ >= msec && child_->status() == Status::Running) {
      resetChild();
      started_ = false;
      return Status::Failure;
    }
    const Status s = child_->executeTick();
    if (isCompleted(s)) {
      started_ = false;
      resetChild();
    }
    return s;
  }
  void halt() override {
    started_ = false;
    DecoratorNode::halt();
  }

 private:
  Input<int> msec_;
  bool started_ = false;
  double start_ms_ = 0.0;
};

}  // namespace

void registerDecoratorNodes(Factory& f) {
  addBuiltin<Inverter>(
      f, builtinManifest<Inverter>("Inverter", {}, "SUCCESS becomes FAILURE and vice versa."));
  addBuiltin<Force<Status::Success>>(
      f, builtinManifest<Force<Status::Success>>("ForceSuccess", {},
                                                 "A completed child gives SUCCESS."));
  addBuiltin<Force<Status::Failure>>(
      f, builtinManifest<Force<Status::Failure>>("ForceFailure", {},
                                                 "A completed child gives FAILURE."));
  addBuiltin<Repeat>(
      f,
      builtinManifest<Repeat>(
          "Repeat",
          {InputPort<int>("num_cycles", "times to repeat a succeeding child; -1 repeats forever")},
          "Repeats the child while it succeeds; a failure stops it."));
  addBuiltin<RetryUntilSuccessful>(
      f, builtinManifest<RetryUntilSuccessful>(
             "RetryUntilSuccessful",
             {InputPort<int>("num_attempts", "attempts before giving up; -1 retries forever")},
             "Retries a failing child; a success stops it."));
  addBuiltin<KeepRunningUntilFailure>(
      f, builtinManifest<KeepRunningUntilFailure>(
             "KeepRunningUntilFailure", {},
             "RUNNING while the child succeeds or runs; FAILURE when it fails."));
  addBuiltin<RunOnce>(
      f, builtinManifest<RunOnce>(
             "RunOnce",
             {InputPort<bool>("then_skip", true,
                              "after the first completion: true skips the node, false repeats "
                              "the status it returned")},
             "Ticks the child until it completes once."));
  PortInfo delay = InputPort<unsigned>("delay_msec", "delay before ticking the child, ms");
  addBuiltin<Delay>(f, builtinManifest<Delay>("Delay", {delay},
                                              "Waits (simulated time) before ticking the child."));
  PortInfo msec = InputPort<unsigned>("msec", "time allowed to the child, ms; 0: no limit");
  addBuiltin<Timeout>(f, builtinManifest<Timeout>("Timeout", {msec},
                                                  "Halts the child and fails when it takes too "
                                                  "long (simulated time)."));
}

}  // namespace vsss::bt::detail
