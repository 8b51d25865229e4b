// Our engine against traces recorded with BehaviorTree.CPP 4.10.0 (tests/bt/data/btcpp/README.md):
// every case must give the same transitions, root statuses and errors, tick by tick.
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "bt_test_helpers.h"

namespace {

using namespace vsss::bt;

struct Case {
  std::string name;
  std::vector<std::string> args;
  std::string init;  // a script run on the root blackboard before tick 1
  std::string xml;
  std::vector<std::string> expected;
};

std::vector<Case> readCases(const std::string& path) {
  std::ifstream in(path);
  REQUIRE(in);
  std::vector<Case> cases;
  enum { kNone, kXml, kTrace } section = kNone;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("=== ", 0) == 0) {
      cases.push_back({line.substr(4), {}, {}, {}, {}});
      section = kNone;
    } else if (line.rfind("args: ", 0) == 0 && section == kNone) {
      std::istringstream words(line.substr(6));
      for (std::string w; words >> w;) cases.back().args.push_back(w);
      section = kXml;
    } else if (line.rfind("file: ", 0) == 0 && section == kXml && cases.back().xml.empty()) {
      std::ifstream tree(std::string(VSSS_SOURCE_DIR) + "/" + line.substr(6));
      REQUIRE(tree);
      std::ostringstream text;
      text << tree.rdbuf();
      cases.back().xml = text.str();
      section = kNone;  // no inline XML follows
    } else if (line.rfind("init: ", 0) == 0 && section == kXml && cases.back().xml.empty()) {
      cases.back().init = line.substr(6);
    } else if (line.rfind("--- btcpp", 0) == 0) {
      section = kTrace;
    } else if (section == kXml) {
      cases.back().xml += line + "\n";
    } else if (section == kTrace) {
      cases.back().expected.push_back(line);
    }
  }
  return cases;
}

// As the harness prints a root blackboard entry: bools as 1/0 (BehaviorTree.CPP's scripts keep
// true and false as numbers), numbers and enums as %.17g, strings as they are, "-" when missing.
std::string show(const Blackboard& bb, const std::string& key) {
  const Entry* e = bb.find(key);
  if (e == nullptr || !e->hasValue()) return "-";
  const Value& v = e->value();
  char buf[64];
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "1" : "0";
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  double number = 0.0;
  if (const auto* i = std::get_if<std::int64_t>(&v)) number = static_cast<double>(*i);
  if (const auto* d = std::get_if<double>(&v)) number = *d;
  if (const auto* n = std::get_if<EnumValue>(&v)) number = static_cast<double>(n->value);
  std::snprintf(buf, sizeof buf, "%.17g", number);
  return buf;
}

struct Recorder : TreeObserver {
  std::vector<std::string>* out;
  void onTransition(const Transition& t) override { out->push_back(formatTransition(t)); }
};

// Runs a case like the BehaviorTree.CPP harness: mocks (IDs starting with "Simple" are
// registerSimpleAction leaves), optional --tick-mode, ticks from 1; an error ends the trace.
std::vector<std::string> runCase(const Case& c) {
  std::vector<std::string> out;
  Factory f;
  int ticks = 0;
  TickMode mode = TickMode::ExactlyOnce;
  std::vector<std::string> bb_keys;
  for (std::size_t i = 0; i + 1 < c.args.size(); i += 2) {
    const std::string& flag = c.args[i];
    const std::string& value = c.args[i + 1];
    if (flag == "--ticks") {
      ticks = std::stoi(value);
    } else if (flag == "--tick-mode") {
      mode = *parseTickMode(value);
    } else if (flag == "--bb") {
      bb_keys.push_back(value);
    } else if (flag == "--enum") {
      const auto [name, list] = parseKeyValue(value, "--enum");
      std::vector<std::pair<std::string, std::int64_t>> values;
      std::istringstream items(list);
      for (std::string v; std::getline(items, v, ',');) {
        values.emplace_back(v, static_cast<std::int64_t>(values.size()));
      }
      f.registerEnumValues(name, std::move(values));
    } else if (flag == "--mock") {
      const MockSpec spec = parseMockSpec(value);
      if (spec.id.rfind("Simple", 0) == 0) {
        auto counts = std::make_shared<std::map<const TreeNode*, std::size_t>>();
        f.registerSimpleAction(spec.id, [statuses = spec.statuses, counts](TreeNode& node) {
          std::size_t& k = (*counts)[&node];
          return statuses[std::min(k++, statuses.size() - 1)];
        });
      } else {
        addMock(f, spec);
      }
    } else {
      FAIL("unknown case argument " << flag);
    }
  }
  std::uint64_t tick = 0;
  try {
    Tree tree = f.createTreeFromText(c.xml, c.name);
    if (!c.init.empty()) Script::compile(c.init, tree.blackboard()).execute();
    Recorder rec;
    rec.out = &out;
    tree.addObserver(rec);
    for (tick = 1; tick <= static_cast<std::uint64_t>(ticks); ++tick) {
      const Status s = tree.tick(10.0, mode);
      out.push_back(std::to_string(tick) + " root " + std::string(toString(s)));
      for (const std::string& key : bb_keys) {
        out.push_back(std::to_string(tick) + " bb " + key + " " + show(tree.blackboard(), key));
      }
    }
  } catch (const TreeError&) {
    out.push_back(std::to_string(tick) + " error");
  }
  return out;
}

void checkFile(const std::string& file, std::size_t at_least) {
  const std::vector<Case> cases = readCases(bt_test::dataPath("btcpp/" + file));
  REQUIRE(cases.size() >= at_least);
  std::size_t same = 0;
  for (const Case& c : cases) {
    const std::vector<std::string> ours = runCase(c);
    if (ours == c.expected) {
      ++same;
      continue;
    }
    std::string diff;
    for (std::size_t i = 0; i < std::max(ours.size(), c.expected.size()); ++i) {
      const std::string a = i < c.expected.size() ? c.expected[i] : "(end)";
      const std::string b = i < ours.size() ? ours[i] : "(end)";
      diff += (a == b ? "   " : "!! ") + a + "  |  " + b + "\n";
    }
    UNSCOPED_INFO(c.name << ": BehaviorTree.CPP | ours\n" << diff);
  }
  INFO(file << ": " << same << " of " << cases.size() << " cases give BehaviorTree.CPP's trace");
  CHECK(same == cases.size());
}

}  // namespace

TEST_CASE("the hand-made trees of each rule trace like BehaviorTree.CPP 4.10.0", "[btcpp]") {
  checkFile("rules.cases", 16);
}

TEST_CASE("the coach tree runs like in BehaviorTree.CPP 4.10.0: statuses and blackboard",
          "[btcpp][coach]") {
  checkFile("coach.cases", 3);
}

TEST_CASE("random trees trace like BehaviorTree.CPP 4.10.0", "[btcpp]") {
  checkFile("random.cases", 300);
}
