#include "prompts_to_pavement/bt/patch_slot.hpp"

#include <chrono>

#include <tinyxml2.h>

#include "prompts_to_pavement/bt/logger.hpp"
#include "prompts_to_pavement/bt/subtree.hpp"

namespace p2p::bt {

namespace {

/// The definition of the tree `id` in the document `xml` as a bare <BehaviorTree>.
std::optional<std::string> treeDefinition(const std::string& xml, const std::string& id) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS || !document.RootElement()) {
    return std::nullopt;
  }
  for (const tinyxml2::XMLElement* tree = document.RootElement()->FirstChildElement("BehaviorTree");
       tree; tree = tree->NextSiblingElement("BehaviorTree")) {
    const char* tree_id = tree->Attribute("ID");
    if (!tree_id || id != tree_id) continue;
    tinyxml2::XMLPrinter printer;
    tree->Accept(&printer);
    return std::string(printer.CStr());
  }
  return std::nullopt;
}

}  // namespace

/// Notes the first SUCCESS of an instance of the slot once it is armed (a patch is in it).
class PatchSlot::Watch : public TransitionLogger {
 public:
  explicit Watch(std::string slot_id) : slot_id_(std::move(slot_id)) {}
  void onTransition(Duration timestamp, const TreeNode& node, NodeStatus /*previous*/,
                    NodeStatus current) override {
    if (!armed || done || current != NodeStatus::SUCCESS || node.type() != NodeType::SubTree) {
      return;
    }
    if (static_cast<const SubTreeNode&>(node).subtreeId() != slot_id_) return;
    done = std::chrono::duration<double>(timestamp).count();
  }
  bool armed = false;
  std::optional<double> done;

 private:
  std::string slot_id_;
};

PatchSlot::PatchSlot(Tree& tree, std::string slot_id)
    : tree_(tree), slot_id_(std::move(slot_id)), watch_(std::make_shared<Watch>(slot_id_)) {
  tree_.addLogger(watch_);
}

PatchSlot::~PatchSlot() {
  tree_.removeLogger(watch_.get());
}

Result<void> PatchSlot::load(std::string_view xml, const ValidatorOptions& options) {
  std::optional<std::string> before;
  if (!patched_) before = treeDefinition(tree_.toXml(), slot_id_);
  Result<void> swapped = tree_.replaceSubtree(slot_id_, xml, options);
  if (!swapped) return swapped;
  if (before) default_xml_ = std::move(before);
  patched_ = true;
  watch_->armed = true;
  watch_->done.reset();
  return swapped;
}

std::optional<double> PatchSlot::done() const {
  return watch_->done;
}

Result<bool> PatchSlot::restoreDefault() {
  if (!patched_) return false;
  if (!default_xml_) {
    return std::vector<Problem>{
        {0, slot_id_, "The slot '" + slot_id_ + "' had no definition of its own to go back to."}};
  }
  Result<void> restored = tree_.replaceSubtree(slot_id_, *default_xml_);
  if (!restored) return restored.problems();
  patched_ = false;
  watch_->armed = false;
  watch_->done.reset();
  return true;
}

}  // namespace p2p::bt
