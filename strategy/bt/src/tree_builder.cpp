// Instantiating a BehaviorTree: nodes, port bindings, subtree blackboards and the load-time checks.
#include <algorithm>
#include <map>
#include <set>

#include "builtins.h"
#include "factory_data.h"
#include "tree_data.h"
#include "vsss/bt/suggest.h"

namespace vsss::bt::detail {

namespace {

[[noreturn]] void failAt(const XmlElement& e, const std::string& who, const std::string& detail) {
  throw TreeError(*e.file, e.line, who, detail);
}

bool isExplicitTag(const std::string& tag) {
  return tag == "Action" || tag == "Condition" || tag == "Control" || tag == "Decorator";
}

std::string nodeName(const XmlElement& e) {
  if (const std::string* name = e.attribute("name")) return *name;
  if (isExplicitTag(e.tag) || e.tag == "SubTree") {
    if (const std::string* id = e.attribute("ID")) return *id;
  }
  return e.tag;
}

bool isScriptAttribute(std::string_view name) {
  for (const char* n : Conditions::kPreNames) {
    if (name == n) return true;
  }
  for (const char* n : Conditions::kPostNames) {
    if (name == n) return true;
  }
  return false;
}

// Attributes that are not ports: the name, the ID of the explicit form, Groot2's metadata and
// the pre/postcondition scripts.
bool isReserved(std::string_view name) {
  return name == "name" || name == "ID" || name == "_uid" || name == "_fullpath" ||
         isScriptAttribute(name);
}

const std::string kScriptAttributes =
    "preconditions: _skipIf, _failureIf, _successIf, _while; postconditions: _onSuccess, "
    "_onFailure, _post, _onHalted";

// "{key}" -> key, "{=}" -> the port's own name; nullopt for a literal.
std::optional<std::string> blackboardKey(std::string_view text, std::string_view port_name) {
  const auto first = text.find_first_not_of(' ');
  if (first == std::string_view::npos) return std::nullopt;
  const auto last = text.find_last_not_of(' ');
  const std::string_view s = text.substr(first, last - first + 1);
  if (s.size() < 3 || s.front() != '{' || s.back() != '}') return std::nullopt;
  const std::string_view key = s.substr(1, s.size() - 2);
  if (key == "=") return std::string(port_name);
  return std::string(key);
}

void checkKey(const std::string& key, const XmlElement& e, const std::string& who,
              std::string_view port) {
  const bool bad = key.empty() || key == "@" || key.find_first_of("{} ") != std::string::npos;
  if (bad) {
    failAt(e, who,
           "port '" + std::string(port) + "': invalid blackboard reference '{" + key + "}'");
  }
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

// The closest registered name to `id` (the keys of `known`), as a "did you mean" hint.
template <class Map>
std::string suggestion(std::string_view id, const Map& known) {
  std::vector<std::string_view> names;
  for (const auto& entry : known) names.push_back(entry.first);
  return didYouMean(id, names);
}

std::string childrenExpectation(const NodeManifest& m) {
  if (m.max_children == 0) {
    return m.kind == NodeKind::Condition ? "a condition takes none" : "an action takes none";
  }
  if (m.min_children == m.max_children) return "needs exactly " + std::to_string(m.min_children);
  if (m.max_children < 0) return "needs at least " + std::to_string(m.min_children);
  return "needs " + std::to_string(m.min_children) + " to " + std::to_string(m.max_children);
}

std::string portSummary(const PortInfo& p, const EnumInfo* info) {
  std::string out = " (";
  out += p.direction == PortDirection::Input    ? "input"
         : p.direction == PortDirection::Output ? "output"
                                                : "bidirectional";
  if (p.type != Type::Any) out += " " + typeName(p.type, info);
  if (!p.description.empty()) out += ": " + p.description;
  return out + ")";
}

std::string declaredPorts(const NodeManifest& m) {
  if (m.ports.empty()) return " (" + m.id + " declares no ports)";
  std::vector<std::string> names;
  for (const auto& p : m.ports) names.push_back(p.name);
  return " (declared: " + joined(names) + ")";
}

}  // namespace

TreeBuilder::TreeBuilder(const FactoryData& factory) : factory_(factory), d_(nullptr) {}

Tree TreeBuilder::build(std::string_view tree_id) {
  const auto def = factory_.trees.find(tree_id);
  if (def == factory_.trees.end()) {
    std::vector<std::string> ids;
    for (const auto& [id, t] : factory_.trees) ids.push_back(id);
    throw TreeError("unknown BehaviorTree '" + std::string(tree_id) +
                    "' (registered: " + joined(ids) + ")");
  }
  tree_.d_ = std::make_unique<TreeData>();
  d_ = tree_.d_.get();
  d_->id = std::string(tree_id);
  d_->enums = factory_.enums;
  for (const auto& doc : factory_.documents) d_->documents.push_back(doc.xml);
  d_->blackboards.push_back(std::make_unique<Blackboard>(d_->enums.get()));
  d_->subtrees.push_back({d_->id, "", nullptr});
  stack_ = {d_->id};
  const XmlElement& root = def->second.element->children.front();
  d_->subtrees.front().root = buildNode(root, *d_->blackboards.front(), nodeName(root), "", 0);
  return std::move(tree_);
}

std::uint16_t TreeBuilder::reserveUid(const XmlElement& e, const std::string& who, int depth) {
  if (depth > kMaxDepth) {
    failAt(e, who, "the tree is nested more than " + std::to_string(kMaxDepth) + " levels deep");
  }
  if (d_->nodes.size() >= kMaxNodes) {
    failAt(e, who, "the tree has more than " + std::to_string(kMaxNodes) + " nodes");
  }
  d_->nodes.push_back(nullptr);
  return static_cast<std::uint16_t>(d_->nodes.size());
}

void TreeBuilder::adopt(std::unique_ptr<TreeNode> node, std::uint16_t uid) {
  d_->nodes[uid - 1] = node.get();
  d_->owned.push_back(std::move(node));
}

const NodeManifest* TreeBuilder::keep(std::shared_ptr<const NodeManifest> manifest) {
  const NodeManifest* raw = manifest.get();
  if (kept_.insert(raw).second) d_->manifests.push_back(std::move(manifest));
  return raw;
}

std::unique_ptr<Conditions> TreeBuilder::compileConditions(const XmlElement& e, Blackboard& bb,
                                                           const std::string& who) {
  std::unique_ptr<Conditions> c;
  auto compile = [&](const char* attribute) -> std::unique_ptr<Script> {
    const std::string* code = e.attribute(attribute);
    if (code == nullptr) return nullptr;
    if (c == nullptr) c = std::make_unique<Conditions>();
    try {
      return std::make_unique<Script>(Script::compile(*code, bb));
    } catch (const TreeError& err) {
      failAt(e, who, std::string(attribute) + ": " + err.detail());
    }
  };
  for (int i = 0; i < 4; ++i) {
    auto pre = compile(Conditions::kPreNames[i]);
    if (pre != nullptr) {
      c->pre[i] = std::move(pre);
      c->has_pre = true;
    }
    auto post = compile(Conditions::kPostNames[i]);
    if (post != nullptr) c->post[i] = std::move(post);
  }
  return c;
}

std::vector<PortBinding> TreeBuilder::bindPorts(const XmlElement& e, const NodeManifest* manifest,
                                                bool check_attributes, Blackboard& bb,
                                                const std::string& who) {
  for (const auto& a : e.attributes) {
    if (isReserved(a.name) || (a.name == "_autoremap" && e.tag == "SubTree")) continue;
    if (a.name.front() == '_') {
      failAt(e, who, "unknown attribute '" + a.name + "' (" + kScriptAttributes + ")");
    }
    if (check_attributes && manifest != nullptr) {
      if (manifest->port(a.name) == nullptr) {
        failAt(
            e, who,
            "port '" + a.name + "' is not declared by " + manifest->id + declaredPorts(*manifest));
      }
    }
  }
  std::vector<PortBinding> out;
  if (manifest == nullptr) return out;
  out.reserve(manifest->ports.size());
  for (const PortInfo& p : manifest->ports) {
    PortBinding b;
    b.info = &p;
    if (p.type == Type::Enum) {
      b.enum_info = p.enum_type != typeid(void) ? d_->enums->byType(p.enum_type)
                                                : d_->enums->byName(p.type_name);
      if (b.enum_info == nullptr) {
        failAt(e, who,
               "port '" + p.name +
                   "' has an enum type that is not registered "
                   "(Factory::registerEnum)");
      }
    }
    const std::string* text = e.attribute(p.name);
    if (text == nullptr && p.default_value) {
      text = &*p.default_value;
      b.defaulted = true;
    }
    if (text == nullptr) {
      if (p.required()) {
        failAt(e, who, "missing required port '" + p.name + "'" + portSummary(p, b.enum_info));
      }
      out.push_back(std::move(b));
      continue;
    }
    b.text = *text;
    if (auto key = blackboardKey(*text, p.name)) {
      checkKey(*key, e, who, p.name);
      Entry& entry = bb.entry(*key);
      try {
        entry.declare(p.type, b.enum_info);
      } catch (const TreeError& err) {
        failAt(e, who,
               "port '" + p.name + "' (" + typeName(p.type, b.enum_info) + ") cannot use {" + *key +
                   "}: " + err.detail());
      }
      entry.markDeclared();
      b.entry = &entry;
    } else if (p.direction == PortDirection::Output) {
      failAt(e, who,
             "output port '" + p.name + "' needs a blackboard reference like {key}, got '" + *text +
                 "'");
    } else {
      try {
        b.literal = parseValue(*text, p.type, b.enum_info);
      } catch (const std::invalid_argument& err) {
        failAt(e, who, "port '" + p.name + "': " + err.what());
      }
    }
    out.push_back(std::move(b));
  }
  return out;
}

namespace {

std::unique_ptr<TreeNode> construct(const NodeBuilder& builder, const std::string& name,
                                    const NodeConfig& config, const XmlElement& e,
                                    const std::string& who) {
  std::unique_ptr<TreeNode> node;
  try {
    node = builder(name, config);
  } catch (const TreeError& err) {
    if (err.located()) throw;
    failAt(e, who, err.detail());
  } catch (const std::exception& err) {
    failAt(e, who, err.what());
  }
  if (node == nullptr) failAt(e, who, "the registered builder made no node");
  return node;
}

}  // namespace

TreeNode* TreeBuilder::instantiate(const NodeBuilder& builder, const std::string& name,
                                   const NodeConfig& config, const XmlElement& e, Blackboard& bb,
                                   const std::string& who) {
  auto conditions = compileConditions(e, bb, who);
  auto node = construct(builder, name, config, e, who);
  node->conditions_ = std::move(conditions);
  TreeNode* raw = node.get();
  adopt(std::move(node), config.uid);
  return raw;
}

TreeNode* TreeBuilder::buildNode(const XmlElement& e, Blackboard& bb, const std::string& path,
                                 const std::string& instance_path, int depth) {
  const bool is_subtree = e.tag == "SubTree";
  const bool is_explicit = isExplicitTag(e.tag);
  const std::string* id_attr = e.attribute("ID");
  const std::string name = nodeName(e);
  std::string id = e.tag;
  if (is_subtree || is_explicit) {
    if (id_attr == nullptr || id_attr->empty()) {
      throw TreeError(*e.file, e.line, "", "<" + e.tag + "> needs an ID attribute");
    }
    id = *id_attr;
  }
  const std::string who = "node '" + name + "' (" + (is_subtree ? "SubTree " : "ID ") + id + ")";
  if (!is_subtree && !is_explicit && id_attr != nullptr) {
    failAt(e, who, "attribute ID is not allowed in the compact form <" + e.tag + ">");
  }

  if (auto sub = factory_.substitutions.find(id); sub != factory_.substitutions.end()) {
    const NodeManifest* original = nullptr;
    if (!is_subtree) {
      if (auto r = factory_.nodes.find(id); r != factory_.nodes.end()) {
        original = r->second.manifest.get();
      } else if (auto m = factory_.models.find(id); m != factory_.models.end()) {
        original = m->second.get();
      }
    }
    if (!e.children.empty()) {
      failAt(e, who,
             "wrong number of children: a mocked node is a leaf, has " +
                 std::to_string(e.children.size()));
    }
    const std::uint16_t uid = reserveUid(e, who, depth);
    NodeConfig config{&bb,
                      d_->context.get(),
                      keep(sub->second.manifest),
                      &e,
                      bindPorts(e, original, original != nullptr, bb, who),
                      path,
                      uid};
    return instantiate(sub->second.builder, name, config, e, bb, who);
  }
  if (is_subtree) return buildSubTree(e, id, name, bb, path, instance_path, depth);

  const auto reg = factory_.nodes.find(id);
  if (reg == factory_.nodes.end()) {
    if (auto m = factory_.models.find(id);
        m != factory_.models.end() && m->second->kind != NodeKind::SubTree) {
      failAt(e, who, "node ID '" + id + "' is declared in <TreeNodesModel> but not registered");
    }
    failAt(e, who, "unknown node ID '" + id + "'" + suggestion(id, factory_.nodes));
  }
  const NodeManifest& m = *reg->second.manifest;
  const auto children = static_cast<int>(e.children.size());
  if (children < m.min_children || (m.max_children >= 0 && children > m.max_children)) {
    failAt(e, who,
           "wrong number of children: " + childrenExpectation(m) + ", has " +
               std::to_string(children));
  }
  const std::uint16_t uid = reserveUid(e, who, depth);
  NodeConfig config{
      &bb, d_->context.get(), keep(reg->second.manifest), &e, bindPorts(e, &m, true, bb, who), path,
      uid};
  TreeNode* raw = instantiate(reg->second.builder, name, config, e, bb, who);
  if (m.kind == NodeKind::Control && dynamic_cast<ControlNode*>(raw) == nullptr) {
    failAt(e, who, "is registered as a control node but does not derive from ControlNode");
  }
  if (m.kind == NodeKind::Decorator && dynamic_cast<DecoratorNode*>(raw) == nullptr) {
    failAt(e, who, "is registered as a decorator but does not derive from DecoratorNode");
  }
  buildChildren(e, *raw, bb, path, instance_path, depth);
  try {
    raw->onLoaded();
  } catch (const TreeError& err) {
    if (err.located()) throw;
    failAt(e, who, err.detail());
  }
  return raw;
}

void TreeBuilder::buildChildren(const XmlElement& e, TreeNode& node, Blackboard& bb,
                                const std::string& path, const std::string& instance_path,
                                int depth) {
  std::vector<std::string> names;
  std::map<std::string, int> count;
  for (const XmlElement& child : e.children) {
    names.push_back(nodeName(child));
    ++count[names.back()];
  }
  auto* control = dynamic_cast<ControlNode*>(&node);
  auto* decorator = dynamic_cast<DecoratorNode*>(&node);
  for (std::size_t i = 0; i < e.children.size(); ++i) {
    std::string child_path = path + "/" + names[i];
    if (count[names[i]] > 1) child_path += "[" + std::to_string(i) + "]";
    TreeNode* child = buildNode(e.children[i], bb, child_path, instance_path, depth + 1);
    if (control != nullptr) control->addChild(child);
    if (decorator != nullptr) decorator->setChild(child);
  }
}

TreeNode* TreeBuilder::buildSubTree(const XmlElement& e, const std::string& id,
                                    const std::string& name, Blackboard& bb,
                                    const std::string& path, const std::string& instance_path,
                                    int depth) {
  const std::string who = "node '" + name + "' (SubTree " + id + ")";
  if (!e.children.empty()) {
    failAt(
        e, who,
        "wrong number of children: a SubTree takes none, has " + std::to_string(e.children.size()));
  }
  const auto def = factory_.trees.find(id);
  if (def == factory_.trees.end()) {
    std::vector<std::string> ids;
    for (const auto& [tree_id, t] : factory_.trees) ids.push_back(tree_id);
    failAt(e, who,
           "unknown BehaviorTree '" + id + "' (registered: " + joined(ids) + ")" +
               suggestion(id, factory_.trees));
  }
  if (std::find(stack_.begin(), stack_.end(), id) != stack_.end()) {
    std::string chain;
    for (const auto& s : stack_) chain += s + " -> ";
    failAt(e, who, "recursive subtree: " + chain + id);
  }
  const std::uint16_t uid = reserveUid(e, who, depth);

  bool autoremap = false;
  std::vector<std::pair<std::string, std::string>> remaps;
  for (const auto& a : e.attributes) {
    if (isReserved(a.name)) continue;
    if (a.name == "_autoremap") {
      try {
        autoremap = std::get<bool>(parseValue(a.value, Type::Bool));
      } catch (const std::invalid_argument& err) {
        failAt(e, who, "_autoremap: " + std::string(err.what()));
      }
      continue;
    }
    if (a.name.front() == '_') {
      failAt(e, who, "unknown attribute '" + a.name + "' (_autoremap, " + kScriptAttributes + ")");
    }
    remaps.emplace_back(a.name, a.value);
  }
  std::shared_ptr<const NodeManifest> model;
  if (auto m = factory_.models.find(id);
      m != factory_.models.end() && m->second->kind == NodeKind::SubTree) {
    model = m->second;
  }
  if (model != nullptr && !autoremap) {
    for (const PortInfo& p : model->ports) {
      const bool given = std::any_of(remaps.begin(), remaps.end(),
                                     [&](const auto& r) { return r.first == p.name; });
      if (given) continue;
      if (!p.default_value) {
        failAt(e, who,
               "missing required port '" + p.name +
                   "' (declared by the <TreeNodesModel> of SubTree " + id + ")");
      }
      remaps.emplace_back(p.name, *p.default_value);
    }
  }

  d_->blackboards.push_back(std::make_unique<Blackboard>(d_->enums.get(), &bb));
  Blackboard& inner = *d_->blackboards.back();
  inner.setAutoRemap(autoremap);
  for (const auto& [port, value] : remaps) {
    if (auto key = blackboardKey(value, port)) {
      checkKey(*key, e, who, port);
      inner.addRemapping(port, *key);
    } else {
      inner.localEntry(port).assignText(value);
    }
  }

  auto& manifest = subtree_manifests_[id];
  if (manifest == nullptr) {
    auto m = std::make_shared<NodeManifest>();
    m->id = id;
    m->kind = NodeKind::SubTree;
    if (model != nullptr) m->ports = model->ports;
    manifest = std::move(m);
  }
  NodeConfig config{&bb, d_->context.get(), keep(manifest), &e, {}, path, uid};
  auto node = std::make_unique<SubTreeNode>(name, config);
  node->conditions_ = compileConditions(e, bb, who);
  SubTreeNode* raw = node.get();
  adopt(std::move(node), uid);

  std::string instance = instance_path.empty() ? "" : instance_path + "/";
  instance += e.attribute("name") != nullptr ? name : id + "::" + std::to_string(uid);
  const std::size_t index = d_->subtrees.size();
  d_->subtrees.push_back({id, instance, nullptr});
  stack_.push_back(id);
  const XmlElement& root = def->second.element->children.front();
  TreeNode* child = buildNode(root, inner, path + "/" + nodeName(root), instance, depth + 1);
  stack_.pop_back();
  d_->subtrees[index].root = child;
  raw->setChild(child);
  return raw;
}

}  // namespace vsss::bt::detail
