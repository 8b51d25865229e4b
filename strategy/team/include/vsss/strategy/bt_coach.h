#pragma once
// The behavior-tree coach: the paper's trees (strategy/trees/coach.xml) on the project's BT
// engine. The tree's leaves are the shared predicates and transition functions (coach_state.h,
// predicates.h), registered as nodes; the tree keeps team_state, use_two_strikers_mode and
// use_penalty_mode on its blackboard exactly as the figures do.
#include <functional>
#include <string>
#include <vector>

#include "vsss/bt/bt.h"
#include "vsss/strategy/coach.h"

namespace vsss::strategy {

enum class TeamState { attacking = 0, defending = 1 };

class BtCoach : public Coach {
 public:
  // Leaves added beside the coach's own (a new swap written outside strategy/, see
  // docs/EXTENDING.md): called with the factory and the coach before the tree loads.
  using ExtraNodes = std::function<void(bt::Factory&, BtCoach&)>;

  // `tree_file`: a BehaviorTree.CPP v4 XML file to use instead of the built-in coach tree.
  // Throws bt::TreeError (file, line, node) when it does not load.
  explicit BtCoach(const PredicateParams& p = {}, const std::string& tree_file = "",
                   const ExtraNodes& extra = {});
  // The same from a tree's text read once beforehand (every game of a tournament plays the
  // bytes that were hashed); `source` names it in errors.
  struct TreeText {
    std::string xml;
    std::string source;
  };
  BtCoach(const PredicateParams& p, const TreeText& tree, const ExtraNodes& extra = {});
  BtCoach(const BtCoach&) = delete;  // the registered nodes point at this coach
  BtCoach& operator=(const BtCoach&) = delete;
  std::string name() const override { return "bt"; }
  std::string teamState() const override;
  std::string activePath() const override { return tree_.activePath(); }

  const bt::Tree& tree() const { return tree_; }
  // For leaves registered from outside: the observation of the tick in progress (throws
  // std::logic_error outside a tick) and the state they change with coach_state.h's functions.
  const sim::Observation& observation() const;
  CoachState& mutableState() { return state_; }
  void keepNotes(bool on) override { keep_notes_ = on; }
  void takeNotes(std::vector<std::string>& out) override;

  // Registers the coach's leaf nodes (and the TeamState enum) on `factory`, bound to `coach`.
  // With coach == nullptr the nodes can be loaded and validated but not ticked.
  static void registerNodes(bt::Factory& factory, BtCoach* coach);
  // The coach tree's blackboard before its first tick (docs/BT.md): team_state defending,
  // use_two_strikers_mode and use_penalty_mode false, referee_pending false.
  static void seedBlackboard(bt::Blackboard& bb);
  // The built-in coach tree's XML (strategy/trees/coach.xml, embedded at build time).
  static const char* builtinTreeXml();

 protected:
  void handleCommand(const sim::RefereeView& command, const sim::Observation& obs) override;
  void decide(const sim::Observation& obs) override;
  void forceTeamState(bool attacking) override;

 private:
  void start();  // creates the tree and seeds its blackboard
  void tick(const sim::Observation& obs, double dt_ms);
  void noteChanges();

  bt::Factory factory_;
  bt::Tree tree_;
  const sim::Observation* obs_ = nullptr;  // the observation of the tick in progress
  sim::RefereeView pending_;               // the command the initializer is handling
  bt::BlackboardRef<bool> referee_pending_;
  bt::BlackboardRef<TeamState> team_state_;
  bool keep_notes_ = false;
  std::vector<std::string> notes_;
  std::vector<bt::Status> last_results_;  // per node, for notes
};

}  // namespace vsss::strategy
