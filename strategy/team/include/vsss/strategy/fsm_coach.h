#pragma once
// The previous solution, as the paper describes it: an FSM of eight states. Five input states
// set the starting configuration and are chosen from the referee's restart (two-strikers attack
// after our kickoff, attack, defense, penalty attack, penalty defense); three swap states
// perform the Striker/Assistant, Fullback/Wingback and Goalkeeper/Wingback swaps and are left
// only once their swap condition is false again. Each transition has a guard and a transition
// function (docs/TEAM.md draws the diagram).
//
// The machine is data (FsmCoach::Machine): the paper's is FsmCoach::paperMachine(); a variant
// adds states and transitions to a copy of it (docs/EXTENDING.md). FsmOptions holds the one
// rule of the paper's FSM that is not in its table: how many transitions it may take per tick.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "vsss/strategy/coach.h"

namespace vsss::strategy {

// The paper's states; their values are their indices in paperMachine().states.
enum class FsmState {
  TwoStrikersAttack,
  Attack,
  Defense,
  PenaltyAttack,
  PenaltyDefense,
  SwapStrikerAssistant,
  SwapFullbackWingback,
  SwapGoalkeeperWingback,
};
std::string_view toString(FsmState s);

struct FsmOptions {
  // The paper's FSM takes one transition per tick; more lets it pass through a swap state and
  // on (e.g. Attack -> SwapStrikerAssistant -> Attack -> Defense) within one tick, as the BT's
  // reactive sequences do. >= 1.
  int transitions_per_tick = 1;
};

class FsmCoach : public Coach {
 public:
  struct StateInfo {
    std::string name;
    bool attacking = false;  // the team state the coach reports in it
  };
  struct Transition {
    int from = 0;  // indices into Machine::states
    int to = 0;
    std::function<bool(const FsmCoach&, const sim::Observation&)> guard;
    std::function<void(FsmCoach&, const sim::Observation&)> action;  // the transition function
    std::string name;
  };
  struct Machine {
    std::vector<StateInfo> states;
    std::vector<Transition> transitions;             // guards are tried in this order
    int addState(std::string name, bool attacking);  // returns its index
    int state(std::string_view name) const;          // index; throws std::invalid_argument
  };
  // The FSM of the paper: FsmState's eight states and fourteen transitions.
  static Machine paperMachine();

  // Throws std::invalid_argument for options out of range or a machine without the paper's
  // five input states at their FsmState indices.
  explicit FsmCoach(const PredicateParams& p = {}, const FsmOptions& options = {},
                    Machine machine = paperMachine());
  std::string name() const override { return "fsm"; }
  std::string teamState() const override;
  std::string activePath() const override { return machine_.states[current_].name; }
  int stateIndex() const { return current_; }
  const Machine& machine() const { return machine_; }
  const FsmOptions& options() const { return options_; }

  // For guards and transition functions written outside this class (variants).
  CoachState& mutableState() { return state_; }

  void keepNotes(bool on) override { keep_notes_ = on; }
  void takeNotes(std::vector<std::string>& out) override;

 protected:
  void handleCommand(const sim::RefereeView& command, const sim::Observation& obs) override;
  void decide(const sim::Observation& obs) override;
  void forceTeamState(bool attacking) override;

 private:
  void enter(int next, std::string_view why);

  FsmOptions options_;
  Machine machine_;
  int current_ = static_cast<int>(FsmState::Defense);
  bool keep_notes_ = false;
  std::vector<std::string> notes_;
};

}  // namespace vsss::strategy
