// A Groot2 client of ours against the running bt_navigator (groot:=true) in the fire-truck
// stack: the full tree before and after the swap (a new tree id), the status publications
// while the car drives, the blackboard, and the baseline's .btlog once the swap closed it.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include <ros/ros.h>

#include "prompts_to_pavement/bt/btlog.hpp"
#include "prompts_to_pavement/monitor/groot_client.hpp"

namespace {

using p2p::monitor::GrootClient;
namespace groot = p2p::monitor::groot;

// How long one request or publication may take before it is asked again; nothing here
// fails on time: the rostest's time-limit bounds the whole test.
constexpr std::chrono::milliseconds kRetry{2000};

/// The uid of the first element with tag `tag` in the XML, or 0.
std::uint16_t uidOf(const std::string& xml, const std::string& tag) {
  std::smatch match;
  if (!std::regex_search(xml, match, std::regex("<" + tag + " [^>]*_uid=\"([0-9]+)\""))) return 0;
  return static_cast<std::uint16_t>(std::stoi(match[1]));
}

std::size_t nodeCount(const std::string& xml) {
  const std::regex uid("_uid=\"");
  return static_cast<std::size_t>(
      std::distance(std::sregex_iterator(xml.begin(), xml.end(), uid), std::sregex_iterator()));
}

/// The nodes of the AgentPatch instance's <BehaviorTree>.
std::size_t slotNodeCount(const std::string& xml) {
  const auto start = xml.find("<BehaviorTree ID=\"AgentPatch\"");
  if (start == std::string::npos) return 0;
  return nodeCount(xml.substr(start, xml.find("</BehaviorTree>", start) - start));
}

/// The code of `uid` in a status part, or nullopt when it is not listed.
std::optional<std::uint8_t> codeOf(const std::string& status, std::uint16_t uid) {
  const auto entries = groot::decodeStatus(status);
  if (!entries) return std::nullopt;
  for (const groot::StatusEntry& entry : entries.value()) {
    if (entry.uid == uid) return entry.code;
  }
  return std::nullopt;
}

TEST(GrootMonitor, ServesTheTreeBeforeAndAfterTheSwapAndItsStatusWhileTheCarDrives) {
  ros::NodeHandle private_nh("~");
  const int request_port = private_nh.param("groot_port", 1667);
  const int publisher_port = private_nh.param("groot_publisher_port", 1668);
  const std::string btlog_dir = private_nh.param<std::string>("btlog_dir", "");
  GrootClient client("127.0.0.1", request_port, publisher_port, kRetry);

  // The navigator serves once it is up: ask until it answers.
  groot::TreeId baseline_id{};
  std::string baseline;
  while (ros::ok() && baseline.empty()) {
    if (auto xml = client.fullTree(&baseline_id)) baseline = xml.value();
  }
  ASSERT_FALSE(baseline.empty());
  EXPECT_EQ(nodeCount(baseline), 19u) << baseline;
  EXPECT_NE(baseline.find("<BehaviorTree ID=\"AgentPatch\" "
                          "_fullpath=\"NavigateToPose/PatchThenNavigate/AgentPatch\">"),
            std::string::npos)
      << baseline;
  EXPECT_EQ(slotNodeCount(baseline), 1u) << baseline;
  const std::uint16_t follow_path = uidOf(baseline, "FollowPath");
  ASSERT_EQ(follow_path, 12) << baseline;

  // While the car drives, the publications show FollowPath RUNNING under the baseline's id.
  bool following = false;
  while (ros::ok() && !following) {
    const auto publication = client.nextPublication();
    if (!publication || publication->header.tree_id != baseline_id) continue;
    EXPECT_EQ(publication->header.request.type, 'S');
    EXPECT_EQ(publication->body.front().size(), 3 * nodeCount(baseline));
    following = codeOf(publication->body.front(), follow_path) == std::uint8_t{1};
  }
  EXPECT_TRUE(following);
  const auto blackboard = client.blackboards("NavigateToPose");
  ASSERT_TRUE(blackboard.ok()) << blackboard.error();
  EXPECT_TRUE(blackboard->at("NavigateToPose").contains("goal")) << blackboard->dump();

  // After the swap: another tree id, the patch in the slot.
  groot::TreeId patched_id{};
  std::string patched;
  while (ros::ok() && patched.empty()) {
    groot::TreeId id{};
    const auto xml = client.fullTree(&id);
    if (xml && id != baseline_id && slotNodeCount(xml.value()) > 1) {
      patched = xml.value();
      patched_id = id;
    } else {
      ros::WallDuration(0.2).sleep();
    }
  }
  ASSERT_FALSE(patched.empty());
  EXPECT_GT(nodeCount(patched), nodeCount(baseline));
  // The new tree's status lists every node of it (the patch runs for many seconds).
  groot::TreeId status_id{};
  const auto status = client.status(&status_id);
  ASSERT_TRUE(status.ok()) << status.error();
  EXPECT_EQ(status_id, patched_id);
  EXPECT_EQ(status->size(), nodeCount(patched));

  // The swap closed the baseline's .btlog: it reads back with the root's FAILURE.
  const auto log = p2p::bt::readBtlog(btlog_dir + "/tree_1_baseline.btlog");
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->tree_xml, baseline);
  std::size_t root_failures = 0;
  for (const p2p::bt::BtlogTransition& transition : log->transitions) {
    root_failures += transition.uid == 1 && transition.status == p2p::bt::NodeStatus::FAILURE;
  }
  EXPECT_GE(root_failures, 1u);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_groot_monitor");
  return RUN_ALL_TESTS();
}
