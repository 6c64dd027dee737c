// The Groot2 monitor server against our own client: the full tree, the status and the
// blackboards as Groot2Publisher serves them, a new tree id after a swap, the status
// publications, and error replies for what it does not support or cannot read.
#include <gtest/gtest.h>

#include <memory>
#include <mutex>

#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/bt/numbered_tree.hpp"
#include "prompts_to_pavement/monitor/groot_client.hpp"
#include "prompts_to_pavement/monitor/groot_server.hpp"

namespace p2p::monitor {
namespace {

using groot::StatusEntry;
using Parts = GrootClient::Parts;

// Root Sequence (uid 1), the SubTree (2) and its AlwaysSuccess (3), then Drive (4).
const char* kTree = R"(<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence name="Root">
      <SubTree ID="Slot" name="SlotCall"/>
      <Drive name="Drive"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Slot"><AlwaysSuccess name="Hold"/></BehaviorTree>
</root>)";

const char* kPatch = R"(<BehaviorTree ID="Slot">
  <Sequence name="Patch"><AlwaysSuccess name="A"/><AlwaysSuccess name="B"/></Sequence>
</BehaviorTree>)";

/// Drives forever.
class Drive : public bt::StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  bt::NodeStatus onStart() override { return bt::NodeStatus::RUNNING; }
  bt::NodeStatus onRunning() override { return bt::NodeStatus::RUNNING; }
  void onHalted() override {}
};

// A wait for an answer that should come at once; reaching it fails the test, it bounds
// nothing that passes.
constexpr std::chrono::milliseconds kTimeout{10000};

class GrootServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    factory_.registerNodeType<Drive>("Drive", "drives forever");
    auto tree = factory_.createTreeFromText(kTree);
    ASSERT_TRUE(tree.ok()) << tree.errorText();
    tree_ = std::move(tree).value();
    GrootServerSettings settings;
    settings.interface = "127.0.0.1";
    settings.request_port = 0;
    settings.publisher_port = 0;
    auto server = GrootServer::start(tree_, tree_mutex_, settings);
    ASSERT_TRUE(server.ok()) << server.error();
    server_ = std::move(server).value();
    client_ = std::make_unique<GrootClient>("127.0.0.1", server_->requestPort(),
                                            server_->publisherPort(), kTimeout);
  }

  void tick() {
    std::lock_guard<std::mutex> lock(tree_mutex_);
    tree_.tickOnce();
  }

  std::string errorOf(const Parts& request) {
    auto reply = client_->exchange(request);
    EXPECT_TRUE(reply.ok()) << reply.error();
    if (!reply.ok()) return "";
    EXPECT_EQ(reply->size(), 2u);
    EXPECT_EQ(reply->front(), "error");
    return reply->back();
  }

  static std::string header(std::uint8_t type, std::uint8_t protocol = groot::kProtocol) {
    return groot::encode(groot::RequestHeader{protocol, type, 7});
  }

  bt::BehaviorTreeFactory factory_;
  std::mutex tree_mutex_;
  bt::Tree tree_;
  std::unique_ptr<GrootServer> server_;
  std::unique_ptr<GrootClient> client_;
};

TEST_F(GrootServerTest, ServesTheTreeWithUidsAndTheStatusOfEachNode) {
  groot::TreeId tree_id{};
  auto xml = client_->fullTree(&tree_id);
  ASSERT_TRUE(xml.ok()) << xml.error();
  EXPECT_EQ(xml.value(), bt::NumberedTree::number(tree_).value().xml());
  EXPECT_EQ(tree_id, server_->treeId());
  EXPECT_EQ(tree_id[6] & 0xF0, 0x40);  // a version-4 UUID, as Groot2Publisher sends

  // Instance by instance, as Groot2Publisher lists them: Main (1, 2, 4), then Slot (3).
  auto idle = client_->status();
  ASSERT_TRUE(idle.ok()) << idle.error();
  EXPECT_EQ(idle.value(), (std::vector<StatusEntry>{{1, 0}, {2, 0}, {4, 0}, {3, 0}}));

  tick();
  groot::TreeId status_tree_id{};
  auto running = client_->status(&status_tree_id);
  ASSERT_TRUE(running.ok()) << running.error();
  // Root and Drive RUNNING, the SubTree SUCCESS, Hold IDLE after SUCCESS (10 + 2).
  EXPECT_EQ(running.value(), (std::vector<StatusEntry>{{1, 1}, {2, 2}, {4, 1}, {3, 12}}));
  EXPECT_EQ(status_tree_id, tree_id);
}

TEST_F(GrootServerTest, ServesTheBlackboardsGrootNamesAsMessagePack) {
  {
    std::lock_guard<std::mutex> lock(tree_mutex_);
    ASSERT_TRUE(tree_.rootBlackboard()->set("speed", 2.5).ok());
    ASSERT_TRUE(tree_.rootBlackboard()->set("lane", std::string("left")).ok());
    ASSERT_TRUE(tree_.rootBlackboard()->set("clear", true).ok());
    const auto numbered = bt::NumberedTree::number(tree_);
    ASSERT_TRUE(numbered->instances()[1].blackboard->set("tries", 3).ok());
  }
  auto dump = client_->blackboards("Main;Main/Root/SlotCall;NoSuchTree");
  ASSERT_TRUE(dump.ok()) << dump.error();
  EXPECT_EQ(dump.value(), nlohmann::json::parse(R"({
    "Main": {"clear": true, "lane": "left", "speed": 2.5},
    "Main/Root/SlotCall": {"tries": 3}})"));
}

TEST_F(GrootServerTest, AfterASwapServesTheNewTreeUnderANewId) {
  tick();
  groot::TreeId before{};
  ASSERT_TRUE(client_->fullTree(&before).ok());
  {
    std::lock_guard<std::mutex> lock(tree_mutex_);
    ASSERT_TRUE(tree_.replaceSubtree("Slot", kPatch).ok());
    ASSERT_TRUE(server_->treeChanged().ok());
  }
  groot::TreeId after{};
  auto xml = client_->fullTree(&after);
  ASSERT_TRUE(xml.ok()) << xml.error();
  EXPECT_NE(after, before);
  EXPECT_NE(xml->find(R"(<Sequence name="Patch" _uid="3">)"), std::string::npos) << xml.value();
  EXPECT_EQ(xml->find("Hold"), std::string::npos) << xml.value();
  // The swap halted every node: all IDLE, never run.
  auto halted = client_->status();
  ASSERT_TRUE(halted.ok()) << halted.error();
  EXPECT_EQ(halted.value(),
            (std::vector<StatusEntry>{{1, 0}, {2, 0}, {6, 0}, {3, 0}, {4, 0}, {5, 0}}));
  tick();
  auto patched = client_->status();
  ASSERT_TRUE(patched.ok()) << patched.error();
  // The patch ran through: its Sequence and leaves are IDLE after SUCCESS, Drive runs.
  EXPECT_EQ(patched.value(),
            (std::vector<StatusEntry>{{1, 1}, {2, 2}, {6, 1}, {3, 12}, {4, 12}, {5, 12}}));
}

TEST_F(GrootServerTest, PublishesTheStatusWhenItChanges) {
  const std::vector<StatusEntry> after_tick = {{1, 1}, {2, 2}, {4, 1}, {3, 12}};
  // A subscriber misses what is published before its connection is up (ZMQ's slow
  // joiner), so the tree keeps changing until the status after a tick arrives.
  bool received = false;
  for (int attempt = 0; attempt < 20 && !received; ++attempt) {
    {
      std::lock_guard<std::mutex> lock(tree_mutex_);
      tree_.haltTree();
      tree_.tickOnce();
    }
    for (auto publication = client_->nextPublication(); publication.ok() && !received;
         publication = client_->nextPublication()) {
      EXPECT_EQ(publication->header.request.type, 'S');
      EXPECT_EQ(publication->header.tree_id, server_->treeId());
      received = groot::decodeStatus(publication->body.front()).value() == after_tick;
    }
  }
  EXPECT_TRUE(received);
}

TEST_F(GrootServerTest, AnswersWhatItDoesNotSupportOrCannotReadWithAnError) {
  EXPECT_EQ(errorOf({"abc"}),
            "wrong request header: expected 6 bytes (protocol, type, request id), got 3");
  EXPECT_EQ(errorOf({header('T', 1)}),
            "protocol 1 is not supported; this server speaks Groot2 protocol 2");
  EXPECT_EQ(errorOf({header('Z')}), "request type 90 is not a Groot2 request");
  EXPECT_EQ(errorOf({header('B')}),
            "a blackboard request has 2 parts, the header and the names separated by ';'; "
            "this one has 1");
  for (const char type : {'I', 'R', 'U', 'D', 'A', 'X'}) {
    const std::string error = errorOf({header(static_cast<std::uint8_t>(type), 2), "{}"});
    EXPECT_NE(error.find(" is not supported: this server monitors the tree (full tree, status, "
                         "blackboard) and has no hooks or breakpoints"),
              std::string::npos)
        << type << ": " << error;
  }
  EXPECT_EQ(errorOf({header('I'), "{}"}).substr(0, 29), "hook_insert is not supported:");
  EXPECT_EQ(errorOf({header('r'), "start"}),
            "toggle_recording is not supported: this server does not record transitions (the "
            ".btlog files of bt_navigator's ~btlog_dir do)");
  // The server still answers after the errors.
  EXPECT_TRUE(client_->fullTree().ok());
}

TEST_F(GrootServerTest, APortInUseIsAClearError) {
  GrootServerSettings settings;
  settings.interface = "127.0.0.1";
  settings.request_port = server_->requestPort();
  settings.publisher_port = 0;
  auto second = GrootServer::start(tree_, tree_mutex_, settings);
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.error(), "cannot bind the Groot2 request socket to tcp://127.0.0.1:" +
                                std::to_string(server_->requestPort()) +
                                ": Address already in use");
}

}  // namespace
}  // namespace p2p::monitor
