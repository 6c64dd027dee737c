// Two offline_agents nodes on one machine, each told to bind a free port (~port 0): both
// come up, publish different URLs on their ~base_url and answer GET /v1/models there.
// ~url_params: "name;name", the parameters to read.
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <nlohmann/json.hpp>

#include "param_list.hpp"

// Last: <httplib.h> brings <resolv.h>, whose `_res` macro breaks headers after it.
#include <httplib.h>

namespace {

using p2p::ros_nodes::test::splitList;

TEST(OfflineEndpoints, EachBindsItsOwnPortAndServesThere) {
  ros::NodeHandle private_nh("~");
  const auto names = splitList(private_nh.param<std::string>("url_params", ""));
  ASSERT_EQ(names.size(), 2u);
  std::set<std::string> urls;
  for (const std::string& name : names) {
    std::string url;
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(30.0);
    while (!ros::param::get(name, url) && ros::WallTime::now() < deadline) {
      ros::WallDuration(0.1).sleep();
    }
    ASSERT_FALSE(url.empty()) << name << " was never set";
    const std::string prefix = "http://127.0.0.1:";
    ASSERT_EQ(url.rfind(prefix, 0), 0u) << url;
    ASSERT_EQ(url.substr(url.size() - 3), "/v1") << url;
    const int port = std::stoi(url.substr(prefix.size()));
    EXPECT_NE(port, 8765) << "a free port was asked for, not the default";
    httplib::Client client("127.0.0.1", port);
    const auto response = client.Get("/v1/models");
    ASSERT_TRUE(response) << "no answer from " << url;
    EXPECT_EQ(response->status, 200);
    const auto models = nlohmann::json::parse(response->body, nullptr, false);
    ASSERT_FALSE(models.is_discarded()) << response->body;
    EXPECT_EQ(models["data"][0]["id"], "p2p-rules-v1") << response->body;
    urls.insert(url);
  }
  EXPECT_EQ(urls.size(), 2u) << "both backends serve the same URL";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_offline_endpoints");
  return RUN_ALL_TESTS();
}
