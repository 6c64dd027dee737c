#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "prompts_to_pavement/bt/result.hpp"
#include "prompts_to_pavement/bt/tree.hpp"
#include "prompts_to_pavement/bt/validator.hpp"

namespace p2p::bt {

/// The life of the patches in one slot (a <SubTree ID>) of a tree: a patch belongs to the
/// incident it was made for. `load` swaps a patch in; once an instance of the slot has
/// returned SUCCESS with that patch in it, the patch has done its part (`done()`), and
/// `restoreDefault` puts back what the slot held before its first patch. The owner calls
/// `restoreDefault` where the tree stands still — the root's end, a new goal — so a later
/// start of the tree never runs an old patch again, and the running navigation after the
/// patch is not halted for it. Use from the thread that ticks the tree.
class PatchSlot {
 public:
  /// Watches `slot_id` in `tree`, which must outlive this object; nothing is loaded yet.
  PatchSlot(Tree& tree, std::string slot_id);
  ~PatchSlot();
  PatchSlot(const PatchSlot&) = delete;
  PatchSlot& operator=(const PatchSlot&) = delete;

  const std::string& slotId() const { return slot_id_; }
  /// Validates and swaps `xml` into the slot (Tree::replaceSubtree); nothing changes on a
  /// problem.
  Result<void> load(std::string_view xml, const ValidatorOptions& options = {});
  /// A patch is in the slot.
  bool patched() const { return patched_; }
  /// The tree clock's time (seconds) at which the patch now in the slot returned SUCCESS,
  /// or nullopt while it has not (or no patch is in the slot).
  std::optional<double> done() const;
  /// Puts the slot's default back when a patch is in it; false when there was none.
  /// Halts the tree (as every swap does), so call it where nothing needs to keep running.
  Result<bool> restoreDefault();

 private:
  class Watch;
  Tree& tree_;
  std::string slot_id_;
  std::shared_ptr<Watch> watch_;
  std::optional<std::string> default_xml_;  ///< the slot's definition before the first patch
  bool patched_ = false;
};

}  // namespace p2p::bt
