#include "prompts_to_pavement/bt/patch_slot.hpp"

#include "test_support.hpp"

namespace p2p::bt::testing {
namespace {

// The baseline's shape: the slot runs first, then the long job it prepares for.
const char* kTreeWithSlotFirst = R"(
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="MainTree">
    <Sequence>
      <SubTree ID="AgentPatch" _autoremap="true"/>
      <Navigate/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="AgentPatch">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>)";

const char* kPatch = R"(<BehaviorTree ID="AgentPatch"><Manoeuvre/></BehaviorTree>)";

class PatchSlotTest : public ::testing::Test {
 protected:
  PatchSlotTest()
      : navigate(h.action("Navigate", {kRunning, kRunning, kFailure, kRunning})),
        manoeuvre(h.action("Manoeuvre", {kRunning, kSuccess})) {
    tree = h.loadDocument(kTreeWithSlotFirst);
    slot = std::make_unique<PatchSlot>(tree, "AgentPatch");
  }
  Harness h;
  LeafState& navigate;
  LeafState& manoeuvre;
  Tree tree;
  std::unique_ptr<PatchSlot> slot;
};

TEST_F(PatchSlotTest, APatchIsDoneWhenItsSlotSucceedsAndTheDefaultComesBackWithoutAHalt) {
  EXPECT_FALSE(slot->patched());
  ASSERT_TRUE(slot->load(kPatch).ok());
  EXPECT_TRUE(slot->patched());
  EXPECT_EQ(tree.tickOnce(), kRunning);
  EXPECT_FALSE(slot->done().has_value()) << "the manoeuvre still runs";
  h.clock->advance(std::chrono::milliseconds(2500));
  EXPECT_EQ(tree.tickOnce(), kRunning);
  ASSERT_TRUE(slot->done().has_value()) << "the manoeuvre succeeded; the navigation runs";
  EXPECT_DOUBLE_EQ(*slot->done(), 2.5);
  EXPECT_EQ(navigate.starts, 1);
  EXPECT_EQ(navigate.halts, 0);

  // The root ends (here: FAILURE); there the default goes back.
  EXPECT_EQ(tree.tickOnce(), kRunning);
  EXPECT_EQ(tree.tickOnce(), kFailure);
  const Result<bool> restored = slot->restoreDefault();
  ASSERT_TRUE(restored.ok()) << restored.errorText();
  EXPECT_TRUE(restored.value());
  EXPECT_FALSE(slot->patched());
  EXPECT_FALSE(slot->done().has_value());
  EXPECT_NE(tree.toXml().find("<AlwaysSuccess/>"), std::string::npos) << tree.toXml();
  EXPECT_EQ(tree.toXml().find("Manoeuvre"), std::string::npos) << tree.toXml();

  // The tree starts again with the default slot: the old patch does not run again.
  EXPECT_EQ(tree.tickOnce(), kRunning);
  EXPECT_EQ(manoeuvre.ticks, 2);
  EXPECT_EQ(navigate.starts, 2);
  EXPECT_FALSE(slot->done().has_value()) << "the default's SUCCESS is no patch's";
  EXPECT_FALSE(slot->restoreDefault().value()) << "nothing left to restore";
}

TEST_F(PatchSlotTest, APatchThatFailsIsNotDoneAndAFreshPatchStartsUndone) {
  LeafState& failing = h.action("Fails", {kFailure});
  ASSERT_TRUE(slot->load("<BehaviorTree ID=\"AgentPatch\"><Fails/></BehaviorTree>").ok());
  EXPECT_EQ(tree.tickOnce(), kFailure);
  EXPECT_EQ(failing.ticks, 1);
  EXPECT_FALSE(slot->done().has_value());

  ASSERT_TRUE(slot->load(kPatch).ok());
  EXPECT_EQ(tree.tickOnce(), kRunning);
  EXPECT_EQ(tree.tickOnce(), kRunning);
  ASSERT_TRUE(slot->done().has_value());
  ASSERT_TRUE(slot->load(kPatch).ok());
  EXPECT_FALSE(slot->done().has_value()) << "a new patch has not done its part yet";
  ASSERT_TRUE(slot->restoreDefault().value());
  EXPECT_NE(tree.toXml().find("<AlwaysSuccess/>"), std::string::npos)
      << "the default is the slot's own, not the first patch: " << tree.toXml();
}

TEST_F(PatchSlotTest, ARefusedPatchLeavesTheSlotUnpatched) {
  const Result<void> loaded =
      slot->load("<BehaviorTree ID=\"AgentPatch\"><Teleport/></BehaviorTree>");
  EXPECT_FALSE(loaded.ok());
  EXPECT_FALSE(slot->patched());
  EXPECT_FALSE(slot->restoreDefault().value());
}

}  // namespace
}  // namespace p2p::bt::testing
