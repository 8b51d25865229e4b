// Reading a document's <root>: its BehaviorTrees and its <TreeNodesModel>.
#include <algorithm>

#include "factory_data.h"

namespace vsss::bt::detail {

namespace {

[[noreturn]] void fail(const XmlElement& at, const std::string& detail) {
  throw TreeError(*at.file, at.line, "", detail);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

Type typeFromModel(const std::string& name) {
  static const char* const kInts[] = {
      "int",       "unsigned int", "unsigned",       "long",    "unsigned long",
      "long long", "int64_t",      "uint64_t",       "int32_t", "uint32_t",
      "size_t",    "short",        "unsigned short", "int8_t",  "uint8_t",
      "int16_t",   "uint16_t"};
  if (name == "bool") return Type::Bool;
  if (name == "double" || name == "float") return Type::Double;
  if (name == "std::string" || name == "string") return Type::String;
  if (std::find(std::begin(kInts), std::end(kInts), name) != std::end(kInts)) return Type::Int;
  return Type::Any;
}

std::shared_ptr<const NodeManifest> readModel(const XmlElement& e, NodeKind kind) {
  const std::string* id = e.attribute("ID");
  if (id == nullptr || id->empty()) fail(e, "<" + e.tag + "> in <TreeNodesModel> needs an ID");
  if (kind != NodeKind::SubTree && (*id == "SubTree" || *id == "BehaviorTree" || *id == "root")) {
    fail(e, "<" + e.tag + " ID=\"" + *id +
                "\"> in <TreeNodesModel>: the ID is reserved by the "
                "XML format");
  }
  auto m = std::make_shared<NodeManifest>();
  m->id = *id;
  m->kind = kind;
  setDefaultChildren(*m);
  for (const XmlElement& p : e.children) {
    PortDirection direction;
    if (p.tag == "input_port") {
      direction = PortDirection::Input;
    } else if (p.tag == "output_port") {
      direction = PortDirection::Output;
    } else if (p.tag == "inout_port") {
      direction = PortDirection::InOut;
    } else {
      if (p.tag == "description") m->description = p.text;
      if (p.tag == "MetadataFields") {
        for (const XmlElement& field : p.children) {
          if (const std::string* d = field.attribute("description")) m->description = *d;
        }
      }
      continue;  // other editor data
    }
    const std::string* name = p.attribute("name");
    if (name == nullptr || name->empty()) {
      fail(p, "<" + p.tag + "> of '" + *id + "' in <TreeNodesModel> needs a name");
    }
    if (name->front() == '_' || *name == "name" || *name == "ID") {
      fail(p, "'" + *id + "' in <TreeNodesModel>: invalid port name '" + *name +
                  "' (names starting with '_', 'name' and 'ID' are attributes of every node)");
    }
    if (m->port(*name) != nullptr) fail(p, "'" + *id + "' declares port '" + *name + "' twice");
    PortInfo port;
    port.name = *name;
    port.direction = direction;
    if (const std::string* type = p.attribute("type")) {
      port.type_name = *type;
      port.type = typeFromModel(*type);
    }
    if (const std::string* def = p.attribute("default")) port.default_value = *def;
    port.description = p.text;
    if (const std::string* d = p.attribute("description");
        d != nullptr && port.description.empty()) {
      port.description = *d;
    }
    m->ports.push_back(std::move(port));
  }
  return m;
}

void readModels(const XmlElement& models,
                std::map<std::string, std::shared_ptr<const NodeManifest>, std::less<>>& out) {
  for (const XmlElement& e : models.children) {
    NodeKind kind;
    if (e.tag == "Action") {
      kind = NodeKind::Action;
    } else if (e.tag == "Condition") {
      kind = NodeKind::Condition;
    } else if (e.tag == "Control") {
      kind = NodeKind::Control;
    } else if (e.tag == "Decorator") {
      kind = NodeKind::Decorator;
    } else if (e.tag == "SubTree") {
      kind = NodeKind::SubTree;
    } else {
      continue;  // editor-specific elements
    }
    auto m = readModel(e, kind);
    out.emplace(m->id, std::move(m));
  }
}

}  // namespace

const LoadedDocument& loadDocument(FactoryData& data, std::shared_ptr<const XmlDocument> xml) {
  const XmlElement& root = xml->root;
  if (root.tag != "root") fail(root, "the root element must be <root>, found <" + root.tag + ">");
  if (const std::string* format = root.attribute("BTCPP_format"); format && *format != "4") {
    fail(root, "unsupported BTCPP_format '" + *format +
                   "': this engine reads BehaviorTree.CPP v4 trees (BTCPP_format=\"4\")");
  }
  LoadedDocument doc;
  doc.xml = xml;
  if (const std::string* main = root.attribute("main_tree_to_execute")) doc.main_tree = *main;

  const auto tree_count =
      std::count_if(root.children.begin(), root.children.end(),
                    [](const XmlElement& e) { return e.tag == "BehaviorTree"; });
  std::map<std::string, TreeDefinition, std::less<>> trees;
  std::map<std::string, std::shared_ptr<const NodeManifest>, std::less<>> models;
  int model_sections = 0;
  for (const XmlElement& e : root.children) {
    if (e.tag == "BehaviorTree") {
      const std::string* id_attr = e.attribute("ID");
      if (id_attr == nullptr && tree_count > 1) {
        fail(e, "<BehaviorTree> needs an ID when a file has several trees");
      }
      const std::string id = id_attr != nullptr ? *id_attr : "MainTree";
      if (id.empty()) fail(e, "<BehaviorTree> has an empty ID");
      if (e.children.size() != 1) {
        fail(e, "<BehaviorTree ID=\"" + id + "\"> must have exactly 1 child node, has " +
                    std::to_string(e.children.size()));
      }
      const TreeDefinition* first = nullptr;
      if (auto it = data.trees.find(id); it != data.trees.end()) first = &it->second;
      if (auto it = trees.find(id); it != trees.end()) first = &it->second;
      if (first != nullptr) {
        fail(e, "BehaviorTree '" + id + "' is defined twice (first at " + *first->element->file +
                    ":" + std::to_string(first->element->line) + ")");
      }
      trees.emplace(id, TreeDefinition{xml, &e});
      doc.tree_ids.push_back(id);
    } else if (e.tag == "TreeNodesModel") {
      if (++model_sections > 1) fail(e, "a file may have only one <TreeNodesModel>");
      readModels(e, models);
    } else if (e.tag == "include") {
      fail(e,
           "<include> is not supported: register each file with "
           "Factory::registerBehaviorTreeFromFile");
    } else {
      fail(e, "unexpected element <" + e.tag +
                  "> in <root> (expected <BehaviorTree> or <TreeNodesModel>)");
    }
  }
  if (!doc.main_tree.empty() && trees.count(doc.main_tree) == 0 &&
      data.trees.count(doc.main_tree) == 0) {
    fail(root, "main_tree_to_execute '" + doc.main_tree +
                   "' names no BehaviorTree (trees: " + joined(doc.tree_ids) + ")");
  }
  data.trees.merge(trees);
  data.models.merge(models);  // a model registered earlier wins
  data.documents.push_back(std::move(doc));
  return data.documents.back();
}

std::string mainTreeOf(const LoadedDocument& doc) {
  const XmlElement& root = doc.xml->root;
  if (!doc.main_tree.empty()) return doc.main_tree;
  if (doc.tree_ids.size() == 1) return doc.tree_ids.front();
  if (doc.tree_ids.empty()) fail(root, "the file has no <BehaviorTree>");
  fail(root, "no main tree: the file has several BehaviorTrees (" + joined(doc.tree_ids) +
                 ") and no main_tree_to_execute");
}

}  // namespace vsss::bt::detail
