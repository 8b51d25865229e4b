#pragma once
// Tree nodes: the base class, the leaf/control/decorator bases and the typed port handles.
//
// A node class:
//   class IsBallNear : public vsss::bt::ConditionNode {
//    public:
//     IsBallNear(const std::string& name, const NodeConfig& config, Coach* coach)
//         : ConditionNode(name, config), coach_(coach), radius_(input<double>("radius")) {}
//     static PortsList providedPorts() { return {InputPort<double>("radius", 0.1, "m")}; }
//     Status tick() override { return coach_->ballDistance() < radius_.get() ? ... ; }
//    private:
//     Coach* coach_;
//     Input<double> radius_;  // resolved at load time: no lookup while ticking
//   };
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vsss/bt/blackboard.h"
#include "vsss/bt/error.h"
#include "vsss/bt/observer.h"
#include "vsss/bt/ports.h"
#include "vsss/bt/status.h"
#include "vsss/bt/value.h"

namespace vsss::bt {

namespace detail {
struct XmlElement;
class TreeBuilder;
struct Conditions;
}  // namespace detail

class TreeNode;

// How a declared port is connected in the XML. Made by the loader.
struct PortBinding {
  const PortInfo* info = nullptr;
  std::string_view text;                // as written (or the default); empty when not given
  Value literal;                        // the converted literal or default
  Entry* entry = nullptr;               // the blackboard entry of a {key}
  const EnumInfo* enum_info = nullptr;  // for enum ports
  bool defaulted = false;               // `text` is the port's default, not in the XML

  bool connected() const { return entry != nullptr || !isEmpty(literal); }
  const Value* value() const { return entry != nullptr ? &entry->value() : &literal; }
};

// Everything a node constructor gets besides its name.
struct NodeConfig {
  Blackboard* blackboard = nullptr;
  TickContext* context = nullptr;
  const NodeManifest* manifest = nullptr;
  const detail::XmlElement* element = nullptr;
  std::vector<PortBinding> ports;  // one per declared port, in declaration order
  std::string path;
  std::uint16_t uid = 0;
};

// Reads an input port. The value pointer is resolved at load time; get() converts only when the
// port is untyped (AnyType) or read as a different C++ type than declared.
template <class T>
class Input {
 public:
  Input() = default;
  bool hasValue() const { return value_ != nullptr && !isEmpty(*value_); }
  T get() const;
  std::optional<T> tryGet() const {
    if (!hasValue()) return std::nullopt;
    return get();
  }

 private:
  friend class TreeNode;
  Input(const TreeNode* node, const PortBinding* binding)
      : node_(node), binding_(binding), value_(binding->value()) {}
  T slowGet() const;

  const TreeNode* node_ = nullptr;
  const PortBinding* binding_ = nullptr;
  const Value* value_ = nullptr;
};

// Writes an output port; a port left unconnected in the XML ignores writes.
template <class T>
class Output {
 public:
  Output() = default;
  bool connected() const { return entry_ != nullptr; }
  void set(const T& value) const;

 private:
  friend class TreeNode;
  Output(const TreeNode* node, const PortBinding* binding, const EnumInfo* info)
      : node_(node), entry_(binding->entry), port_(&binding->info->name), info_(info) {}

  const TreeNode* node_ = nullptr;
  Entry* entry_ = nullptr;
  const std::string* port_ = nullptr;
  const EnumInfo* info_ = nullptr;
};

class TreeNode {
 public:
  TreeNode(std::string name, const NodeConfig& config);
  virtual ~TreeNode();
  TreeNode(const TreeNode&) = delete;
  TreeNode& operator=(const TreeNode&) = delete;

  // Evaluates the preconditions, calls tick(), runs the postconditions and records the status
  // (a SKIPPED result leaves the status as it was, as in BehaviorTree.CPP).
  Status executeTick();
  // Interrupts a running node: halt(), then the _onHalted script.
  void haltNode();
  void resetStatus() { setStatus(Status::Idle); }

  Status status() const { return status_; }
  // What the last executeTick returned, and in which Tree::tick (0: never ticked).
  Status lastResult() const { return last_result_; }
  std::uint64_t lastTick() const { return last_tick_; }
  std::uint64_t lastSequence() const { return last_sequence_; }

  const std::string& name() const { return name_; }
  // Registration ID ("Sequence", "MyAction"); for a SubTree node, the subtree's ID.
  const std::string& id() const;
  virtual NodeKind kind() const = 0;
  // Names from the root, '/'-separated; a name shared by siblings gets its child index: "a[1]".
  const std::string& path() const { return path_; }
  std::uint16_t uid() const { return uid_; }  // 1 for the root, in depth-first order
  const std::string& file() const;
  int line() const;
  // "node 'name' (ID Foo)", as error messages name nodes.
  std::string describe() const;

  virtual std::span<TreeNode* const> children() const { return {}; }
  const std::vector<PortBinding>& ports() const { return ports_; }
  const PortBinding* port(std::string_view port_name) const;
  Blackboard& blackboard() const { return *blackboard_; }
  double nowMs() const { return context_->now_ms; }
  std::uint64_t tickCount() const { return context_->tick; }

  // Typed port handles, to take in the constructor. Throw TreeError when the port is not
  // declared or is declared with another type.
  template <class T>
  Input<T> input(std::string_view port_name) const {
    return Input<T>(this, &bindingFor(port_name, typeFor<T>(), false));
  }
  template <class T>
  Output<T> output(std::string_view port_name) const {
    const PortBinding& b = bindingFor(port_name, typeFor<T>(), true);
    return Output<T>(this, &b, outputEnum<T>(b));
  }
  // One-off access by name (a lookup per call; fine outside hot paths).
  template <class T>
  T getInput(std::string_view port_name) const {
    return input<T>(port_name).get();
  }
  template <class T>
  std::optional<T> tryGetInput(std::string_view port_name) const {
    return input<T>(port_name).tryGet();
  }
  template <class T>
  void setOutput(std::string_view port_name, const T& value) const {
    output<T>(port_name).set(value);
  }

  // Throws a TreeError that names this node, its file and line.
  [[noreturn]] void fail(const std::string& detail) const;
  // Called once by the loader when the node's children are attached: a place to check them.
  virtual void onLoaded() {}
  // Writes `v` into `entry`, naming this node and `port_name` if it does not convert.
  void write(Entry& entry, Value v, std::string_view port_name) const;

 protected:
  virtual Status tick() = 0;
  // Default: back to IDLE. Controls and decorators also halt their children.
  virtual void halt() { resetStatus(); }
  void setStatus(Status status);
  // Asks Tree::tickOnce (and tickWhileRunning) to tick the tree again at once; tickExactlyOnce
  // leaves the signal pending. Yielding nodes call it before returning RUNNING.
  void emitWakeUpSignal() const { context_->wake_up = true; }

 private:
  friend class detail::TreeBuilder;
  const PortBinding& bindingFor(std::string_view port_name, Type type, bool output) const;
  template <class T>
  const EnumInfo* outputEnum(const PortBinding& b) const {
    if constexpr (std::is_enum_v<detail::Bare<T>>) {
      if (b.enum_info != nullptr) return b.enum_info;
      const EnumInfo* info = blackboard_->enums().byType(typeid(detail::Bare<T>));
      if (info == nullptr) fail("port '" + b.info->name + "': enum type is not registered");
      return info;
    } else {
      return nullptr;
    }
  }
  Status checkPreconditions(bool& decided);
  void runPostconditions(Status result);
  void runScript(int index, const char* attribute);

  std::string name_;
  std::string path_;
  Blackboard* blackboard_;
  TickContext* context_;
  const NodeManifest* manifest_;
  const detail::XmlElement* element_;
  std::vector<PortBinding> ports_;
  std::unique_ptr<detail::Conditions> conditions_;  // null when there are no pre/postconditions
  std::uint64_t last_tick_ = 0;
  std::uint64_t last_sequence_ = 0;
  std::uint16_t uid_;
  Status status_ = Status::Idle;
  Status last_result_ = Status::Idle;
};

// A leaf that acts. tick() may return RUNNING; a halted action goes back to IDLE.
class ActionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Action;
  NodeKind kind() const override { return kKind; }
};

// A leaf that checks; by convention it returns SUCCESS or FAILURE only.
class ConditionNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Condition;
  NodeKind kind() const override { return kKind; }
};

// An action with a start, a running phase and a halt hook (BehaviorTree.CPP's
// StatefulActionNode): onStart() on the first tick, onRunning() while RUNNING, onHalted() when
// interrupted while RUNNING.
class StatefulActionNode : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  virtual Status onStart() = 0;
  virtual Status onRunning() = 0;
  virtual void onHalted() {}
  Status tick() final;
  void halt() override;
};

class ControlNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Control;
  NodeKind kind() const override { return kKind; }
  std::span<TreeNode* const> children() const override { return children_; }
  void addChild(TreeNode* child) { children_.push_back(child); }
  std::size_t childrenCount() const { return children_.size(); }

 protected:
  void halt() override;
  // Halts child i if it is RUNNING, then sets it IDLE.
  void haltChild(std::size_t i);
  // haltChild for every child.
  void resetChildren();

  std::vector<TreeNode*> children_;
};

class DecoratorNode : public TreeNode {
 public:
  using TreeNode::TreeNode;
  static constexpr NodeKind kKind = NodeKind::Decorator;
  NodeKind kind() const override { return kKind; }
  std::span<TreeNode* const> children() const override { return {&child_, child_ ? 1u : 0u}; }
  void setChild(TreeNode* child) { child_ = child; }
  TreeNode* child() const { return child_; }

 protected:
  void halt() override;
  // Halts the child if it is RUNNING, then sets it IDLE.
  void resetChild();

  TreeNode* child_ = nullptr;
};

// The tick function of a lambda-registered leaf. The node gives access to ports and blackboard.
using SimpleTick = std::function<Status(TreeNode&)>;

// Like BehaviorTree.CPP's SimpleActionNode, it is set RUNNING before the function is called, so
// that each tick from IDLE shows IDLE -> RUNNING -> result.
class SimpleActionNode : public ActionNode {
 public:
  SimpleActionNode(const std::string& name, const NodeConfig& config, SimpleTick fn)
      : ActionNode(name, config), fn_(std::move(fn)) {}

 protected:
  Status tick() override {
    Status previous = status();
    if (previous == Status::Idle) {
      setStatus(Status::Running);
      previous = Status::Running;
    }
    const Status result = fn_(*this);
    if (result != previous) setStatus(result);  // SKIPPED too, as BehaviorTree.CPP does
    return result;
  }

 private:
  SimpleTick fn_;
};

class SimpleConditionNode : public ConditionNode {
 public:
  SimpleConditionNode(const std::string& name, const NodeConfig& config, SimpleTick fn)
      : ConditionNode(name, config), fn_(std::move(fn)) {}

 protected:
  Status tick() override { return fn_(*this); }

 private:
  SimpleTick fn_;
};

template <class T>
T Input<T>::get() const {
  using U = detail::Bare<T>;
  if (value_ != nullptr) {
    if constexpr (std::is_same_v<U, bool>) {
      if (const auto* p = std::get_if<bool>(value_)) return *p;
    } else if constexpr (std::is_enum_v<U>) {
      if (const auto* p = std::get_if<EnumValue>(value_)) return static_cast<U>(p->value);
    } else if constexpr (std::is_integral_v<U>) {
      if (const auto* p = std::get_if<std::int64_t>(value_)) {
        if (std::in_range<U>(*p)) return static_cast<U>(*p);
      }
    } else if constexpr (std::is_floating_point_v<U>) {
      if (const auto* p = std::get_if<double>(value_)) return static_cast<U>(*p);
    }
  }
  return slowGet();
}

template <class T>
T Input<T>::slowGet() const {
  const std::string& port_name = binding_->info->name;
  if (!hasValue()) {
    if (binding_->entry != nullptr) {
      node_->fail("port '" + port_name + "': blackboard entry '" + binding_->entry->key() +
                  "' has no value");
    }
    node_->fail("port '" + port_name + "' has no value");
  }
  const EnumInfo* info = binding_->enum_info;
  if constexpr (std::is_enum_v<detail::Bare<T>>) {
    if (info == nullptr) info = node_->blackboard().enums().byType(typeid(detail::Bare<T>));
  }
  try {
    return valueAs<T>(*value_, info);
  } catch (const std::invalid_argument& e) {
    node_->fail("port '" + port_name + "': " + e.what());
  }
}

template <class T>
void Output<T>::set(const T& value) const {
  if (entry_ == nullptr) return;
  node_->write(*entry_, makeValue(value, info_), *port_);
}

}  // namespace vsss::bt
