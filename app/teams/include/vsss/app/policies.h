#pragma once
// Team policies by spec: the one place that knows every policy in the house. A spec is a name
// with, for the coaches, an optional variant after a colon (docs/TOURNAMENT.md#policy-specs):
//   bt                  the BT coach on the paper's tree (strategy/trees/coach.xml, built in)
//   bt:PATH.xml         the BT coach on another tree file
//   fsm                 the paper's FSM coach
//   fsm:transitions=N   the FSM taking up to N transitions per tick (the paper's: 1)
//   idle, chaser        the built-in non-coached policies
// and names registered at run time (registerPolicy), e.g. a test's FSM variant.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vsss/sim/team_policy.h"
#include "vsss/strategy/bt_coach.h"

namespace vsss::app {

// The names `--blue`/`--yellow` accept before any colon: the built-in ones, then registered.
std::vector<std::string> policyNames();

// A fresh policy; throws UsageError naming the known policies for an unknown name or a bad
// variant, bt::TreeError (file:line) for a tree that does not load. `scripted` needs a wheel
// table, which only scenario files give: here it is refused.
std::unique_ptr<sim::TeamPolicy> makePolicy(const std::string& spec);

// What a spec stands for, to write beside its results so that a result names its tree.
struct PolicyInfo {
  std::string spec;       // as given
  std::string name;       // bt, fsm, idle, chaser or a registered name
  std::string variant;    // what follows the colon ("" for none)
  std::string tree;       // BT coaches: the tree file as given, or the built-in tree's path
  std::string tree_hash;  // BT coaches: FNV-1a 64 of the tree file's bytes, 16 hex digits
  bool coached = false;   // a CoachedTeam (has roles, a team state)
  bool operator==(const PolicyInfo&) const = default;
};
// Checks the spec (reads a tree file to hash it); throws UsageError as makePolicy does.
PolicyInfo describePolicy(const std::string& spec);
// Whether the policy named `name` (no variant) is a coached team.
bool isCoachedPolicy(const std::string& name);
// Splits "a,b,c" into specs; throws UsageError for an empty item.
std::vector<std::string> splitPolicyList(const std::string& list, const std::string& flag);

// Extensions, for code outside strategy/ (docs/EXTENDING.md). Register before playing; the
// registries are read from the game threads and must not change while games run.
using PolicyFactory = std::function<std::unique_ptr<sim::TeamPolicy>(const std::string& variant)>;
// Throws std::invalid_argument for a name that is taken or contains ':' or ','.
void registerPolicy(const std::string& name, PolicyFactory make, bool coached);
// Leaves added to every BT coach makePolicy builds (bt and bt:PATH).
void registerBtNodes(strategy::BtCoach::ExtraNodes add);
// Forgets every registration (tests).
void clearPolicyRegistrations();

}  // namespace vsss::app
