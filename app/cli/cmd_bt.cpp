// vsss bt: load, check and run BehaviorTree.CPP v4 trees alone (docs/BT.md).
#include <algorithm>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "commands.h"
#include "vsss/app/cli.h"
#include "vsss/app/input.h"
#include "vsss/bt/bt.h"
#include "vsss/strategy/bt_coach.h"

namespace vsss::app {

namespace {

constexpr const char* kUsage =
    "usage: vsss bt validate TREE.xml [--enum NAME=a,b]...\n"
    "       vsss bt run TREE.xml --ticks N [--mock ID=STATUSES]... [--set KEY=VALUE]...\n"
    "                            [--dt-ms MS] [--enum NAME=a,b]... [--btlog FILE.btlog]\n"
    "                            [--tick-mode exactly-once|once|while-running]\n"
    "       vsss bt model [--coach] [--builtins]\n"
    "  (vsss bt validate --help, vsss bt run --help, vsss bt model --help for the options)\n";

// Every value of a repeatable option, in command-line order.
std::vector<std::string> all(const cxxopts::ParseResult& result, const std::string& name) {
  std::vector<std::string> out;
  for (const auto& kv : result.arguments()) {
    if (kv.key() == name) out.push_back(kv.value());
  }
  return out;
}

void addTreeOptions(cxxopts::Options& options) {
  options.positional_help("TREE.xml");
  options.add_options()("tree", "BehaviorTree.CPP v4 XML file", cxxopts::value<std::string>())(
      "enum", "an enum for scripts and ports: NAME=value0,value1,... (values 0, 1, ...)",
      cxxopts::value<std::string>())(
      "coach", "also know the soccer coach's nodes and TeamState enum (strategy/trees/coach.xml)");
  options.parse_positional({"tree"});
}

// The factory for a command: the engine's built-ins, and the coach's nodes with --coach (they
// are not ticked here: mock them with --mock to run a coach tree).
void registerCoach(bt::Factory& factory, const cxxopts::ParseResult& result) {
  if (result.count("coach")) strategy::BtCoach::registerNodes(factory, nullptr);
}

std::string treeFile(const cxxopts::ParseResult& result) {
  if (result.count("tree") == 0) throw UsageError("missing TREE.xml");
  return result["tree"].as<std::string>();
}

void registerEnums(bt::Factory& factory, const cxxopts::ParseResult& result) {
  for (const std::string& spec : all(result, "enum")) {
    const auto [name, list] = bt::parseKeyValue(spec, "--enum");
    std::vector<std::pair<std::string, std::int64_t>> values;
    std::string_view rest = list;
    while (!rest.empty()) {
      const auto comma = rest.find(',');
      values.emplace_back(std::string(rest.substr(0, comma)),
                          static_cast<std::int64_t>(values.size()));
      if (comma == std::string_view::npos) break;
      rest.remove_prefix(comma + 1);
    }
    try {
      factory.registerEnumValues(name, std::move(values));
    } catch (const std::invalid_argument& e) {
      throw UsageError("--enum " + spec + ": " + e.what());
    }
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The coach's leaves (registered by BtCoach::registerNodes, not the engine's built-ins) that the
// tree uses and no --mock replaces, sorted.
std::vector<std::string> unmockedCoachLeaves(const bt::Tree& tree,
                                             const std::vector<std::string>& mocked) {
  bt::Factory builtins, coach;
  strategy::BtCoach::registerNodes(coach, nullptr);
  std::set<std::string> leaves;
  for (const bt::NodeManifest* m : coach.manifests()) {
    if (builtins.manifest(m->id) == nullptr) leaves.insert(m->id);
  }
  std::set<std::string> unmocked;
  for (const bt::TreeNode* n : tree.nodes()) {
    if (leaves.count(n->id()) && std::find(mocked.begin(), mocked.end(), n->id()) == mocked.end()) {
      unmocked.insert(n->id());
    }
  }
  return {unmocked.begin(), unmocked.end()};
}

int validate(int argc, char** argv) {
  cxxopts::Options options("vsss bt validate",
                           "Loads a tree, instantiates each of its BehaviorTrees and prints the "
                           "main one. Nodes only declared in its <TreeNodesModel> are accepted.");
  addTreeOptions(options);
  cxxopts::ParseResult result;
  if (parseOrHelp(options, argc, argv, result)) return kExitOk;
  const std::string file = treeFile(result);

  bt::Factory factory;
  registerCoach(factory, result);
  registerEnums(factory, result);
  factory.registerBehaviorTreeFromText(readInputFile(file, kMaxTreeBytes), file);  // bounded
  const std::vector<std::string> declared = bt::addPlaceholders(factory);
  if (result.count("coach") && !declared.empty()) {
    // The coach builds its tree from registered nodes only: `vsss match` would refuse these.
    throw UsageError(file + ": declared in <TreeNodesModel> but not a node of the coach: " +
                     joined(declared) + " (vsss match would refuse the tree)");
  }
  const std::string main_id = factory.mainTreeId();
  for (const std::string& id : factory.registeredBehaviorTrees()) factory.createTree(id);
  const bt::Tree tree = factory.createTree(main_id);

  std::cout << file << ": OK: main tree '" << main_id << "', "
            << factory.registeredBehaviorTrees().size() << " BehaviorTrees, " << tree.nodes().size()
            << " nodes";
  if (!declared.empty()) std::cout << "; declared only: " << joined(declared);
  std::cout << "\n" << tree.dump({.status = false, .ports = true});
  return kExitOk;
}

int run(int argc, char** argv) {
  cxxopts::Options options(
      "vsss bt run",
      "Ticks a tree alone and prints every status transition as 'TICK NAME FROM TO', then "
      "'TICK root STATUS' after each tick. Mocked nodes return scripted statuses.");
  addTreeOptions(options);
  options.add_options()("ticks", "number of ticks, 0..1000000 (required)",
                        cxxopts::value<std::string>())(
      "mock",
      "ID=STATUSES: every node with this ID (or SubTree ID) returns these statuses in turn "
      "(S, F, R, K), repeating the last",
      cxxopts::value<std::string>())("set", "KEY=VALUE: a root blackboard value before tick 1",
                                     cxxopts::value<std::string>())(
      "dt-ms", "simulated time per tick, ms, in [0, 60000]",
      cxxopts::value<std::string>()->default_value("10"))(
      "btlog", "also write a Groot2 log (.btlog)", cxxopts::value<std::string>())(
      "tick-mode",
      "how each tick runs the tree, as BehaviorTree.CPP's tickExactlyOnce, tickOnce or "
      "tickWhileRunning: exactly-once, once, while-running",
      cxxopts::value<std::string>()->default_value("exactly-once"));
  cxxopts::ParseResult result;
  if (parseOrHelp(options, argc, argv, result)) return kExitOk;
  const std::string file = treeFile(result);
  if (result.count("ticks") == 0) throw UsageError("--ticks is required");
  const int ticks = static_cast<int>(flagWhole(result, "ticks", 0, 1000000, "ticks"));
  const double dt = flagNumber(result, "dt-ms", {0.0, 60000.0, "ms"});
  const std::string mode_text = result["tick-mode"].as<std::string>();
  const std::optional<bt::TickMode> mode = bt::parseTickMode(mode_text);
  if (!mode) {
    throw UsageError("--tick-mode '" + mode_text +
                     "': expected exactly-once, once or while-running");
  }

  bt::Factory factory;
  registerCoach(factory, result);
  registerEnums(factory, result);
  factory.registerBehaviorTreeFromText(readInputFile(file, kMaxTreeBytes), file);  // bounded
  std::vector<std::string> mocked;
  for (const std::string& spec : all(result, "mock")) {
    const bt::MockSpec mock = bt::parseMockSpec(spec);
    bt::addMock(factory, mock);
    mocked.push_back(mock.id);
  }
  bt::addPlaceholders(factory);  // declared-only nodes that are not mocked fail when ticked
  bt::Tree tree = factory.createMainTree();
  for (const std::string& id : mocked) {
    bool used = false;
    for (const bt::TreeNode* n : tree.nodes()) used = used || n->id() == id;
    if (!used) throw UsageError("--mock " + id + ": no node with ID '" + id + "' in the main tree");
  }
  if (result.count("coach")) {
    // The coach's blackboard as a game starts it; --set below overrides an entry.
    strategy::BtCoach::seedBlackboard(tree.blackboard());
    const std::vector<std::string> unmocked = unmockedCoachLeaves(tree, mocked);
    if (!unmocked.empty()) {
      std::cerr << "vsss bt run: note: the coach's leaves read a game, which bt run has none of; "
                   "these fail if ticked unless mocked (--mock ID=STATUSES): "
                << joined(unmocked) << "\n";
    }
  }
  for (const std::string& spec : all(result, "set")) {
    const auto [key, value] = bt::parseKeyValue(spec, "--set");
    bt::setFromText(tree.blackboard(), key, value);
  }
  std::optional<bt::FileLogger2> log;
  if (result.count("btlog") != 0) log.emplace(tree, result["btlog"].as<std::string>());
  try {
    bt::runTraced(tree, ticks, dt, std::cout, *mode);
  } catch (const bt::TreeError& e) {
    if (e.detail().find("has no implementation") == std::string::npos &&
        e.detail().find("needs a coach to be ticked") == std::string::npos) {
      throw;
    }
    throw UsageError(std::string(e.what()) + "; give it a --mock ID=STATUSES");
  }
  return kExitOk;
}

// Prints the <TreeNodesModel> of the registered nodes, as BehaviorTree.CPP's
// writeTreeNodesModelXML does, for Groot2 (and for coach.xml, which carries it).
int model(int argc, char** argv) {
  cxxopts::Options options("vsss bt model",
                           "Prints the Groot2 <TreeNodesModel> of the registered nodes: ports, "
                           "types, defaults and descriptions.");
  options.add_options()("coach", "the soccer coach's nodes (strategy/trees/coach.xml)")(
      "builtins", "also the engine's built-in nodes");
  cxxopts::ParseResult result;
  if (parseOrHelp(options, argc, argv, result)) return kExitOk;
  bt::Factory factory;
  registerCoach(factory, result);
  std::cout << factory.writeTreeNodesModel(result.count("builtins") != 0);
  return kExitOk;
}

}  // namespace

int runBt(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "vsss bt: error: expected 'validate', 'run' or 'model'\n" << kUsage;
    return kExitBadInput;
  }
  const std::string_view word = argv[1];
  if (word == "-h" || word == "--help" || word == "help") {
    std::cout << "vsss bt: validate and run BehaviorTree.CPP v4 trees\n\n" << kUsage;
    return kExitOk;
  }
  if (word == "validate")
    return guarded("bt validate", [&] { return validate(argc - 1, argv + 1); });
  if (word == "run") return guarded("bt run", [&] { return run(argc - 1, argv + 1); });
  if (word == "model") return guarded("bt model", [&] { return model(argc - 1, argv + 1); });
  std::cerr << "vsss bt: error: unknown command '" << word << "'\n" << kUsage;
  return kExitBadInput;
}

}  // namespace vsss::app
