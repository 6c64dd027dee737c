#include <gtest/gtest.h>

#include <filesystem>

#include "prompts_to_pavement/package/package_root.hpp"

namespace p2p::package {
namespace {

namespace fs = std::filesystem;

/// Runs the test body in another working folder than the package's, and goes back after.
class OutsideThePackage : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = fs::current_path();
    elsewhere_ = fs::path(::testing::TempDir()) / "outside_the_package";
    fs::create_directories(elsewhere_);
    fs::current_path(elsewhere_);
  }
  void TearDown() override { fs::current_path(previous_); }

  fs::path previous_;
  fs::path elsewhere_;
};

TEST_F(OutsideThePackage, DefaultFilesResolveUnderTheBuiltInRoot) {
  EXPECT_EQ(builtInRoot(), P2P_SOURCE_DIR);
  const std::string agents = underRoot(builtInRoot(), "config/agents.yaml");
  EXPECT_EQ(agents, std::string(P2P_SOURCE_DIR) + "/config/agents.yaml");
  EXPECT_TRUE(fs::is_regular_file(agents));
  EXPECT_EQ(underRoot(builtInRoot(), "/etc/agents.yaml"), "/etc/agents.yaml");
}

TEST_F(OutsideThePackage, FilesTheUserNamesResolveAgainstTheWorkingFolder) {
  EXPECT_EQ(fromWorkingFolder("my_agents.yaml"), (fs::current_path() / "my_agents.yaml").string());
  EXPECT_EQ(fromWorkingFolder("/etc/agents.yaml"), "/etc/agents.yaml");
}

}  // namespace
}  // namespace p2p::package
