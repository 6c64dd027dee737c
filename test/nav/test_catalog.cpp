// trees/catalog.xml must be exactly what the registered nodes export.
#include <string>

#include <gtest/gtest.h>

#include "package_files.hpp"
#include "prompts_to_pavement/nav/catalog.hpp"

namespace p2p::nav {
namespace {

TEST(Catalog, CommittedCatalogMatchesTheRegisteredNodes) {
  const std::string path = "trees/catalog.xml";
  const std::string committed = testing::readPackageFile(path);
  ASSERT_FALSE(committed.empty()) << path << " is missing or empty";
  EXPECT_TRUE(committed == catalogXml())
      << path << " is stale: the registered node models changed. Regenerate it from the "
      << "package root with `rosrun prompts_to_pavement p2p_catalog trees/catalog.xml` and "
      << "commit the result.";
}

TEST(Catalog, ListsTheNavigationLeavesWithTheirPorts) {
  const std::string xml = catalogXml();
  for (const char* id : {"ComputePathToPose", "FollowPath", "SetLanePolicy", "IsLaneClear",
                         "ChangeLane", "PullOver", "RequestOperator"}) {
    EXPECT_NE(xml.find("ID=\"" + std::string(id) + "\""), std::string::npos) << id;
  }
  EXPECT_NE(xml.find("keep_lane|allow_oncoming|allow_shoulder"), std::string::npos);
  EXPECT_NE(xml.find("name=\"backup_dist\""), std::string::npos);
  EXPECT_NE(xml.find("ID=\"Sequence\""), std::string::npos) << "builtins are listed too";
}

}  // namespace
}  // namespace p2p::nav
