#include "vsss/strategy/roles_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <set>

#include "team_spec_yaml.h"  // generated: kTeamSpecYaml

namespace vsss::strategy {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    const auto mark = at.Mark();
    throw SpecError(source_ + ":" + std::to_string(mark.line + 1) + ":" +
                    std::to_string(mark.column + 1) + ": " + what);
  }

  void onlyKeys(const YAML::Node& map, std::initializer_list<std::string_view> keys) const {
    if (!map.IsMap()) fail(map, "expected a mapping");
    std::set<std::string> seen;
    for (const auto& kv : map) {
      const std::string key = scalarKey(kv.first, seen);
      if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
        fail(kv.first, "unknown key '" + key + "'");
      }
    }
  }

  // A mapping key: a scalar given once (yaml-cpp would keep the first of two silently).
  std::string scalarKey(const YAML::Node& key, std::set<std::string>& seen) const {
    if (!key.IsScalar()) fail(key, "expected a name as the key");
    if (!seen.insert(key.Scalar()).second) fail(key, "duplicate key '" + key.Scalar() + "'");
    return key.Scalar();
  }

  // A robot count of a composition: a whole number 1..3 (a team has three robots).
  int robots(const YAML::Node& n) const {
    const std::string text = n.IsScalar() ? n.Scalar() : "";
    if (text.size() != 1 || text[0] < '1' || text[0] > '3') {
      fail(n, "a robot count must be 1, 2 or 3");
    }
    return text[0] - '0';
  }

  const YAML::Node require(const YAML::Node& map, const char* key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, std::string("missing key '") + key + "'");
    return n;
  }

  Role role(const YAML::Node& n) const {
    if (!n.IsScalar()) fail(n, "expected a role name");
    const std::string name = n.Scalar();
    if (auto r = roleFromString(name)) return *r;
    fail(n, "unknown role '" + name + "'");
  }

  std::vector<std::pair<Role, Role>> pairs(const YAML::Node& list) const {
    if (!list.IsSequence()) fail(list, "expected a list of role pairs");
    std::vector<std::pair<Role, Role>> out;
    for (const auto& p : list) {
      if (!p.IsSequence() || p.size() != 2) fail(p, "expected a pair [RoleA, RoleB]");
      out.emplace_back(role(p[0]), role(p[1]));
    }
    return out;
  }

 private:
  const std::string& source_;
};

}  // namespace

const RolesSpec& RolesSpec::builtin() {
  static const RolesSpec spec = parse(kTeamSpecYaml, "strategy/spec/team_spec.yaml");
  return spec;
}

RolesSpec RolesSpec::parse(const std::string& text, const std::string& source) {
  Parser p(source);
  // The spec's shape; a lambda, as it fills the private members.
  const auto parseRoot = [](const Parser& p, const YAML::Node& root) {
    p.onlyKeys(root, {"roles", "coach", "groups", "inter_group"});
    RolesSpec spec;

    const YAML::Node roles = p.require(root, "roles");
    if (!roles.IsSequence()) p.fail(roles, "expected a list of role names");
    std::set<Role> declared;
    for (const auto& r : roles) {
      if (!declared.insert(p.role(r)).second)
        p.fail(r, "role '" + r.Scalar() + "' is declared twice");
    }
    if (declared.size() != kRoleCount) p.fail(roles, "all seven roles must be declared");

    const YAML::Node coach = p.require(root, "coach");
    p.onlyKeys(coach, {"role", "authority"});
    const YAML::Node coach_role = p.require(coach, "role");
    if (!coach_role.IsScalar() || coach_role.Scalar() != "Coach") {
      p.fail(coach_role, "the coach's role must be 'Coach'");
    }
    const YAML::Node authority = p.require(coach, "authority");
    if (!authority.IsSequence() || authority.size() == 0) {
      p.fail(authority, "the coach's authority is a non-empty list of roles");
    }
    for (const auto& r : authority) {
      const Role role = p.role(r);
      if (std::find(spec.authority_.begin(), spec.authority_.end(), role) !=
          spec.authority_.end()) {
        p.fail(r, "role '" + r.Scalar() + "' is listed twice in the authority");
      }
      spec.authority_.push_back(role);
    }

    const YAML::Node groups = p.require(root, "groups");
    p.onlyKeys(groups, {"attack", "defense"});
    for (const char* name : {"attack", "defense"}) {
      const YAML::Node g = p.require(groups, name);
      p.onlyKeys(g, {"compositions", "intra_group"});
      RoleGroup group{name, {}, {}};
      const YAML::Node compositions = p.require(g, "compositions");
      if (!compositions.IsSequence()) p.fail(compositions, "expected a list of compositions");
      for (const auto& c : compositions) {
        if (!c.IsMap()) p.fail(c, "a composition maps roles to robot counts");
        std::array<int, kRoleCount> counts{};
        int total = 0;  // at most 7 roles x 3 robots: no overflow
        std::set<std::string> seen;
        for (const auto& kv : c) {
          p.scalarKey(kv.first, seen);
          const int n = p.robots(kv.second);
          counts[static_cast<int>(p.role(kv.first))] += n;
          total += n;
        }
        if (total != sim::kRobotsPerTeam) p.fail(c, "a composition must place exactly 3 robots");
        group.compositions.push_back(counts);
      }
      if (g["intra_group"]) group.intra_group = p.pairs(g["intra_group"]);
      spec.groups_.push_back(std::move(group));
    }
    spec.inter_group_ = p.pairs(p.require(root, "inter_group"));
    return spec;
  };
  const auto where = [&](const YAML::Mark& m) {
    return source + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
  };
  try {
    const std::vector<YAML::Node> docs = YAML::LoadAll(text);
    if (docs.empty()) throw SpecError(source + ":1:1: empty (no YAML document)");
    if (docs.size() > 1) {
      p.fail(docs[1], "a second YAML document ('---'): the spec is exactly one document");
    }
    return parseRoot(p, docs.front());
  } catch (const YAML::Exception& e) {
    throw SpecError(where(e.mark) + e.msg);
  }
}

const RoleGroup* RolesSpec::groupOf(const RoleAssignment& a) const {
  std::array<int, kRoleCount> counts{};
  for (Role r : a) ++counts[static_cast<int>(r)];
  for (const auto& g : groups_) {
    for (const auto& c : g.compositions) {
      if (c == counts) return &g;
    }
  }
  return nullptr;
}

std::optional<std::string> RolesSpec::checkAssignment(const RoleAssignment& a) const {
  if (groupOf(a)) return std::nullopt;
  return describe(a) + " is not a composition of the attack or defense group";
}

bool RolesSpec::compatible(Role from, Role to) const {
  if (from == to) return true;
  auto listed = [&](const std::vector<std::pair<Role, Role>>& pairs) {
    return std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) {
      return (p.first == from && p.second == to) || (p.first == to && p.second == from);
    });
  };
  if (listed(inter_group_)) return true;
  return std::any_of(groups_.begin(), groups_.end(),
                     [&](const RoleGroup& g) { return listed(g.intra_group); });
}

std::optional<std::string> RolesSpec::checkChange(const RoleAssignment& before,
                                                  const RoleAssignment& after, bool restart) const {
  if (auto why = checkAssignment(after)) return why;
  if (restart) return std::nullopt;
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    if (!compatible(before[i], after[i])) {
      return "robot " + std::to_string(i) + " switched from " + std::string(toString(before[i])) +
             " to " + std::string(toString(after[i])) + ", which are not compatible";
    }
  }
  return std::nullopt;
}

std::string describe(const RoleAssignment& a) {
  std::string s = "[";
  for (int i = 0; i < sim::kRobotsPerTeam; ++i) {
    s += (i ? ", " : "") + std::string(toString(a[i]));
  }
  return s + "]";
}

}  // namespace vsss::strategy
