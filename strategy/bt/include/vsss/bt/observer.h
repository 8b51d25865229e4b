#pragma once
// Status transitions and the observers that receive them, plus the per-tree tick context (the
// simulated clock) that nodes read.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vsss/bt/status.h"

namespace vsss::bt {

class TreeNode;
class TickContext;

// One change of a node's status. `node` lives as long as its Tree.
struct Transition {
  std::uint64_t tick = 0;  // 1 for the first Tree::tick; transitions before it have 0
  double time_ms = 0.0;    // simulated clock
  const TreeNode* node = nullptr;
  Status from = Status::Idle;
  Status to = Status::Idle;
};

// Receives every status transition of the trees it is attached to (Tree::addObserver), in the
// order they happen. Destroying an observer detaches it; destroying a tree first is fine too.
// An observer belongs to the thread that ticks its trees.
class TreeObserver {
 public:
  TreeObserver() = default;
  TreeObserver(const TreeObserver&) {}
  TreeObserver& operator=(const TreeObserver&) { return *this; }
  virtual ~TreeObserver();

  virtual void onTransition(const Transition& transition) = 0;

 private:
  friend class TickContext;
  std::vector<std::weak_ptr<TickContext>> attached_;
};

// Keeps the transitions it sees; with a capacity, only the most recent ones.
class TransitionRecorder : public TreeObserver {
 public:
  explicit TransitionRecorder(std::size_t capacity = 0);  // 0: keep all

  void onTransition(const Transition& transition) override;
  std::vector<Transition> transitions() const;  // oldest first
  std::size_t size() const { return ring_.size(); }
  std::uint64_t dropped() const { return dropped_; }  // forgotten because of the capacity
  void clear();

 private:
  std::size_t capacity_;
  std::vector<Transition> ring_;
  std::size_t next_ = 0;
  std::uint64_t dropped_ = 0;
};

// "TICK NAME FROM TO", the line format of `vsss bt run`.
std::string formatTransition(const Transition& transition);

// Clock and counters of one tree, shared by its nodes. Owned by the Tree.
class TickContext : public std::enable_shared_from_this<TickContext> {
 public:
  double now_ms = 0.0;
  std::uint64_t tick = 0;
  std::uint64_t sequence = 0;  // increments at every executeTick, orders ticks within a tick
  // BehaviorTree.CPP's wake-up signal: set by a node that yields (returns RUNNING to be
  // interruptible), consumed by Tree::tickOnce / tickWhileRunning, which then tick again at once.
  bool wake_up = false;

  bool observed() const { return !observers_.empty(); }
  void notify(const TreeNode& node, Status from, Status to) const;
  void attach(TreeObserver& observer);
  void detach(TreeObserver& observer);

 private:
  std::vector<TreeObserver*> observers_;
};

}  // namespace vsss::bt
