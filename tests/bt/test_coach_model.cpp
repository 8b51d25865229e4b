// strategy/trees/coach.xml carries the <TreeNodesModel> of the coach's registered nodes, and
// `vsss bt model --coach` (Factory::writeTreeNodesModel) writes one Groot2 can read.
#include <catch2/catch.hpp>

#include <map>

#include "vsss/bt/bt.h"
#include "vsss/strategy/bt_coach.h"

namespace {

using namespace vsss::bt;

std::map<std::string, const NodeManifest*> byId(const std::vector<const NodeManifest*>& list) {
  std::map<std::string, const NodeManifest*> out;
  for (const NodeManifest* m : list) out[m->id] = m;
  return out;
}

// The coach's own nodes: registered by BtCoach::registerNodes, not built in.
Factory coachFactory() {
  Factory f;
  vsss::strategy::BtCoach::registerNodes(f, nullptr);
  return f;
}

std::map<std::string, const NodeManifest*> coachNodes(const Factory& f) {
  std::vector<const NodeManifest*> own;
  for (const NodeManifest* m : f.manifests()) {
    if (!m->builtin) own.push_back(m);
  }
  return byId(own);
}

// Models read back from XML keep the type as written; compare what Groot2 shows.
void checkSame(const NodeManifest& model, const NodeManifest& registered) {
  INFO("node " << registered.id);
  CHECK(model.kind == registered.kind);
  CHECK(model.description == registered.description);
  REQUIRE(model.ports.size() == registered.ports.size());
  for (std::size_t i = 0; i < model.ports.size(); ++i) {
    const PortInfo& a = model.ports[i];
    const PortInfo& b = registered.ports[i];
    INFO("port " << b.name);
    CHECK(a.name == b.name);
    CHECK(a.direction == b.direction);
    CHECK(a.type_name == b.type_name);
    CHECK(a.default_value == b.default_value);
    CHECK(a.description == b.description);
  }
}

void checkModelsMatch(const std::vector<const NodeManifest*>& declared) {
  const Factory registered = coachFactory();
  const auto nodes = coachNodes(registered);
  const auto models = byId(declared);
  for (const auto& [id, m] : nodes) {
    INFO("registered node " << id << " has no model");
    REQUIRE(models.count(id) == 1);
    checkSame(*models.at(id), *m);
  }
  for (const auto& [id, m] : models) {
    INFO("model " << id << " names no registered coach node");
    CHECK(nodes.count(id) == 1);
  }
}

}  // namespace

TEST_CASE("coach.xml's <TreeNodesModel> is the model of the registered coach nodes") {
  Factory file;  // built-ins only: every coach node of the file is "declared only"
  file.registerBehaviorTreeFromFile(std::string(VSSS_SOURCE_DIR) + "/strategy/trees/coach.xml");
  checkModelsMatch(file.declaredOnlyModels());
}

TEST_CASE("vsss bt model --coach writes a Groot2 TreeNodesModel with every port") {
  const std::string xml = coachFactory().writeTreeNodesModel();
  CHECK(xml.rfind("<root BTCPP_format=\"4\">", 0) == 0);
  CHECK(xml.find("<TreeNodesModel>") != std::string::npos);
  // Every port carries its type; the output reads back as the same models.
  CHECK(xml.find("<input_port name=\"foul\" type=\"std::string\">") != std::string::npos);
  CHECK(xml.find("<input_port name=\"team\" type=\"std::string\" default=\"any\">") !=
        std::string::npos);
  Factory back;
  back.registerBehaviorTreeFromText(
      xml.substr(0, xml.rfind("</root>")) +
          "<BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree></root>",
      "model.xml");
  checkModelsMatch(back.declaredOnlyModels());
}

TEST_CASE("A node model that disagrees with the registered node is caught") {
  // The check above would fail on this: the team port lost its default.
  Factory file;
  file.registerBehaviorTreeFromText(
      "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Main\"><AlwaysSuccess/></BehaviorTree>"
      "<TreeNodesModel><Condition ID=\"RefereeCommandIs\">"
      "<input_port name=\"foul\" type=\"std::string\"/><input_port name=\"team\" "
      "type=\"std::string\"/><input_port name=\"half\" type=\"std::string\" default=\"any\"/>"
      "</Condition></TreeNodesModel></root>",
      "bad.xml");
  const auto models = byId(file.declaredOnlyModels());
  const Factory registered = coachFactory();
  const NodeManifest& real = *registered.manifest("RefereeCommandIs");
  const NodeManifest& bad = *models.at("RefereeCommandIs");
  CHECK(bad.ports[1].default_value != real.ports[1].default_value);
}
