#include "vsss/strategy/bt_coach.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "coach_tree_xml.h"  // generated: kCoachTreeXml
#include "vsss/strategy/formation.h"

namespace vsss::strategy {
namespace {

using bt::Status;

Status done(bool ok) {
  return ok ? Status::Success : Status::Failure;
}

// Splits "STOP,GAME_ON,HALT" into names.
std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

// Is the pending command one of `foul`'s list, for `team` (us, them, any), with the free ball
// in `half` (ours, theirs, any)? Checked against a restart, so a lookup per call is fine.
class RefereeCommandIs : public bt::ConditionNode {
 public:
  RefereeCommandIs(const std::string& name, const bt::NodeConfig& config, BtCoach* coach,
                   const sim::RefereeView* pending)
      : ConditionNode(name, config), coach_(coach), pending_(pending) {
    for (const auto& f : splitList(getInput<std::string>("foul"))) {
      const auto foul = sim::foulFromString(f);
      if (!foul) fail("unknown referee command '" + f + "'");
      fouls_.push_back(*foul);
    }
    team_ = getInput<std::string>("team");
    half_ = getInput<std::string>("half");
    if (team_ != "us" && team_ != "them" && team_ != "any") fail("team must be us, them or any");
    if (half_ != "ours" && half_ != "theirs" && half_ != "any")
      fail("half must be ours, theirs or any");
  }
  static bt::PortsList providedPorts() {
    return {bt::InputPort<std::string>("foul", "referee command(s), comma-separated: KICKOFF, ..."),
            bt::InputPort<std::string>("team", std::string("any"), "us, them or any"),
            bt::InputPort<std::string>("half", std::string("any"),
                                       "free ball's half: ours, theirs or any")};
  }

 protected:
  Status tick() override {
    if (coach_ == nullptr) fail("this node needs a coach to be ticked");
    const sim::RefereeView& c = *pending_;
    if (std::find(fouls_.begin(), fouls_.end(), c.foul) == fouls_.end()) return Status::Failure;
    if (team_ == "us" && c.team != sim::Whose::Us) return Status::Failure;
    if (team_ == "them" && c.team != sim::Whose::Them) return Status::Failure;
    const bool theirs = c.quadrant == sim::Quadrant::Q1 || c.quadrant == sim::Quadrant::Q4;
    if (half_ == "theirs" && !theirs) return Status::Failure;
    if (half_ == "ours" && theirs) return Status::Failure;
    return Status::Success;
  }

 private:
  BtCoach* coach_;
  const sim::RefereeView* pending_;
  std::vector<sim::Foul> fouls_;
  std::string team_, half_;
};

}  // namespace

const char* BtCoach::builtinTreeXml() {
  return kCoachTreeXml;
}

void BtCoach::registerNodes(bt::Factory& f, BtCoach* coach) {
  f.registerEnum<TeamState>(
      "TeamState", {{"attacking", TeamState::attacking}, {"defending", TeamState::defending}});
  f.registerNodeType<RefereeCommandIs>("RefereeCommandIs", coach,
                                       coach ? &coach->pending_ : nullptr);

  // Every leaf below acts on the coach through the shared functions. Outside GAME_ON the
  // conditions hold and the swaps wait: only the initializer changes roles at a restart.
  auto need = [coach](bt::TreeNode& node) -> BtCoach& {
    if (coach == nullptr) node.fail("this node needs a coach to be ticked");
    return *coach;
  };
  auto condition = [&](const char* id,
                       bool (Predicates::*p)(const sim::Observation&, const CoachState&) const) {
    f.registerSimpleCondition(id, [need, p](bt::TreeNode& node) {
      BtCoach& c = need(node);
      return !c.state_.playing || (c.predicates_.*p)(*c.obs_, c.state_);
    });
  };
  condition("ShouldContinueAttacking", &Predicates::shouldContinueAttacking);
  condition("ShouldContinueDefending", &Predicates::shouldContinueDefending);

  f.registerSimpleAction("SetStartingRoles", [need](bt::TreeNode& node) {
    BtCoach& c = need(node);
    setRoles(c.state_, startingFormation(c.pending_, *c.obs_, c.state_.roles).roles);
    return true;
  });
  f.registerSimpleAction("SwapToDefenseRoles", [need](bt::TreeNode& node) {
    BtCoach& c = need(node);
    toDefenseRoles(c.state_, *c.obs_);
    return true;
  });
  f.registerSimpleAction("SwapToAttackRoles", [need](bt::TreeNode& node) {
    toAttackRoles(need(node).state_);
    return true;
  });

  // Mode changes: FAILURE while the mode should go on; SUCCESS once changed (or already over).
  f.registerSimpleAction("ChangeFromTwoStrikersToOneStriker", [need](bt::TreeNode& node) {
    BtCoach& c = need(node);
    if (countOf(c.state_.roles, Role::Striker) < 2) return Status::Success;
    if (!c.predicates_.shouldLeaveTwoStrikersMode(*c.obs_, c.state_)) return Status::Failure;
    return done(leaveTwoStrikers(c.state_, *c.obs_));
  });
  f.registerSimpleAction("ChangePenaltyKickerToStriker", [need](bt::TreeNode& node) {
    BtCoach& c = need(node);
    if (robotWith(c.state_.roles, Role::PenaltyKicker) < 0) return Status::Success;
    if (!c.predicates_.shouldEndPenaltyMode(*c.obs_, c.state_)) return Status::Failure;
    return done(penaltyKickerToStriker(c.state_));
  });
  f.registerSimpleAction("ChangePenaltyDefenderToGoalkeeper", [need](bt::TreeNode& node) {
    BtCoach& c = need(node);
    if (robotWith(c.state_.roles, Role::PenaltyDefender) < 0) return Status::Success;
    if (!c.predicates_.shouldEndPenaltyMode(*c.obs_, c.state_)) return Status::Failure;
    return done(penaltyDefenderToGoalkeeper(c.state_));
  });

  // Swaps: SUCCESS when the swap happened, FAILURE when its condition does not hold.
  auto swap = [&](const char* id,
                  bool (Predicates::*p)(const sim::Observation&, const CoachState&) const, Role a,
                  Role b, SwapKind kind) {
    f.registerSimpleAction(id, [need, p, a, b, kind](bt::TreeNode& node) {
      BtCoach& c = need(node);
      if (!c.state_.playing || !(c.predicates_.*p)(*c.obs_, c.state_)) return false;
      return swapRoles(c.state_, a, b, kind);
    });
  };
  swap("SwapStrikerAndAssistant", &Predicates::shouldSwapStrikerAssistant, Role::Striker,
       Role::Assistant, SwapKind::StrikerAssistant);
  swap("SwapFullbackAndWingback", &Predicates::shouldSwapFullbackWingback, Role::Fullback,
       Role::Wingback, SwapKind::FullbackWingback);
  swap("SwapGoalkeeperAndWingback", &Predicates::shouldSwapGoalkeeperWingback, Role::Goalkeeper,
       Role::Wingback, SwapKind::GoalkeeperWingback);
}

void BtCoach::seedBlackboard(bt::Blackboard& bb) {
  bb.ref<TeamState>("team_state").set(TeamState::defending);
  bb.ref<bool>("use_two_strikers_mode").set(false);
  bb.ref<bool>("use_penalty_mode").set(false);
  bb.ref<bool>("referee_pending").set(false);
}

BtCoach::BtCoach(const PredicateParams& p, const std::string& tree_file, const ExtraNodes& extra)
    : Coach(p) {
  registerNodes(factory_, this);
  if (extra) extra(factory_, *this);
  if (tree_file.empty()) {
    factory_.registerBehaviorTreeFromText(kCoachTreeXml, "strategy/trees/coach.xml");
  } else {
    factory_.registerBehaviorTreeFromFile(tree_file);
  }
  start();
}

BtCoach::BtCoach(const PredicateParams& p, const TreeText& tree, const ExtraNodes& extra)
    : Coach(p) {
  registerNodes(factory_, this);
  if (extra) extra(factory_, *this);
  factory_.registerBehaviorTreeFromText(tree.xml, tree.source);
  start();
}

void BtCoach::start() {
  tree_ = factory_.createMainTree();
  bt::Blackboard& bb = tree_.blackboard();
  seedBlackboard(bb);
  team_state_ = bb.ref<TeamState>("team_state");
  referee_pending_ = bb.ref<bool>("referee_pending");
  last_results_.assign(tree_.nodes().size(), Status::Idle);
}

const sim::Observation& BtCoach::observation() const {
  if (obs_ == nullptr) throw std::logic_error("BtCoach::observation() outside a tick");
  return *obs_;
}

std::string BtCoach::teamState() const {
  return team_state_.get() == TeamState::attacking ? "attacking" : "defending";
}

void BtCoach::tick(const sim::Observation& obs, double dt_ms) {
  obs_ = &obs;
  tree_.tick(dt_ms);
  obs_ = nullptr;
  if (keep_notes_) noteChanges();
}

void BtCoach::handleCommand(const sim::RefereeView& command, const sim::Observation& obs) {
  pending_ = command;
  referee_pending_.set(true);
  tick(obs, 0.0);
}

void BtCoach::forceTeamState(bool attacking) {
  team_state_.set(attacking ? TeamState::attacking : TeamState::defending);
  tree_.blackboard().set("use_two_strikers_mode", false);
  tree_.blackboard().set("use_penalty_mode", false);
}

void BtCoach::decide(const sim::Observation& obs) {
  tick(obs, obs.dt * 1000.0);
}

// Notes the leaves and controls whose result changed since the previous tick.
void BtCoach::noteChanges() {
  const auto& nodes = tree_.nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const bt::TreeNode& n = *nodes[i];
    const Status now = n.lastTick() == tree_.tickCount() ? n.lastResult() : Status::Idle;
    if (now == last_results_[i]) continue;
    notes_.push_back("bt " + n.path() + ": " + std::string(bt::toString(last_results_[i])) +
                     " -> " + std::string(bt::toString(now)));
    last_results_[i] = now;
  }
}

void BtCoach::takeNotes(std::vector<std::string>& out) {
  for (auto& n : notes_) out.push_back(std::move(n));
  notes_.clear();
}

}  // namespace vsss::strategy
