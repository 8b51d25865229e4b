#pragma once
// Blackboards: typed entries shared by the nodes of a tree, one blackboard per subtree instance.
//
// An entry's type is fixed by the first typed port bound to it (at load time), by C++ (set, ref)
// or by the first typed assignment; later writes are converted to it or rejected. A value that
// came from an XML literal (a SubTree attribute, SetBlackboard) stays an untyped string until a
// type is fixed, then it is converted. Keys resolve as in BehaviorTree.CPP: "@key" is the root
// blackboard's, a subtree remaps its keys to its parent's explicitly or with _autoremap (keys that
// start with '_' are never auto-remapped), and anything else is local.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <typeindex>
#include <vector>

#include "vsss/bt/error.h"
#include "vsss/bt/value.h"

namespace vsss::bt {

class Entry {
 public:
  explicit Entry(std::string key) : key_(std::move(key)) {}

  const std::string& key() const { return key_; }
  const Value& value() const { return value_; }
  bool hasValue() const { return !isEmpty(value_); }
  Type type() const { return type_; }
  const EnumInfo* enumInfo() const { return enum_info_; }
  // Created by a port, by C++, by ':=' or by a write; a script's '=' needs this.
  bool declared() const { return declared_; }
  // Number of writes so far; lets a node notice an update without comparing values.
  std::uint64_t writes() const { return writes_; }

  // Writes `v`, converted to the entry's type; fixes the type if none is fixed yet.
  // Throws TreeError (unlocated) when the value does not convert.
  void assign(Value v);
  // Writes text from an XML literal: converted when a type is fixed, else kept as a string that
  // later typed ports convert.
  void assignText(std::string_view text);
  // Fixes the type (a typed port or C++ binds the entry). Converts a literal string already
  // stored. Throws TreeError on a conflicting type.
  void declare(Type type, const EnumInfo* info);
  void markDeclared() { declared_ = true; }
  // Created by a script's ':=' (not by a port, C++ or SetBlackboard). BehaviorTree.CPP gives
  // such an entry no text converter, so SetBlackboard cannot write a literal into it.
  bool scriptCreated() const { return script_created_; }
  void markScriptCreated() { script_created_ = true; }

 private:
  std::string key_;
  Value value_;
  Type type_ = Type::Any;
  const EnumInfo* enum_info_ = nullptr;
  bool declared_ = false;
  bool literal_ = false;  // value_ is a string from a literal and type_ is Any
  bool script_created_ = false;
  std::uint64_t writes_ = 0;
};

// A handle resolved once, for code that reads or writes the same entry every tick.
template <class T>
class BlackboardRef {
 public:
  BlackboardRef() = default;
  BlackboardRef(Entry* entry, const EnumInfo* info) : entry_(entry), info_(info) {}

  bool hasValue() const { return entry_->hasValue(); }
  T get() const {
    try {
      return valueAs<T>(entry_->value(), info_);
    } catch (const std::invalid_argument& e) {
      throw TreeError("blackboard entry '" + entry_->key() + "': " + e.what());
    }
  }
  std::optional<T> tryGet() const {
    if (!entry_->hasValue()) return std::nullopt;
    return get();
  }
  void set(const T& v) const { entry_->assign(makeValue(v, info_)); }
  Entry& entry() const { return *entry_; }

 private:
  Entry* entry_ = nullptr;
  const EnumInfo* info_ = nullptr;
};

class Blackboard {
 public:
  // `enums` must outlive the blackboard (the Tree keeps it).
  explicit Blackboard(const EnumTable* enums, Blackboard* parent = nullptr);
  Blackboard(const Blackboard&) = delete;
  Blackboard& operator=(const Blackboard&) = delete;

  // Finds the entry for `key` following '@', remapping and auto-remapping; creates it (in the
  // blackboard the key maps to) when missing. The reference stays valid for the tree's life.
  Entry& entry(std::string_view key);
  // Like entry() without creating; nullptr when missing.
  const Entry* find(std::string_view key) const;

  template <class T>
  void set(std::string_view key, const T& value) {
    Entry& e = entry(key);
    e.assign(makeValue(value, enumFor<T>()));
  }
  // Throws TreeError when the key is missing, empty or of an unconvertible type.
  template <class T>
  T get(std::string_view key) const {
    return refTo<T>(key).get();
  }
  template <class T>
  std::optional<T> tryGet(std::string_view key) const {
    const Entry* e = find(key);
    if (e == nullptr || !e->hasValue()) return std::nullopt;
    return BlackboardRef<T>(const_cast<Entry*>(e), enumFor<T>()).get();
  }
  // A handle that skips the key lookup; fixes the entry's type to T.
  template <class T>
  BlackboardRef<T> ref(std::string_view key) {
    Entry& e = entry(key);
    const EnumInfo* info = enumFor<T>();
    e.declare(typeFor<T>(), info);
    e.markDeclared();
    return BlackboardRef<T>(&e, info);
  }
  // Writes text as an XML literal would be written (see Entry::assignText).
  void setText(std::string_view key, std::string_view text) { entry(key).assignText(text); }

  // Subtree wiring, done by the loader. localEntry() bypasses remapping: a SubTree's literal
  // port values live in the subtree's own blackboard.
  void addRemapping(std::string internal_key, std::string external_key);
  Entry& localEntry(std::string_view key);
  void setAutoRemap(bool enabled) { autoremap_ = enabled; }

  Blackboard* parent() const { return parent_; }
  Blackboard& root();
  const Blackboard& root() const;
  const EnumTable& enums() const { return *enums_; }

  // Keys of the entries reachable from here, sorted.
  std::vector<std::string> keys() const;
  // One line per entry: "key (type) = value".
  std::string dump() const;

 private:
  template <class T>
  const EnumInfo* enumFor() const {
    if constexpr (std::is_enum_v<detail::Bare<T>>) {
      const EnumInfo* info = enums_->byType(typeid(detail::Bare<T>));
      if (info == nullptr) {
        throw TreeError(
            "enum type used on the blackboard is not registered (Factory::registerEnum)");
      }
      return info;
    } else {
      return nullptr;
    }
  }
  template <class T>
  BlackboardRef<T> refTo(std::string_view key) const {
    const Entry* e = find(key);
    if (e == nullptr) throw TreeError("blackboard has no entry '" + std::string(key) + "'");
    return BlackboardRef<T>(const_cast<Entry*>(e), enumFor<T>());
  }

  const EnumTable* enums_;
  Blackboard* parent_;
  bool autoremap_ = false;
  std::map<std::string, std::string, std::less<>> remapping_;  // internal -> parent's key
  std::map<std::string, Entry*, std::less<>> entries_;         // resolved, local or remapped
  std::vector<std::unique_ptr<Entry>> owned_;
};

}  // namespace vsss::bt
