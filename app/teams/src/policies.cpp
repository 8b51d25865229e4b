#include "vsss/app/policies.h"

#include <charconv>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>

#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/sim/builtin_policies.h"
#include "vsss/sim/hash.h"
#include "vsss/strategy/coached_team.h"
#include "vsss/strategy/fsm_coach.h"

namespace vsss::app {

namespace {

struct Registered {
  PolicyFactory make;
  bool coached = false;
};

struct Registry {
  std::mutex mutex;  // registration only; games read after registration is over
  std::map<std::string, Registered> policies;
  std::vector<strategy::BtCoach::ExtraNodes> bt_nodes;
  // bt:PATH trees by path as describePolicy read them: every game plays those bytes, so editing
  // or deleting the file during a run changes nothing.
  std::map<std::string, std::shared_ptr<const std::string>> trees;
};

Registry& registry() {
  static Registry r;
  return r;
}

const std::vector<std::string> kBuiltin = {"bt", "fsm", "idle", "chaser"};

std::string knownList() {
  std::string known;
  for (const auto& n : policyNames()) known += (known.empty() ? "" : ", ") + n;
  return known;
}

std::string hex64(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, v);
  return text;
}

std::string hashText(std::string_view text) {
  sim::Fnv1a h;
  h.str(text);
  return hex64(h.value());
}

struct Parsed {
  std::string name;
  std::string variant;
  bool has_variant = false;
};

Parsed parse(const std::string& spec) {
  Parsed p;
  const auto colon = spec.find(':');
  p.name = spec.substr(0, colon);
  if (colon != std::string::npos) {
    p.has_variant = true;
    p.variant = spec.substr(colon + 1);
  }
  return p;
}

// "transitions=2" -> FsmOptions; several options would be comma-separated, but a comma also
// separates the specs of --blue a,b: so one option, or ';' between options.
strategy::FsmOptions fsmOptions(const std::string& spec, const std::string& variant) {
  strategy::FsmOptions o;
  std::size_t start = 0;
  while (start <= variant.size()) {
    const auto end = std::min(variant.find(';', start), variant.size());
    const std::string item = variant.substr(start, end - start);
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "transitions") {
      int n = 0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
      if (value.empty() || ec != std::errc() || ptr != value.data() + value.size() || n < 1 ||
          n > 64) {
        throw UsageError("policy '" + spec +
                         "': transitions must be a whole number from 1 to 64, not '" + value + "'");
      }
      o.transitions_per_tick = n;
    } else {
      throw UsageError("policy '" + spec + "': unknown FSM option '" + key +
                       "' (known: transitions=N)");
    }
    start = end + 1;
  }
  return o;
}

// Reads a bt:PATH tree through the bounded reader (a FIFO, device, directory or a file over
// 4 MiB is refused, exit 2) and keeps it for every later game.
std::shared_ptr<const std::string> readTree(const std::string& spec, const std::string& path) {
  if (path.empty())
    throw UsageError("policy '" + spec + "': bt: needs a tree file after the colon");
  std::string text;
  try {
    text = readInputFile(path, kMaxTreeBytes);
  } catch (const std::invalid_argument& e) {
    throw UsageError("policy '" + spec + "': the tree file " + e.what());
  }
  auto kept = std::make_shared<const std::string>(std::move(text));
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.trees[path] = kept;
  return kept;
}

// The tree describePolicy read for `path`, or a fresh read when none is kept.
std::shared_ptr<const std::string> keptTree(const std::string& spec, const std::string& path) {
  {
    Registry& r = registry();
    const std::lock_guard lock(r.mutex);
    if (const auto it = r.trees.find(path); it != r.trees.end()) return it->second;
  }
  return readTree(spec, path);
}

std::unique_ptr<strategy::BtCoach> makeBtCoach(const std::string& spec,
                                               const std::string& tree_file) {
  std::vector<strategy::BtCoach::ExtraNodes> extras = registry().bt_nodes;
  auto all = [extras](bt::Factory& f, strategy::BtCoach& c) {
    for (const auto& add : extras) add(f, c);
  };
  if (tree_file.empty()) {
    return std::make_unique<strategy::BtCoach>(strategy::PredicateParams{}, "",
                                               strategy::BtCoach::ExtraNodes(all));
  }
  return std::make_unique<strategy::BtCoach>(
      strategy::PredicateParams{},
      strategy::BtCoach::TreeText{*keptTree(spec, tree_file), tree_file},
      strategy::BtCoach::ExtraNodes(all));
}

}  // namespace

std::vector<std::string> policyNames() {
  std::vector<std::string> names = kBuiltin;
  for (const auto& [name, r] : registry().policies) names.push_back(name);
  return names;
}

bool isCoachedPolicy(const std::string& name) {
  if (name == "bt" || name == "fsm") return true;
  const auto it = registry().policies.find(name);
  return it != registry().policies.end() && it->second.coached;
}

std::unique_ptr<sim::TeamPolicy> makePolicy(const std::string& spec) {
  const Parsed p = parse(spec);
  if (p.name == "bt") {
    if (p.has_variant && p.variant.empty()) readTree(spec, p.variant);  // names the spec
    return std::make_unique<strategy::CoachedTeam>(makeBtCoach(spec, p.variant));
  }
  if (p.name == "fsm") {
    const strategy::FsmOptions o =
        p.has_variant ? fsmOptions(spec, p.variant) : strategy::FsmOptions{};
    return std::make_unique<strategy::CoachedTeam>(
        std::make_unique<strategy::FsmCoach>(strategy::PredicateParams{}, o));
  }
  if (p.name == "idle" || p.name == "chaser") {
    if (p.has_variant)
      throw UsageError("policy '" + p.name + "' has no variants, got '" + spec + "'");
    if (p.name == "idle") return std::make_unique<sim::IdlePolicy>();
    return std::make_unique<sim::ChaserPolicy>();
  }
  if (p.name == "scripted") {
    throw UsageError("policy 'scripted' needs a wheel table: use it from a scenario file");
  }
  const auto it = registry().policies.find(p.name);
  if (it != registry().policies.end()) return it->second.make(p.variant);
  throw UsageError("unknown policy '" + spec + "' (known: " + knownList() + ")");
}

PolicyInfo describePolicy(const std::string& spec) {
  const Parsed p = parse(spec);
  // A tree is read here, once: makePolicy and every game use these bytes.
  const auto tree = p.name == "bt" && p.has_variant ? readTree(spec, p.variant) : nullptr;
  makePolicy(spec);  // every check a game would make, up front
  PolicyInfo info;
  info.spec = spec;
  info.name = p.name;
  info.variant = p.variant;
  info.coached = isCoachedPolicy(p.name);
  if (p.name == "bt") {
    if (p.has_variant) {
      info.tree = p.variant;
      info.tree_hash = hashText(*tree);
    } else {
      info.tree = "strategy/trees/coach.xml";
      info.tree_hash = hashText(strategy::BtCoach::builtinTreeXml());
    }
  }
  return info;
}

std::vector<std::string> splitPolicyList(const std::string& list, const std::string& flag) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto end = list.find(',', start);
    const std::string item = list.substr(start, end == std::string::npos ? end : end - start);
    if (item.empty()) throw UsageError(flag + " '" + list + "' has an empty policy in its list");
    out.push_back(item);
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

void registerPolicy(const std::string& name, PolicyFactory make, bool coached) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  if (name.empty() || name.find_first_of(":,") != std::string::npos) {
    throw std::invalid_argument("a policy name needs no ':' or ',': '" + name + "'");
  }
  for (const auto& b : kBuiltin) {
    if (b == name) throw std::invalid_argument("policy '" + name + "' is built in");
  }
  if (name == "scripted" ||
      !r.policies.emplace(name, Registered{std::move(make), coached}).second) {
    throw std::invalid_argument("policy '" + name + "' is already registered");
  }
}

void registerBtNodes(strategy::BtCoach::ExtraNodes add) {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.bt_nodes.push_back(std::move(add));
}

void clearPolicyRegistrations() {
  Registry& r = registry();
  const std::lock_guard lock(r.mutex);
  r.policies.clear();
  r.bt_nodes.clear();
  r.trees.clear();
}

}  // namespace vsss::app
