#include "vsss/strategy/fsm_coach.h"

#include <stdexcept>

#include "vsss/strategy/formation.h"

namespace vsss::strategy {

std::string_view toString(FsmState s) {
  switch (s) {
    case FsmState::TwoStrikersAttack:
      return "TwoStrikersAttack";
    case FsmState::Attack:
      return "Attack";
    case FsmState::Defense:
      return "Defense";
    case FsmState::PenaltyAttack:
      return "PenaltyAttack";
    case FsmState::PenaltyDefense:
      return "PenaltyDefense";
    case FsmState::SwapStrikerAssistant:
      return "SwapStrikerAssistant";
    case FsmState::SwapFullbackWingback:
      return "SwapFullbackWingback";
    case FsmState::SwapGoalkeeperWingback:
      return "SwapGoalkeeperWingback";
  }
  return "?";
}

int FsmCoach::Machine::addState(std::string name, bool attacking) {
  states.push_back({std::move(name), attacking});
  return static_cast<int>(states.size()) - 1;
}

int FsmCoach::Machine::state(std::string_view name) const {
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].name == name) return static_cast<int>(i);
  }
  throw std::invalid_argument("the FSM has no state '" + std::string(name) + "'");
}

FsmCoach::Machine FsmCoach::paperMachine() {
  using S = FsmState;
  Machine m;
  for (S s : {S::TwoStrikersAttack, S::Attack, S::Defense, S::PenaltyAttack, S::PenaltyDefense,
              S::SwapStrikerAssistant, S::SwapFullbackWingback, S::SwapGoalkeeperWingback}) {
    const bool attacking = s == S::TwoStrikersAttack || s == S::Attack || s == S::PenaltyAttack ||
                           s == S::SwapStrikerAssistant;
    m.addState(std::string(toString(s)), attacking);
  }
  using Pred = bool (Predicates::*)(const sim::Observation&, const CoachState&) const;
  // A guard from a shared predicate, or from its negation.
  auto when = [](Pred p) {
    return [p](const FsmCoach& c, const sim::Observation& o) {
      return (c.predicates_.*p)(o, c.state_);
    };
  };
  auto unless = [](Pred p) {
    return [p](const FsmCoach& c, const sim::Observation& o) {
      return !(c.predicates_.*p)(o, c.state_);
    };
  };
  auto swap = [](Role a, Role b, SwapKind k) {
    return [a, b, k](FsmCoach& c, const sim::Observation&) { swapRoles(c.state_, a, b, k); };
  };
  auto toDefense = [](FsmCoach& c, const sim::Observation& o) { toDefenseRoles(c.state_, o); };
  auto toAttack = [](FsmCoach& c, const sim::Observation&) { toAttackRoles(c.state_); };
  auto nothing = [](FsmCoach&, const sim::Observation&) {};
  auto add = [&m](S from, S to, auto guard, auto action, const char* name) {
    m.transitions.push_back({static_cast<int>(from), static_cast<int>(to), guard, action, name});
  };
  const Pred attack = &Predicates::shouldContinueAttacking;
  const Pred defend = &Predicates::shouldContinueDefending;
  const Pred sa = &Predicates::shouldSwapStrikerAssistant;
  const Pred fw = &Predicates::shouldSwapFullbackWingback;
  const Pred gw = &Predicates::shouldSwapGoalkeeperWingback;
  const Pred penalty = &Predicates::shouldEndPenaltyMode;

  add(S::TwoStrikersAttack, S::Defense, unless(attack), toDefense, "attack ends");
  add(
      S::TwoStrikersAttack, S::Attack, when(&Predicates::shouldLeaveTwoStrikersMode),
      [](FsmCoach& c, const sim::Observation& o) { leaveTwoStrikers(c.state_, o); },
      "leave two strikers");
  add(S::PenaltyAttack, S::Defense, unless(attack), toDefense, "attack ends");
  add(
      S::PenaltyAttack, S::Attack, when(penalty),
      [](FsmCoach& c, const sim::Observation&) { penaltyKickerToStriker(c.state_); },
      "penalty kicked");
  add(S::PenaltyDefense, S::Attack, unless(defend), toAttack, "defense ends");
  add(
      S::PenaltyDefense, S::Defense, when(penalty),
      [](FsmCoach& c, const sim::Observation&) { penaltyDefenderToGoalkeeper(c.state_); },
      "penalty defended");
  add(S::Attack, S::Defense, unless(attack), toDefense, "attack ends");
  add(S::Attack, S::SwapStrikerAssistant, when(sa),
      swap(Role::Striker, Role::Assistant, SwapKind::StrikerAssistant),
      "swap striker and assistant");
  add(S::SwapStrikerAssistant, S::Attack, unless(sa), nothing, "swap done");
  add(S::Defense, S::Attack, unless(defend), toAttack, "defense ends");
  add(S::Defense, S::SwapFullbackWingback, when(fw),
      swap(Role::Fullback, Role::Wingback, SwapKind::FullbackWingback),
      "swap fullback and wingback");
  add(S::Defense, S::SwapGoalkeeperWingback, when(gw),
      swap(Role::Goalkeeper, Role::Wingback, SwapKind::GoalkeeperWingback),
      "swap goalkeeper and wingback");
  add(S::SwapFullbackWingback, S::Defense, unless(fw), nothing, "swap done");
  add(S::SwapGoalkeeperWingback, S::Defense, unless(gw), nothing, "swap done");
  return m;
}

FsmCoach::FsmCoach(const PredicateParams& p, const FsmOptions& options, Machine machine)
    : Coach(p), options_(options), machine_(std::move(machine)) {
  if (options_.transitions_per_tick < 1) {
    throw std::invalid_argument("FSM transitions per tick must be >= 1");
  }
  // The restarts enter the paper's input states by index.
  for (FsmState s : {FsmState::TwoStrikersAttack, FsmState::Attack, FsmState::Defense,
                     FsmState::PenaltyAttack, FsmState::PenaltyDefense}) {
    const auto i = static_cast<std::size_t>(s);
    if (i >= machine_.states.size() || machine_.states[i].name != toString(s)) {
      throw std::invalid_argument("an FSM machine needs state " + std::string(toString(s)) +
                                  " at index " + std::to_string(i));
    }
  }
  const int n = static_cast<int>(machine_.states.size());
  for (const Transition& t : machine_.transitions) {
    if (t.from < 0 || t.from >= n || t.to < 0 || t.to >= n || !t.guard || !t.action) {
      throw std::invalid_argument("FSM transition '" + t.name + "' is incomplete");
    }
  }
}

std::string FsmCoach::teamState() const {
  return machine_.states[current_].attacking ? "attacking" : "defending";
}

void FsmCoach::enter(int next, std::string_view why) {
  if (keep_notes_) {
    notes_.push_back("fsm " + machine_.states[current_].name + " -> " + machine_.states[next].name +
                     " (" + std::string(why) + ")");
  }
  current_ = next;
}

void FsmCoach::handleCommand(const sim::RefereeView& command, const sim::Observation& obs) {
  if (!sim::needsPlacement(command.foul)) return;
  // The start state is chosen from the referee's command; its entry sets the configuration.
  const Formation f = startingFormation(command, obs, state_.roles);
  setRoles(state_, f.roles);
  const FsmState start = f.two_strikers ? FsmState::TwoStrikersAttack
                         : f.penalty
                             ? (f.attacking ? FsmState::PenaltyAttack : FsmState::PenaltyDefense)
                         : f.attacking ? FsmState::Attack
                                       : FsmState::Defense;
  enter(static_cast<int>(start), sim::toString(command.foul));
}

void FsmCoach::decide(const sim::Observation& obs) {
  for (int taken = 0; taken < options_.transitions_per_tick; ++taken) {
    bool fired = false;
    for (const Transition& t : machine_.transitions) {
      if (t.from != current_ || !t.guard(*this, obs)) continue;
      t.action(*this, obs);
      enter(t.to, t.name);
      fired = true;
      break;
    }
    if (!fired) return;
  }
}

void FsmCoach::forceTeamState(bool attacking) {
  enter(static_cast<int>(attacking ? FsmState::Attack : FsmState::Defense), "roles set");
}

void FsmCoach::takeNotes(std::vector<std::string>& out) {
  for (auto& n : notes_) out.push_back(std::move(n));
  notes_.clear();
}

}  // namespace vsss::strategy
