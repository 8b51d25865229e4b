#include "vsss/bt/testing.h"

#include <ostream>

namespace vsss::bt {

MockSpec parseMockSpec(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw TreeError("--mock '" + std::string(text) +
                    "': expected ID=STATUSES, e.g. IsBallNear=S,F,R");
  }
  MockSpec spec;
  spec.id = std::string(text.substr(0, eq));
  std::string_view rest = text.substr(eq + 1);
  while (true) {
    const auto comma = rest.find(',');
    const std::string_view item = rest.substr(0, comma);
    const auto status = parseStatus(item);
    if (!status || *status == Status::Idle) {
      throw TreeError("--mock '" + std::string(text) + "': '" + std::string(item) +
                      "' is not a status (S, F, R, K or SUCCESS, FAILURE, RUNNING, SKIPPED)");
    }
    spec.statuses.push_back(*status);
    if (comma == std::string_view::npos) break;
    rest.remove_prefix(comma + 1);
  }
  return spec;
}

MockNode::MockNode(const std::string& name, const NodeConfig& config, std::vector<Status> statuses)
    : ActionNode(name, config), statuses_(std::move(statuses)) {}

Status MockNode::tick() {
  const Status s = statuses_[std::min(ticks_, statuses_.size() - 1)];
  ++ticks_;
  return s;
}

void addMock(Factory& factory, const MockSpec& spec) {
  if (spec.statuses.empty()) throw TreeError("--mock " + spec.id + ": no statuses");
  factory.substitute(
      spec.id, [statuses = spec.statuses](const std::string& name, const NodeConfig& config) {
        return std::unique_ptr<TreeNode>(std::make_unique<MockNode>(name, config, statuses));
      });
}

namespace {

class PlaceholderLeaf : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  Status tick() override { fail("has no implementation (only declared in <TreeNodesModel>)"); }
};

class PlaceholderControl : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  Status tick() override { fail("has no implementation (only declared in <TreeNodesModel>)"); }
};

class PlaceholderDecorator : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  Status tick() override { fail("has no implementation (only declared in <TreeNodesModel>)"); }
};

template <class T>
NodeBuilder placeholder() {
  return [](const std::string& name, const NodeConfig& config) {
    return std::unique_ptr<TreeNode>(std::make_unique<T>(name, config));
  };
}

}  // namespace

std::vector<std::string> addPlaceholders(Factory& factory) {
  std::vector<std::string> ids;
  for (const NodeManifest* m : factory.declaredOnlyModels()) {
    NodeManifest copy = *m;
    if (copy.kind == NodeKind::Control) {
      factory.registerBuilder(std::move(copy), placeholder<PlaceholderControl>());
    } else if (copy.kind == NodeKind::Decorator) {
      factory.registerBuilder(std::move(copy), placeholder<PlaceholderDecorator>());
    } else {
      factory.registerBuilder(std::move(copy), placeholder<PlaceholderLeaf>());
    }
    ids.push_back(m->id);
  }
  return ids;
}

std::pair<std::string, std::string> parseKeyValue(std::string_view text, std::string_view what) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw TreeError(std::string(what) + " '" + std::string(text) + "': expected KEY=VALUE");
  }
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

void setFromText(Blackboard& blackboard, std::string_view key, std::string_view text) {
  Entry& e = blackboard.entry(key);
  if (e.type() != Type::Any) {
    e.assignText(text);
  } else {
    e.assign(inferValue(text, &blackboard.enums()));
  }
}

void TraceWriter::onTransition(const Transition& transition) {
  out_ << formatTransition(transition) << '\n';
}

Status runTraced(Tree& tree, int ticks, double dt_ms, std::ostream& out, TickMode mode) {
  TraceWriter writer(out);
  tree.addObserver(writer);
  Status last = Status::Idle;
  for (int i = 0; i < ticks; ++i) {
    last = tree.tick(dt_ms, mode);
    out << tree.tickCount() << " root " << toString(last) << '\n';
  }
  tree.removeObserver(writer);
  return last;
}

}  // namespace vsss::bt
