#pragma once
// What a Tree owns. Members are declared so that nodes are destroyed before what they point to.
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "factory_data.h"
#include "vsss/bt/blackboard.h"
#include "vsss/bt/script.h"
#include "vsss/bt/tree.h"
#include "vsss/bt/tree_node.h"
#include "xml_document.h"

namespace vsss::bt::detail {

struct TreeData {
  std::string id;
  std::shared_ptr<TickContext> context = std::make_shared<TickContext>();
  std::shared_ptr<const EnumTable> enums;
  std::vector<std::shared_ptr<const XmlDocument>> documents;
  std::vector<std::shared_ptr<const NodeManifest>> manifests;
  std::vector<std::unique_ptr<Blackboard>> blackboards;  // [0] is the root blackboard
  std::vector<std::unique_ptr<TreeNode>> owned;
  std::vector<TreeNode*> nodes;  // depth-first order
  std::vector<SubtreeInstance> subtrees;
};

// Pre- and postcondition scripts of one node, indexed like BehaviorTree.CPP's PreCond/PostCond.
struct Conditions {
  static constexpr const char* kPreNames[4] = {"_failureIf", "_successIf", "_skipIf", "_while"};
  static constexpr const char* kPostNames[4] = {"_onHalted", "_onFailure", "_onSuccess", "_post"};
  enum Pre { kFailureIf = 0, kSuccessIf, kSkipIf, kWhile };
  enum Post { kOnHalted = 0, kOnFailure, kOnSuccess, kPost };

  std::unique_ptr<Script> pre[4];
  std::unique_ptr<Script> post[4];
  bool has_pre = false;
};

// Builds a Tree from a factory's registrations and documents.
class TreeBuilder {
 public:
  explicit TreeBuilder(const FactoryData& factory);
  Tree build(std::string_view tree_id);

 private:
  TreeNode* buildNode(const XmlElement& element, Blackboard& blackboard, const std::string& path,
                      const std::string& instance_path, int depth);
  TreeNode* buildSubTree(const XmlElement& element, const std::string& id, const std::string& name,
                         Blackboard& blackboard, const std::string& path,
                         const std::string& instance_path, int depth);
  void buildChildren(const XmlElement& element, TreeNode& node, Blackboard& blackboard,
                     const std::string& path, const std::string& instance_path, int depth);
  std::unique_ptr<Conditions> compileConditions(const XmlElement& element, Blackboard& blackboard,
                                                const std::string& who);
  std::vector<PortBinding> bindPorts(const XmlElement& element, const NodeManifest* manifest,
                                     bool check_attributes, Blackboard& blackboard,
                                     const std::string& who);
  std::uint16_t reserveUid(const XmlElement& element, const std::string& who, int depth);
  void adopt(std::unique_ptr<TreeNode> node, std::uint16_t uid);
  // Compiles the element's preconditions, builds the node and adopts it under config.uid.
  TreeNode* instantiate(const NodeBuilder& builder, const std::string& name,
                        const NodeConfig& config, const XmlElement& element, Blackboard& blackboard,
                        const std::string& who);
  const NodeManifest* keep(std::shared_ptr<const NodeManifest> manifest);

  const FactoryData& factory_;
  Tree tree_;
  TreeData* d_;
  std::vector<std::string> stack_;  // IDs of the BehaviorTrees being instantiated
  std::set<const NodeManifest*> kept_;
  std::map<std::string, std::shared_ptr<const NodeManifest>, std::less<>> subtree_manifests_;
};

// Limits that keep hostile input from exhausting the stack or memory.
inline constexpr int kMaxDepth = 256;
inline constexpr std::size_t kMaxNodes = 65535;  // UIDs are 16 bits, as in the .btlog format

}  // namespace vsss::bt::detail
