// libFuzzer target for the tree loader: parse, instantiate, tick, dump. Any exception other than
// vsss::bt::TreeError (bad input) is a bug, and so is any sanitizer report. See docs/BT.md.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "vsss/bt/bt.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vsss::bt;
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  Factory factory;
  factory.registerEnumValues("Color", {{"red", 0}, {"green", 1}, {"blue", 2}});
  factory.registerSimpleCondition(
      "IsTrue", [] { return true; },
      {InputPort<int>("n", 0, "a number"), InputPort<double>("x", 0.5, "a real")});
  factory.registerSimpleAction(
      "Write",
      [](TreeNode& node) {
        node.setOutput("out", node.getInput<int>("n"));
        return Status::Success;
      },
      {InputPort<int>("n", 1, "a number"), OutputPort<int>("out", "the number")});
  addMock(factory, parseMockSpec("Mock=R,S,F"));
  try {
    factory.registerBehaviorTreeFromText(xml, "fuzz.xml");
    addPlaceholders(factory);
    Tree tree = factory.createMainTree();
    TransitionRecorder recorder(64);
    tree.addObserver(recorder);
    // Every tick mode: tickOnce and tickWhileRunning are bounded (kMaxRootTicksPerCall).
    for (int i = 0; i < 4; ++i) tree.tick(10.0);
    tree.tick(10.0, TickMode::Once);
    tree.tick(10.0, TickMode::WhileRunning);
    (void)tree.dump({true, true});
    (void)tree.activePath();
    (void)writeTreeToXml(tree);
    tree.halt();
  } catch (const TreeError&) {
    // Rejected input: the expected outcome for most fuzz inputs.
  }
  return 0;
}
