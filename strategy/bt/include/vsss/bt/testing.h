#pragma once
// Running a tree alone: scripted (mock) leaves, placeholders for nodes that are only declared in a
// <TreeNodesModel>, blackboard values given as text, and the transition trace of `vsss bt run`.
#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vsss/bt/factory.h"
#include "vsss/bt/observer.h"
#include "vsss/bt/tree.h"
#include "vsss/bt/tree_node.h"

namespace vsss::bt {

// "ID=S,F,R": the k-th tick of each node instance with that ID returns the k-th status, then the
// last one again. Letters S, F, R (also K for SKIPPED) or full status names.
struct MockSpec {
  std::string id;
  std::vector<Status> statuses;
};
MockSpec parseMockSpec(std::string_view text);  // throws TreeError

// A scripted leaf.
class MockNode : public ActionNode {
 public:
  MockNode(const std::string& name, const NodeConfig& config, std::vector<Status> statuses);
  std::size_t ticks() const { return ticks_; }

 protected:
  Status tick() override;

 private:
  std::vector<Status> statuses_;
  std::size_t ticks_ = 0;
};

// Makes every node with the spec's ID (a node ID or a SubTree ID) a MockNode.
void addMock(Factory& factory, const MockSpec& spec);

// Registers a placeholder for each node that a <TreeNodesModel> declares and nothing implements,
// so that a tree can be loaded and checked without the C++ nodes. A placeholder fails when
// ticked. Returns the IDs.
std::vector<std::string> addPlaceholders(Factory& factory);

// "key=value" -> {key, value}; throws TreeError without '='.
std::pair<std::string, std::string> parseKeyValue(std::string_view text, std::string_view what);

// Writes `text` into the entry: converted to its type when one is fixed, else inferred
// (true/false, integer, number, enum value name, string).
void setFromText(Blackboard& blackboard, std::string_view key, std::string_view text);

// Writes formatTransition() lines as they happen, and "TICK root STATUS" after each tick.
class TraceWriter : public TreeObserver {
 public:
  explicit TraceWriter(std::ostream& out) : out_(out) {}
  void onTransition(const Transition& transition) override;

 private:
  std::ostream& out_;
};

// Ticks `tree` `ticks` times (Tree::tick(dt_ms, mode)), printing the trace; returns the last
// status.
Status runTraced(Tree& tree, int ticks, double dt_ms, std::ostream& out,
                 TickMode mode = TickMode::ExactlyOnce);

}  // namespace vsss::bt
