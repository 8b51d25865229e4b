#pragma once
// A tree instance: its nodes, blackboards and simulated clock. Made by Factory::createTree.
//
//   vsss::bt::Tree tree = factory.createTree("Coach");
//   tree.blackboard().set("team_state", TeamState::attacking);
//   for (...) tree.tick(1000.0 / 60.0);  // once per control tick, dt in ms
//
// Ticking is single-threaded and allocation-free for the built-in nodes; separate trees share
// nothing mutable and may be ticked in parallel threads.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vsss/bt/blackboard.h"
#include "vsss/bt/observer.h"
#include "vsss/bt/status.h"
#include "vsss/bt/tree_node.h"

namespace vsss::bt {

namespace detail {
struct TreeData;
class TreeBuilder;
}  // namespace detail

struct DumpOptions {
  bool status = true;  // " [RUNNING]" after each node
  bool ports = false;  // the node's attributes as written in the XML
};

// One instantiated BehaviorTree: the main one or a SubTree's (for the Groot2 log).
struct SubtreeInstance {
  std::string tree_id;
  std::string instance_path;  // BehaviorTree.CPP's: "" for the main tree, "A::3/B" below
  const TreeNode* root = nullptr;
};

// The three ways BehaviorTree.CPP ticks a tree (docs/BT.md, "Ticking").
enum class TickMode : std::uint8_t {
  ExactlyOnce,   // one root tick; a wake-up signal stays pending (the default)
  Once,          // one root tick, then again at once while RUNNING and woken up
  WhileRunning,  // like Once, and again (dt later) until the root completes
};
std::string_view toString(TickMode mode);  // "exactly-once", "once", "while-running"
std::optional<TickMode> parseTickMode(std::string_view text);

// tickOnce and tickWhileRunning stop with a TreeError after this many root ticks in one call:
// BehaviorTree.CPP would loop forever on a Repeat num_cycles="-1" whose child succeeds at once.
inline constexpr std::uint64_t kMaxRootTicksPerCall = 100000;

class Tree {
 public:
  Tree();
  Tree(Tree&&) noexcept;
  Tree& operator=(Tree&&) noexcept;
  ~Tree();

  // Advances the clock by dt_ms (>= 0), ticks the root once and returns its status
  // (BehaviorTree.CPP's tickExactlyOnce). When the root completes, its status goes back to IDLE
  // so that the next tick starts over.
  Status tick(double dt_ms = 0.0) { return tick(dt_ms, TickMode::ExactlyOnce); }
  // In `mode`: Once re-ticks (same clock) while the root is RUNNING after a wake-up signal;
  // WhileRunning also advances the clock by dt_ms and ticks again while the root is RUNNING.
  // Each call counts as one tick (tickCount(), Transition::tick).
  Status tick(double dt_ms, TickMode mode);
  // Halts every running node (their statuses become IDLE).
  void halt();

  TreeNode& root() const;
  Blackboard& blackboard() const;  // the root blackboard
  const std::string& id() const;   // the BehaviorTree ID it was created from
  double nowMs() const;
  std::uint64_t tickCount() const;

  // Every node in depth-first order; nodes()[i]->uid() == i + 1.
  const std::vector<TreeNode*>& nodes() const;
  // By path ("Seq/Fallback/Check"), or by name when exactly one node has it; else nullptr.
  TreeNode* findNode(std::string_view path_or_name) const;
  const std::vector<SubtreeInstance>& subtrees() const;

  // The observer must stay alive while attached (its destructor detaches it).
  void addObserver(TreeObserver& observer);
  void removeObserver(TreeObserver& observer);

  // One line per node, indented by depth: `ID "name" [STATUS]`.
  std::string dump(const DumpOptions& options = {}) const;
  // The chain of nodes the last tick went through, from the root to the last node ticked:
  // "Coach > RolesSwapper > Fallback > DefendSwap: SUCCESS". Empty before the first tick.
  std::string activePath() const;
  std::vector<const TreeNode*> activeNodes() const;

 private:
  friend class detail::TreeBuilder;
  std::unique_ptr<detail::TreeData> d_;
};

}  // namespace vsss::bt
