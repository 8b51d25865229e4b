#include <catch2/catch.hpp>

#include "vsss/strategy/roles_spec.h"

using namespace vsss::strategy;
using R = Role;

TEST_CASE("the spec accepts the attack and defense compositions and refuses others") {
  const RolesSpec& spec = RolesSpec::builtin();
  CHECK(spec.groupOf({R::Goalkeeper, R::Striker, R::Assistant})->name == "attack");
  CHECK(spec.groupOf({R::Striker, R::Goalkeeper, R::Striker})->name == "attack");
  CHECK(spec.groupOf({R::Goalkeeper, R::PenaltyKicker, R::Assistant})->name == "attack");
  CHECK(spec.groupOf({R::Wingback, R::Goalkeeper, R::Fullback})->name == "defense");
  CHECK(spec.groupOf({R::PenaltyDefender, R::Fullback, R::Wingback})->name == "defense");
  CHECK_FALSE(spec.checkAssignment({R::Goalkeeper, R::Striker, R::Fullback}) == std::nullopt);
  CHECK(spec.checkAssignment({R::Goalkeeper, R::Goalkeeper, R::Striker}) ==
        "[Goalkeeper, Goalkeeper, Striker] is not a composition of the attack or defense group");
  CHECK(spec.checkAssignment({R::Striker, R::Striker, R::Striker}));
  CHECK(spec.checkAssignment({R::PenaltyDefender, R::Striker, R::Assistant}));
}

TEST_CASE("role changes must follow the compatibilities, except at a restart") {
  const RolesSpec& spec = RolesSpec::builtin();
  const RoleAssignment attack{R::Goalkeeper, R::Striker, R::Assistant};
  SECTION("swaps inside a group") {
    CHECK_FALSE(spec.checkChange(attack, {R::Goalkeeper, R::Assistant, R::Striker}));
    CHECK_FALSE(spec.checkChange({R::Goalkeeper, R::Fullback, R::Wingback},
                                 {R::Wingback, R::Fullback, R::Goalkeeper}));
  }
  SECTION("attack to defense: the Striker becomes the Wingback") {
    CHECK_FALSE(spec.checkChange(attack, {R::Goalkeeper, R::Wingback, R::Fullback}));
  }
  SECTION("an incompatible switch is refused with the robot and roles named") {
    CHECK(spec.checkChange(attack, {R::Wingback, R::Goalkeeper, R::Fullback}) ==
          "robot 1 switched from Striker to Goalkeeper, which are not compatible");
  }
  SECTION("a restart may set any valid composition") {
    CHECK_FALSE(spec.checkChange(attack, {R::PenaltyDefender, R::Wingback, R::Fullback}, true));
    CHECK(spec.checkChange(attack, {R::PenaltyDefender, R::Striker, R::Fullback}, true));
  }
  CHECK(spec.compatible(R::PenaltyKicker, R::Striker));
  CHECK(spec.compatible(R::Striker, R::PenaltyKicker));
  CHECK_FALSE(spec.compatible(R::Goalkeeper, R::Striker));
}

TEST_CASE("the coach has authority over every role") {
  CHECK(RolesSpec::builtin().authority().size() == 7);
}

TEST_CASE("a malformed spec is refused with the source, line and problem") {
  CHECK_THROWS_WITH(RolesSpec::parse("roles: [Goalkeeper]\nbogus: 1\n", "spec.yaml"),
                    "spec.yaml:2:1: unknown key 'bogus'");
  const std::string bad_role =
      R"(roles: [Goalkeeper, Striker, Assistant, Fullback, Wingback, PenaltyKicker, PenaltyDefender]
coach: {role: Coach, authority: [Goalkeeper]}
groups:
  attack:
    compositions:
      - {Goalkeeper: 1, Sweeper: 2}
  defense:
    compositions: []
inter_group: []
)";
  CHECK_THROWS_WITH(RolesSpec::parse(bad_role, "spec.yaml"),
                    "spec.yaml:6:25: unknown role 'Sweeper'");
}

namespace {

// The shipped spec's shape, with one part replaced by the caller.
std::string spec(const std::string& coach, const std::string& attack_composition,
                 const std::string& extra = "") {
  return "roles: [Goalkeeper, Striker, Assistant, Fullback, Wingback, PenaltyKicker, "
         "PenaltyDefender]\n"
         "coach: " +
         coach +
         "\n"
         "groups:\n"
         "  attack:\n"
         "    compositions:\n"
         "      - " +
         attack_composition +
         "\n"
         "  defense:\n"
         "    compositions: []\n"
         "inter_group: []\n" +
         extra;
}

const std::string kCoach = "{role: Coach, authority: [Goalkeeper]}";
const std::string kComposition = "{Goalkeeper: 1, Striker: 2}";

}  // namespace

TEST_CASE("the spec refuses duplicate keys, extra documents and a bad coach or group size") {
  CHECK_NOTHROW(RolesSpec::parse(spec(kCoach, kComposition), "spec.yaml"));
  // A duplicate key would otherwise keep its first value silently.
  CHECK_THROWS_WITH(
      RolesSpec::parse(spec("{role: Coach, role: Coach, authority: [Goalkeeper]}", kComposition),
                       "spec.yaml"),
      "spec.yaml:2:22: duplicate key 'role'");
  CHECK_THROWS_WITH(
      RolesSpec::parse(spec(kCoach, kComposition, "coach: {role: Coach}\n"), "spec.yaml"),
      "spec.yaml:10:1: duplicate key 'coach'");
  CHECK_THROWS_WITH(
      RolesSpec::parse(spec(kCoach, "{Goalkeeper: 1, Striker: 1, Striker: 1}"), "spec.yaml"),
      "spec.yaml:6:37: duplicate key 'Striker'");
  CHECK_THROWS_WITH(RolesSpec::parse(spec(kCoach, kComposition, "---\nroles: []\n"), "spec.yaml"),
                    "spec.yaml:11:1: a second YAML document ('---'): the spec is exactly one "
                    "document");
  CHECK_THROWS_WITH(
      RolesSpec::parse(spec("{role: Coach, authority: []}", kComposition), "spec.yaml"),
      "spec.yaml:2:33: the coach's authority is a non-empty list of roles");
  CHECK_THROWS_WITH(
      RolesSpec::parse(spec("{role: Coach, authority: Goalkeeper}", kComposition), "spec.yaml"),
      "spec.yaml:2:33: the coach's authority is a non-empty list of roles");
  CHECK_THROWS_WITH(
      RolesSpec::parse(spec("{role: Referee, authority: [Goalkeeper]}", kComposition), "spec.yaml"),
      "spec.yaml:2:15: the coach's role must be 'Coach'");
  // Counts whose int sum overflows to 3 once passed as a valid composition.
  CHECK_THROWS_WITH(
      RolesSpec::parse(spec(kCoach, "{Goalkeeper: 2147483647, Striker: 2147483647, Assistant: 5}"),
                       "spec.yaml"),
      "spec.yaml:6:22: a robot count must be 1, 2 or 3");
  CHECK_THROWS_WITH(RolesSpec::parse(spec(kCoach, "{Goalkeeper: x}"), "spec.yaml"),
                    "spec.yaml:6:22: a robot count must be 1, 2 or 3");
}
