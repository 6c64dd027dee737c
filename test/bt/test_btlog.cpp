// The .btlog writer and reader (BehaviorTree.CPP's FileLogger2 format): a round trip of
// a small tree's ticks, the numbering and the XML, one file per tree version, and the
// errors on files that are not whole .btlogs.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "prompts_to_pavement/bt/btlog.hpp"
#include "test_support.hpp"

namespace p2p::bt {

// Lets gtest print transitions readably in failed assertions.
inline void PrintTo(const BtlogTransition& transition, std::ostream* os) {
  *os << "{" << transition.time_us << " us, uid " << transition.uid << ", "
      << toString(transition.status) << "}";
}

namespace {

namespace fs = std::filesystem;
using namespace p2p::bt::testing;
using std::chrono::milliseconds;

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

class BtlogTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("p2p_btlog_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  /// Ticks `count` times, 100 ms of tree time apart (the clock moves before each tick).
  void tick(Tree& tree, int count) {
    for (int index = 0; index < count; ++index) {
      harness_.clock->advance(milliseconds(100));
      tree.tickOnce();
    }
  }

  /// The recorder's transitions as the .btlog should hold them: times since `origin`, uids
  /// by path as the file's XML gives them.
  static std::vector<BtlogTransition> expectedFrom(const std::vector<TransitionRecord>& records,
                                                   double origin_s, const Btlog& log) {
    std::map<std::string, std::uint16_t> uids;
    for (const BtlogNode& node : log.nodes) uids[node.path] = node.uid;
    std::vector<BtlogTransition> expected;
    for (const TransitionRecord& record : records) {
      expected.push_back(
          {static_cast<std::uint64_t>(std::llround((record.time_s - origin_s) * 1e6)),
           uids.at(record.node_path), record.current});
    }
    return expected;
  }

  static std::string bytesOf(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << file.rdbuf();
    return bytes.str();
  }

  Harness harness_;
  fs::path folder_;
};

TEST_F(BtlogTest, RoundTripGivesTheExactTransitionsOfTheTicks) {
  harness_.action("Drive", {kRunning, kRunning, kFailure});
  Tree tree = harness_.loadDocument(kTree);
  // The file's times count from its opening, not from the clock's zero.
  harness_.clock->set(std::chrono::seconds(5));
  const fs::path path = folder_ / "run.btlog";
  auto writer = BtlogWriter::open(path, tree);
  ASSERT_TRUE(writer.ok()) << writer.error();
  tree.addLogger(writer.value());
  const auto wall_before = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::system_clock::now().time_since_epoch());
  tick(tree, 3);
  tree.removeLogger(writer.value().get());
  writer.value()->flush();

  const auto log = readBtlog(path);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(log->protocol, 1);
  EXPECT_EQ(log->main_tree_id, "Main");
  EXPECT_LE(log->start_time_us, wall_before.count());
  EXPECT_GT(log->start_time_us, wall_before.count() - 60'000'000);
  ASSERT_EQ(log->nodes.size(), 4u);
  const std::vector<std::tuple<int, std::string, std::string>> nodes = {
      {1, "Sequence", "Main/Root"},
      {2, "SubTree", "Main/Root/SlotCall"},
      {3, "AlwaysSuccess", "Main/Root/SlotCall/Hold"},
      {4, "Drive", "Main/Root/Drive"}};
  for (std::size_t index = 0; index < nodes.size(); ++index) {
    EXPECT_EQ(log->nodes[index].uid, std::get<0>(nodes[index]));
    EXPECT_EQ(log->nodes[index].tag, std::get<1>(nodes[index]));
    EXPECT_EQ(log->nodes[index].path, std::get<2>(nodes[index]));
  }

  EXPECT_EQ(log->transitions, expectedFrom(harness_.recorder->records(), 5.0, log.value()));
  // Tick 1: the root and the SubTree start, Hold succeeds and is reset with its SubTree,
  // Drive starts; tick 3: Drive fails, so does the root, which the tree resets.
  const std::vector<BtlogTransition> root = {
      {100'000, 1, kRunning}, {300'000, 1, kFailure}, {300'000, 1, kIdle}};
  std::vector<BtlogTransition> root_in_file;
  for (const BtlogTransition& transition : log->transitions) {
    if (transition.uid == 1) root_in_file.push_back(transition);
  }
  EXPECT_EQ(root_in_file, root);
  EXPECT_EQ(btlogNodeHistory(log.value(), "1").value(),
            "uid 1 Sequence Main/Root: 3 transitions\n"
            "[    0.100000 s] IDLE -> RUNNING\n"
            "[    0.300000 s] RUNNING -> FAILURE\n"
            "[    0.300000 s] FAILURE -> IDLE\n");
  EXPECT_EQ(btlogNodeHistory(log.value(), "Drive").value(),
            btlogNodeHistory(log.value(), "Main/Root/Drive").value());
}

TEST_F(BtlogTest, XmlCarriesUidsFullPathsAndTheModelsOfTheNodesUsed) {
  harness_.action("Drive");
  Tree tree = harness_.loadDocument(kTree);
  auto numbered = NumberedTree::number(tree);
  ASSERT_TRUE(numbered.ok()) << numbered.error();
  const std::string& xml = numbered->xml();
  EXPECT_NE(xml.find(R"(<root BTCPP_format="4">)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<BehaviorTree ID="Main" _fullpath="">)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<BehaviorTree ID="Slot" _fullpath="Main/Root/SlotCall">)"),
            std::string::npos)
      << xml;
  EXPECT_NE(
      xml.find(R"(<SubTree ID="Slot" _fullpath="Main/Root/SlotCall" name="SlotCall" _uid="2"/>)"),
      std::string::npos)
      << xml;
  EXPECT_NE(xml.find(R"(<Drive name="Drive" _uid="4"/>)"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<Action ID="Drive")"), std::string::npos) << xml;
  EXPECT_NE(xml.find(R"(<Control ID="Sequence")"), std::string::npos) << xml;
  ASSERT_EQ(numbered->instances().size(), 2u);
  EXPECT_EQ(numbered->instances()[0].uids, (std::vector<std::uint16_t>{1, 2, 4}));
  EXPECT_EQ(numbered->instances()[1].uids, (std::vector<std::uint16_t>{3}));
  EXPECT_EQ(NumberedTree::blackboardName(numbered->instances()[0]), "Main");
  EXPECT_EQ(NumberedTree::blackboardName(numbered->instances()[1]), "Main/Root/SlotCall");
}

TEST_F(BtlogTest, SeriesWritesOneFilePerTreeVersion) {
  harness_.action("Drive", {kRunning});
  Tree tree = harness_.loadDocument(kTree);
  {
    BtlogSeries series(tree, folder_);
    TreeVersions versions;
    EXPECT_EQ(versions.current().number, 0);
    ASSERT_TRUE(series.startVersion(versions.next("baseline")).ok());
    tick(tree, 2);
    ASSERT_TRUE(tree.replaceSubtree("Slot", kPatch).ok());
    ASSERT_TRUE(series.startVersion(versions.next("patch")).ok());
    EXPECT_EQ(versions.current().number, 2);
    EXPECT_EQ(versions.current().name(), "tree_2_patch");
    tick(tree, 1);
    EXPECT_EQ(series.files(), (std::vector<fs::path>{folder_ / "tree_1_baseline.btlog",
                                                     folder_ / "tree_2_patch.btlog"}));
  }
  const auto baseline = readBtlog(folder_ / "tree_1_baseline.btlog");
  const auto patch = readBtlog(folder_ / "tree_2_patch.btlog");
  ASSERT_TRUE(baseline.ok()) << baseline.error();
  ASSERT_TRUE(patch.ok()) << patch.error();
  EXPECT_EQ(baseline->nodes.size(), 4u);
  ASSERT_EQ(patch->nodes.size(), 6u);
  EXPECT_EQ(patch->nodes[2].path, "Main/Root/SlotCall/Patch");
  EXPECT_EQ(patch->nodes[5].path, "Main/Root/Drive");
  // The swap halts the tree (the SubTree, the running Drive, then the root): that belongs
  // to the baseline's file.
  ASSERT_GE(baseline->transitions.size(), 3u);
  EXPECT_EQ(
      std::vector<BtlogTransition>(baseline->transitions.end() - 3, baseline->transitions.end()),
      (std::vector<BtlogTransition>{
          {200'000, 2, kIdle}, {200'000, 4, kIdle}, {200'000, 1, kIdle}}));
  // The patch's file starts at the swap: the tick 100 ms later runs the patch.
  const std::vector<BtlogTransition> patch_start = {{100'000, 1, kRunning},
                                                    {100'000, 2, kRunning},
                                                    {100'000, 3, kRunning},
                                                    {100'000, 4, kSuccess},
                                                    {100'000, 5, kSuccess}};
  ASSERT_GE(patch->transitions.size(), patch_start.size());
  EXPECT_EQ(std::vector<BtlogTransition>(patch->transitions.begin(),
                                         patch->transitions.begin() + patch_start.size()),
            patch_start);
}

TEST_F(BtlogTest, BadFilesGetAnErrorThatSaysWhatIsWrong) {
  harness_.action("Drive", {kRunning, kFailure});
  Tree tree = harness_.loadDocument(kTree);
  const fs::path path = folder_ / "run.btlog";
  {
    auto writer = BtlogWriter::open(path, tree);
    ASSERT_TRUE(writer.ok()) << writer.error();
    tree.addLogger(writer.value());
    tick(tree, 2);
    tree.removeLogger(writer.value().get());
  }
  const std::string whole = bytesOf(path);
  ASSERT_TRUE(parseBtlog(whole).ok());
  const std::size_t xml_size = NumberedTree::number(tree)->xml().size();
  const std::size_t header = 18 + 1 + 4 + xml_size + 8;
  ASSERT_GT(whole.size(), header + 9);

  const auto error = [](const std::string& bytes) { return parseBtlog(bytes).error(); };
  EXPECT_EQ(error("PK\x03\x04 a zip file"),
            "not a BehaviorTree.CPP FileLogger2 log: it does not start with "
            "\"BTCPP4-FileLogger2\"");
  EXPECT_EQ(error(""), error("PK\x03\x04 a zip file"));
  EXPECT_EQ(error(whole.substr(0, 20)), "truncated: the file ends inside its header (20 bytes)");
  EXPECT_EQ(error(whole.substr(0, 100)),
            "truncated: the header announces " + std::to_string(xml_size) +
                " bytes of tree XML and a start time, the file has 77 bytes after the size");
  EXPECT_EQ(error(whole.substr(0, whole.size() - 4)),
            "truncated: 5 bytes after the last whole transition (each has 9)");
  std::string other_protocol = whole;
  other_protocol[18] = 2;
  EXPECT_EQ(error(other_protocol), "protocol 2 is not known; this reader reads protocol 1");
  std::string unknown_uid = whole;
  unknown_uid[header + 6] = 99;
  EXPECT_EQ(error(unknown_uid), "transition 1 names uid 99, which the tree does not have");
  std::string unknown_status = whole;
  unknown_status[header + 9 + 8] = 7;
  EXPECT_EQ(error(unknown_status),
            "transition 2 has status 7, which is none of IDLE..SKIPPED (0..4)");
  std::string no_uids = whole;
  const std::size_t uid_attribute = no_uids.find("_uid=");
  no_uids.replace(uid_attribute, 5, "_xyz=");
  EXPECT_EQ(error(no_uids), "the tree XML: the node 'Main/Root' has no valid _uid");
  EXPECT_EQ(readBtlog(folder_ / "missing.btlog").error(),
            "cannot open '" + (folder_ / "missing.btlog").string() + "'");
}

TEST_F(BtlogTest, NodeHistoryRefusesNamesThatAreNotOneNode) {
  harness_.action("Drive");
  Tree tree = harness_.loadDocument(kTree);
  const fs::path path = folder_ / "run.btlog";
  ASSERT_TRUE(BtlogWriter::open(path, tree).ok());
  const auto log = readBtlog(path);
  ASSERT_TRUE(log.ok()) << log.error();
  EXPECT_EQ(btlogNodeHistory(log.value(), "Nothing").error(),
            "'Nothing' names no node; give a uid or a path");
  EXPECT_EQ(btlogNodeHistory(log.value(), "4").value(),
            "uid 4 Drive Main/Root/Drive: 0 transitions\n");
}

}  // namespace
}  // namespace p2p::bt
