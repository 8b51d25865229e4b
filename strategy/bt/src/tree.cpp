#include "vsss/bt/tree.h"

#include <cmath>

#include "tree_data.h"

namespace vsss::bt {

Tree::Tree() = default;
Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&&) noexcept = default;
Tree::~Tree() = default;

namespace {
detail::TreeData& data(const std::unique_ptr<detail::TreeData>& d) {
  if (d == nullptr) throw TreeError("the tree is empty (default-constructed or moved from)");
  return *d;
}
}  // namespace

std::string_view toString(TickMode mode) {
  switch (mode) {
    case TickMode::ExactlyOnce:
      return "exactly-once";
    case TickMode::Once:
      return "once";
    case TickMode::WhileRunning:
      return "while-running";
  }
  return "?";
}

std::optional<TickMode> parseTickMode(std::string_view text) {
  for (TickMode m : {TickMode::ExactlyOnce, TickMode::Once, TickMode::WhileRunning}) {
    if (text == toString(m)) return m;
  }
  return std::nullopt;
}

// The loop of BehaviorTree.CPP's Tree::tickRoot, on the simulated clock: a "sleep" between the
// ticks of WhileRunning advances the clock by dt and consumes the wake-up signal.
Status Tree::tick(double dt_ms, TickMode mode) {
  detail::TreeData& d = data(d_);
  if (!(dt_ms >= 0.0) || !std::isfinite(dt_ms)) {
    throw TreeError("tick: dt must be a finite number of milliseconds >= 0");
  }
  TickContext& c = *d.context;
  TreeNode& r = *d.nodes.front();
  ++c.tick;
  std::uint64_t root_ticks = 0;
  auto tickRoot = [&] {
    if (++root_ticks > kMaxRootTicksPerCall) {
      throw TreeError("tick (" + std::string(toString(mode)) +
                      "): the root is still RUNNING after " + std::to_string(kMaxRootTicksPerCall) +
                      " root ticks in one call (a Repeat or RetryUntilSuccessful whose "
                      "child completes at once?)");
    }
    return r.executeTick();
  };
  c.now_ms += dt_ms;
  Status s = tickRoot();
  while (true) {
    while (mode != TickMode::ExactlyOnce && s == Status::Running && c.wake_up) {
      c.wake_up = false;
      s = tickRoot();
    }
    if (isCompleted(s)) r.resetStatus();
    if (mode != TickMode::WhileRunning || s != Status::Running) return s;
    c.wake_up = false;
    c.now_ms += dt_ms;
    s = tickRoot();
  }
}

void Tree::halt() {
  detail::TreeData& d = data(d_);
  d.nodes.front()->haltNode();
  for (TreeNode* n : d.nodes) n->resetStatus();
}

TreeNode& Tree::root() const {
  return *data(d_).nodes.front();
}
Blackboard& Tree::blackboard() const {
  return *data(d_).blackboards.front();
}
const std::string& Tree::id() const {
  return data(d_).id;
}
double Tree::nowMs() const {
  return data(d_).context->now_ms;
}
std::uint64_t Tree::tickCount() const {
  return data(d_).context->tick;
}
const std::vector<TreeNode*>& Tree::nodes() const {
  return data(d_).nodes;
}
const std::vector<SubtreeInstance>& Tree::subtrees() const {
  return data(d_).subtrees;
}

TreeNode* Tree::findNode(std::string_view path_or_name) const {
  TreeNode* by_name = nullptr;
  int named = 0;
  for (TreeNode* n : data(d_).nodes) {
    if (n->path() == path_or_name) return n;
    if (n->name() == path_or_name) {
      by_name = n;
      ++named;
    }
  }
  return named == 1 ? by_name : nullptr;
}

void Tree::addObserver(TreeObserver& observer) {
  data(d_).context->attach(observer);
}
void Tree::removeObserver(TreeObserver& observer) {
  data(d_).context->detach(observer);
}

namespace {

void dumpNode(const TreeNode& n, int depth, const DumpOptions& options, std::string& out) {
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
  if (n.kind() == NodeKind::SubTree) out += "SubTree ";
  out += n.id();
  if (n.name() != n.id()) out += " \"" + n.name() + "\"";
  if (options.ports) {
    for (const auto& b : n.ports()) {
      // Only what the XML gives: not defaults, not unset ports (whose text has no data).
      if (!b.defaulted && b.text.data() != nullptr)
        out += " " + b.info->name + "=\"" + std::string(b.text) + "\"";
    }
  }
  if (options.status) {
    out += " [";
    out += toString(n.status());
    out += "]";
  }
  out += "\n";
  for (const TreeNode* c : n.children()) dumpNode(*c, depth + 1, options, out);
}

}  // namespace

std::string Tree::dump(const DumpOptions& options) const {
  std::string out;
  dumpNode(root(), 0, options, out);
  return out;
}

std::vector<const TreeNode*> Tree::activeNodes() const {
  std::vector<const TreeNode*> out;
  const std::uint64_t tick = tickCount();
  const TreeNode* n = &root();
  if (tick == 0 || n->lastTick() != tick) return out;
  while (n != nullptr) {
    out.push_back(n);
    const TreeNode* next = nullptr;
    for (const TreeNode* c : n->children()) {
      if (c->lastTick() == tick && (next == nullptr || c->lastSequence() > next->lastSequence())) {
        next = c;
      }
    }
    n = next;
  }
  return out;
}

namespace {

// A named node by its name; an anonymous one by the last step of its path (its type, and its index
// among siblings of the same type), so that two anonymous Sequences of one Fallback differ.
std::string pathLabel(const TreeNode& n) {
  if (n.name() != n.id()) return n.name();
  const std::string& path = n.path();
  return path.substr(path.rfind('/') + 1);
}

}  // namespace

std::string Tree::activePath() const {
  const auto chain = activeNodes();
  if (chain.empty()) return {};
  std::string out;
  for (const TreeNode* n : chain) out += (out.empty() ? "" : " > ") + pathLabel(*n);
  out += ": ";
  out += toString(chain.back()->lastResult());
  return out;
}

}  // namespace vsss::bt
