#include "vsss/bt/factory.h"

#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "builtins.h"
#include "factory_data.h"
#include "tree_data.h"

namespace vsss::bt {

Factory::Factory() : d_(std::make_unique<detail::FactoryData>()) {
  detail::registerControlNodes(*this);
  detail::registerDecoratorNodes(*this);
  detail::registerLeafNodes(*this);
}

Factory::Factory(const Factory& other) : d_(std::make_unique<detail::FactoryData>(*other.d_)) {}

Factory& Factory::operator=(const Factory& other) {
  if (this != &other) d_ = std::make_unique<detail::FactoryData>(*other.d_);
  return *this;
}

Factory::Factory(Factory&&) noexcept = default;
Factory& Factory::operator=(Factory&&) noexcept = default;
Factory::~Factory() = default;

void Factory::registerBuilder(NodeManifest manifest, NodeBuilder builder) {
  if (manifest.id.empty()) throw std::invalid_argument("a node type needs a non-empty ID");
  if (d_->nodes.count(manifest.id) != 0) {
    throw std::invalid_argument("node ID '" + manifest.id + "' is already registered");
  }
  if (manifest.id == "SubTree" || manifest.id == "BehaviorTree" || manifest.id == "root") {
    throw std::invalid_argument("node ID '" + manifest.id + "' is reserved by the XML format");
  }
  if (!builder) throw std::invalid_argument("node ID '" + manifest.id + "' has no builder");
  for (std::size_t i = 0; i < manifest.ports.size(); ++i) {
    const std::string& name = manifest.ports[i].name;
    if (name.empty() || name.front() == '_' || name == "name" || name == "ID") {
      throw std::invalid_argument("node ID '" + manifest.id + "': invalid port name '" + name +
                                  "'");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (manifest.ports[j].name == name) {
        throw std::invalid_argument("node ID '" + manifest.id + "' declares port '" + name +
                                    "' twice");
      }
    }
  }
  auto shared = std::make_shared<const NodeManifest>(std::move(manifest));
  const std::string id = shared->id;
  d_->nodes.emplace(id, detail::Registration{std::move(shared), std::move(builder)});
}

void Factory::registerSimple(std::string id, NodeKind kind, SimpleTick fn, PortsList ports) {
  NodeManifest m;
  m.id = std::move(id);
  m.kind = kind;
  m.ports = std::move(ports);
  setDefaultChildren(m);
  if (kind == NodeKind::Condition) {
    registerBuilder(
        std::move(m), [fn = std::move(fn)](const std::string& name, const NodeConfig& config) {
          return std::unique_ptr<TreeNode>(std::make_unique<SimpleConditionNode>(name, config, fn));
        });
  } else {
    registerBuilder(
        std::move(m), [fn = std::move(fn)](const std::string& name, const NodeConfig& config) {
          return std::unique_ptr<TreeNode>(std::make_unique<SimpleActionNode>(name, config, fn));
        });
  }
}

void Factory::registerEnumValues(std::string type_name,
                                 std::vector<std::pair<std::string, std::int64_t>> values,
                                 std::type_index cpp_type) {
  EnumInfo info;
  info.name = std::move(type_name);
  info.values = std::move(values);
  info.cpp_type = cpp_type;
  // Copy on write: trees already created keep the table they were made with.
  auto table = std::make_shared<EnumTable>(*d_->enums);
  table->add(std::move(info));
  d_->enums = std::move(table);
}

void Factory::substitute(std::string id, NodeBuilder builder, NodeKind kind) {
  if (!builder) throw std::invalid_argument("substitution for '" + id + "' has no builder");
  auto m = std::make_shared<NodeManifest>();
  m->id = id;
  m->kind = kind;
  if (auto r = d_->nodes.find(id); r != d_->nodes.end()) m->ports = r->second.manifest->ports;
  d_->substitutions[std::move(id)] = detail::Registration{std::move(m), std::move(builder)};
}

void Factory::registerBehaviorTreeFromFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw TreeError(file.string(), 0, "", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  registerBehaviorTreeFromText(text.str(), file.string());
}

void Factory::registerBehaviorTreeFromText(std::string_view xml, std::string source_name) {
  detail::loadDocument(*d_, detail::parseXml(xml, std::move(source_name)));
}

std::vector<std::string> Factory::registeredBehaviorTrees() const {
  std::vector<std::string> out;
  for (const auto& [id, def] : d_->trees) out.push_back(id);
  return out;
}

std::string Factory::mainTreeId() const {
  for (const auto& doc : d_->documents) {
    if (!doc.main_tree.empty()) return doc.main_tree;
  }
  if (d_->trees.size() == 1) return d_->trees.begin()->first;
  if (d_->documents.size() == 1) return detail::mainTreeOf(d_->documents.front());
  if (d_->trees.empty()) throw TreeError("no BehaviorTree is registered");
  std::string ids;
  for (const auto& [id, def] : d_->trees) ids += (ids.empty() ? "" : ", ") + id;
  throw TreeError("no main tree: several BehaviorTrees are registered (" + ids +
                  ") and no document names main_tree_to_execute");
}

Tree Factory::createTree(std::string_view tree_id) const {
  return detail::TreeBuilder(*d_).build(tree_id);
}

Tree Factory::createTreeFromFile(const std::filesystem::path& file) {
  registerBehaviorTreeFromFile(file);
  return createTree(detail::mainTreeOf(d_->documents.back()));
}

Tree Factory::createTreeFromText(std::string_view xml, std::string source_name) {
  registerBehaviorTreeFromText(xml, std::move(source_name));
  return createTree(detail::mainTreeOf(d_->documents.back()));
}

const NodeManifest* Factory::manifest(std::string_view id) const {
  auto it = d_->nodes.find(id);
  return it == d_->nodes.end() ? nullptr : it->second.manifest.get();
}

std::vector<const NodeManifest*> Factory::manifests() const {
  std::vector<const NodeManifest*> out;
  for (const auto& [id, r] : d_->nodes) out.push_back(r.manifest.get());
  return out;
}

std::vector<const NodeManifest*> Factory::declaredOnlyModels() const {
  std::vector<const NodeManifest*> out;
  for (const auto& [id, m] : d_->models) {
    if (m->kind != NodeKind::SubTree && d_->nodes.count(id) == 0) out.push_back(m.get());
  }
  return out;
}

const EnumTable& Factory::enums() const {
  return *d_->enums;
}

namespace detail {

std::string portTypeName(const PortInfo& p, const EnumTable& enums) {
  if (!p.type_name.empty()) return p.type_name;
  if (p.type == Type::Enum) {
    if (const EnumInfo* info = enums.byType(p.enum_type)) return info->name;
  }
  return {};
}

void addModelXml(tinyxml2::XMLDocument& doc, tinyxml2::XMLElement& parent, const NodeManifest& m,
                 const EnumTable& enums) {
  const std::string tag(toString(m.kind));
  tinyxml2::XMLElement* e = doc.NewElement(tag.c_str());
  e->SetAttribute("ID", m.id.c_str());
  for (const PortInfo& p : m.ports) {
    const char* port_tag = p.direction == PortDirection::Input    ? "input_port"
                           : p.direction == PortDirection::Output ? "output_port"
                                                                  : "inout_port";
    tinyxml2::XMLElement* pe = doc.NewElement(port_tag);
    pe->SetAttribute("name", p.name.c_str());
    const std::string type = portTypeName(p, enums);
    if (!type.empty()) pe->SetAttribute("type", type.c_str());
    if (p.default_value) pe->SetAttribute("default", p.default_value->c_str());
    if (!p.description.empty()) pe->SetText(p.description.c_str());
    e->InsertEndChild(pe);
  }
  if (!m.description.empty()) {  // as BehaviorTree.CPP writes a manifest's metadata
    tinyxml2::XMLElement* fields = doc.NewElement("MetadataFields");
    tinyxml2::XMLElement* d = doc.NewElement("Metadata");
    d->SetAttribute("description", m.description.c_str());
    fields->InsertEndChild(d);
    e->InsertEndChild(fields);
  }
  parent.InsertEndChild(e);
}

}  // namespace detail

std::string Factory::writeTreeNodesModel(bool include_builtins) const {
  tinyxml2::XMLDocument doc;
  tinyxml2::XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertFirstChild(root);
  tinyxml2::XMLElement* models = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(models);
  for (const auto& [id, r] : d_->nodes) {
    if (include_builtins || !r.manifest->builtin) {
      detail::addModelXml(doc, *models, *r.manifest, *d_->enums);
    }
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return std::string(printer.CStr());
}

}  // namespace vsss::bt
