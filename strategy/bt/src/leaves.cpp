// Built-in leaves: AlwaysSuccess, AlwaysFailure, SetBlackboard, Script, ScriptCondition, Sleep.
#include <optional>

#include "builtins.h"
#include "vsss/bt/script.h"

namespace vsss::bt::detail {

namespace {

template <Status Result>
class Always : public ActionNode {
 public:
  using ActionNode::ActionNode;

 protected:
  Status tick() override { return Result; }
};

// output_key names the entry (a plain key, or {key}); value is a literal, converted to the
// entry's type, or {other} whose value is copied.
class SetBlackboard : public ActionNode {
 public:
  SetBlackboard(const std::string& name, const NodeConfig& config) : ActionNode(name, config) {
    const PortBinding& key = *port("output_key");
    target_ = key.entry != nullptr ? key.entry : &blackboard().entry(key.text);
    const PortBinding& value = *port("value");
    source_ = value.entry;
    if (source_ == nullptr) literal_ = std::string(value.text);
  }

 protected:
  Status tick() override {
    if (source_ != nullptr) {
      if (!source_->hasValue()) return Status::Failure;
      write(*target_, source_->value(), "value");
      return Status::Success;
    }
    // As BehaviorTree.CPP: it has no text converter for enums nor for entries a script made.
    if (target_->type() == Type::Enum || target_->scriptCreated()) refuseLiteral();
    // Converting the literal again only when the target's type changed keeps ticks cheap.
    if (!cached_ || cached_type_ != target_->type() || cached_enum_ != target_->enumInfo()) {
      if (target_->type() == Type::Any) {
        target_->assignText(literal_);
        return Status::Success;
      }
      try {
        cached_ = parseValue(literal_, target_->type(), target_->enumInfo());
      } catch (const std::invalid_argument& e) {
        fail("port 'value': blackboard entry '" + target_->key() + "': " + e.what());
      }
      cached_type_ = target_->type();
      cached_enum_ = target_->enumInfo();
    }
    write(*target_, *cached_, "value");
    return Status::Success;
  }

 private:
  [[noreturn]] void refuseLiteral() const {
    const std::string why =
        target_->type() == Type::Enum
            ? "holds an enum (" + typeName(Type::Enum, target_->enumInfo()) + ")"
            : "was created by a script";
    fail("port 'value': cannot write the literal '" + literal_ + "' into blackboard entry '" +
         target_->key() + "', which " + why +
         ": BehaviorTree.CPP cannot convert text into it; use <Script code=\"" + target_->key() +
         " := " + literal_ + "\"/>");
  }

  Entry* target_ = nullptr;
  const Entry* source_ = nullptr;
  std::string literal_;
  std::optional<Value> cached_;
  Type cached_type_ = Type::Any;
  const EnumInfo* cached_enum_ = nullptr;
};

Script compileCode(const TreeNode& node) {
  const PortBinding& code = *node.port("code");
  if (code.entry != nullptr) node.fail("port 'code' must be a script, not a blackboard reference");
  try {
    return Script::compile(code.text, node.blackboard());
  } catch (const TreeError& e) {
    node.fail("port 'code': " + e.detail());
  }
}

class ScriptAction : public ActionNode {
 public:
  ScriptAction(const std::string& name, const NodeConfig& config)
      : ActionNode(name, config), script_(compileCode(*this)) {}

 protected:
  Status tick() override {
    script_.execute();
    return Status::Success;
  }

 private:
  Script script_;
};

class ScriptCondition : public ConditionNode {
 public:
  ScriptCondition(const std::string& name, const NodeConfig& config)
      : ConditionNode(name, config), script_(compileCode(*this)) {}

 protected:
  Status tick() override { return script_.evaluateBool() ? Status::Success : Status::Failure; }

 private:
  Script script_;
};

// RUNNING until msec of simulated time have passed since its first tick.
class Sleep : public StatefulActionNode {
 public:
  Sleep(const std::string& name, const NodeConfig& config)
      : StatefulActionNode(name, config), msec_(input<int>("msec")) {}

 protected:
  Status onStart() override {
    if (msec_.get() <= 0) return Status::Success;
    start_ms_ = nowMs();
    return Status::Running;
  }
  Status onRunning() override {
    return nowMs() - start_ms_ >= msec_.get() ? Status::Success : Status::Running;
  }

 private:
  Input<int> msec_;
  double start_ms_ = 0.0;
};

}  // namespace

void registerLeafNodes(Factory& f) {
  addBuiltin<Always<Status::Success>>(
      f, builtinManifest<Always<Status::Success>>("AlwaysSuccess", {}, "Returns SUCCESS."));
  addBuiltin<Always<Status::Failure>>(
      f, builtinManifest<Always<Status::Failure>>("AlwaysFailure", {}, "Returns FAILURE."));
  addBuiltin<SetBlackboard>(
      f, builtinManifest<SetBlackboard>(
             "SetBlackboard",
             {InputPort("value", "the value to write: a literal or {key} to copy"),
              BidirectionalPort("output_key", "the blackboard entry to write")},
             "Writes a value into a blackboard entry."));
  addBuiltin<ScriptAction>(
      f, builtinManifest<ScriptAction>("Script", {InputPort<std::string>("code", "the script")},
                                       "Runs a script; returns SUCCESS."));
  addBuiltin<ScriptCondition>(
      f, builtinManifest<ScriptCondition>(
             "ScriptCondition",
             {InputPort<std::string>("code", "the script; its last value is the condition")},
             "SUCCESS when the script's value is true, else FAILURE."));
  addBuiltin<Sleep>(
      f, builtinManifest<Sleep>("Sleep", {InputPort<unsigned>("msec", "how long to sleep, ms")},
                                "RUNNING for msec of simulated time, then SUCCESS."));
}

}  // namespace vsss::bt::detail
