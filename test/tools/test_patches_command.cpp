// p2p_patches as a user runs it: list, show, rm, export and import round trip between two
// libraries, a bad file named with a clear error and nothing imported, and its exit codes
// (0 done, 1 the library or the file could not be used, 2 bad arguments).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/library/patch_library.hpp"

namespace p2p::library {
namespace {

namespace fs = std::filesystem;

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

class PatchesCommand : public ::testing::Test {
 protected:
  PatchesCommand()
      : folder_(fs::temp_directory_path() /
                ("p2p_patches_" +
                 std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()))) {
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  ~PatchesCommand() override { fs::remove_all(folder_); }

  std::string file(const std::string& name) const { return (folder_ / name).string(); }

  CommandResult patches(const std::string& arguments) const {
    const fs::path out = folder_ / "stdout.txt";
    const fs::path err = folder_ / "stderr.txt";
    const int status = std::system((std::string("'") + P2P_PATCHES + "' " + arguments + " > '" +
                                    out.string() + "' 2> '" + err.string() + "'")
                                       .c_str());
    CommandResult result;
    if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
    result.out = readText(out);
    result.err = readText(err);
    return result;
  }

  /// Two entries, the first reused once to its goal, in the library at `path`.
  static void fill(const std::string& path) {
    PatchLibrary::Opened opened = PatchLibrary::open(path);
    ASSERT_TRUE(opened.library) << opened.warning;
    for (const char* xml : {"<root><one/></root>", "<root><two/></root>"}) {
      NewEntry entry;
      entry.patch_xml = xml;
      entry.catalog_version = "0123456789abcdef";
      entry.signature.failed_node_path = "/MainTree/FollowPath";
      entry.signature.reason_kind = "blocked for # s";
      entry.signature.lanes = {{0, 3.5, true}, {1, 3.5, false}};
      entry.signature.blockers = {{"truck", 12.0, 0.0, 10.0, 2.5, 0, 0}};
      entry.verification = {{"decision", "verified"}, {"copies", 16}};
      entry.generation_tokens = 7600;
      const auto stored = opened.library->store(entry);
      ASSERT_TRUE(stored.ok()) << stored.error();
    }
    ASSERT_TRUE(opened.library->recordReuse(1, ReuseEnding::succeeded, "goal reached").ok());
  }

  fs::path folder_;
};

TEST_F(PatchesCommand, ListShowRmExportAndImportRoundTrip) {
  const std::string source = file("source.sqlite");
  fill(source);

  const CommandResult listed = patches("'" + source + "' list");
  EXPECT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_NE(listed.out.find("id    state    reuses  good  bad  verified  failure and scene\n"),
            std::string::npos)
      << listed.out;
  EXPECT_NE(listed.out.find("1     live     1       1     0    verified  /MainTree/FollowPath "
                            "(blocked for # s); 2 lanes; truck 10 m at 12 m; 0 oncoming\n"),
            std::string::npos)
      << listed.out;
  EXPECT_NE(listed.out.find("\n2     live     0       0     0    verified  "), std::string::npos)
      << listed.out;

  const CommandResult shown = patches("'" + source + "' show 1");
  EXPECT_EQ(shown.exit_code, 0) << shown.err;
  const nlohmann::json entry = nlohmann::json::parse(shown.out);
  EXPECT_EQ(entry.at("patch_xml"), "<root><one/></root>");
  EXPECT_EQ(entry.at("history").size(), 1u);
  EXPECT_EQ(entry.at("history")[0].at("ending"), "succeeded");

  const std::string exported = file("export.jsonl");
  const CommandResult exporting = patches("'" + source + "' export '" + exported + "'");
  EXPECT_EQ(exporting.exit_code, 0) << exporting.err;
  const std::string lines = readText(exported);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 2) << lines;

  const std::string target = file("target.sqlite");
  const CommandResult imported = patches("'" + target + "' import '" + exported + "'");
  EXPECT_EQ(imported.exit_code, 0) << imported.err;
  EXPECT_EQ(imported.out, "imported 2 entries into " + target + "\n");
  EXPECT_EQ(imported.err,
            "p2p_patches: patch library " + target + ": did not exist, created empty\n")
      << "a missing file in an existing folder is created";
  {
    PatchLibrary::Opened opened = PatchLibrary::open(target);
    ASSERT_TRUE(opened.library) << opened.warning;
    const auto entries = opened.library->list().value();
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[0].patch_xml, "<root><one/></root>");
    EXPECT_EQ(entries[0].reuses, 1);
    EXPECT_EQ(entries[0].good_ends, 1);
    EXPECT_EQ(entries[1].patch_xml, "<root><two/></root>");
    EXPECT_EQ(entries[1].signature.blockers.at(0).kind, "truck");
    EXPECT_EQ(entries[1].generation_tokens, 7600);
  }

  const CommandResult removed = patches("'" + source + "' rm 1");
  EXPECT_EQ(removed.exit_code, 0) << removed.err;
  EXPECT_EQ(removed.out, "removed entry 1\n");
  const CommandResult again = patches("'" + source + "' rm 1");
  EXPECT_EQ(again.exit_code, 1);
  EXPECT_EQ(again.err, "p2p_patches: no entry 1 in " + source + "\n");
  const CommandResult left = patches("'" + source + "' list");
  EXPECT_EQ(left.out.find("\n1 "), std::string::npos) << left.out;
  EXPECT_NE(left.out.find("\n2 "), std::string::npos) << left.out;
}

TEST_F(PatchesCommand, AMalformedImportFileIsAClearErrorAndImportsNothing) {
  const std::string source = file("source.sqlite");
  fill(source);
  const std::string exported = file("export.jsonl");
  ASSERT_EQ(patches("'" + source + "' export '" + exported + "'").exit_code, 0);
  const std::string broken = file("broken.jsonl");
  std::ofstream(broken) << readText(exported) << "{\"patch_xml\": 3}\n";

  const std::string target = file("target.sqlite");
  fill(target);
  const CommandResult refused = patches("'" + target + "' import '" + broken + "'");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_EQ(refused.err.rfind("p2p_patches: " + broken + ": line 3: not an entry: ", 0), 0u)
      << refused.err;
  EXPECT_EQ(refused.out, "");
  PatchLibrary::Opened opened = PatchLibrary::open(target);
  ASSERT_TRUE(opened.library) << opened.warning;
  EXPECT_EQ(opened.library->list()->size(), 2u) << "nothing of the file is imported";

  const CommandResult missing = patches("'" + target + "' import '" + file("none.jsonl") + "'");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "p2p_patches: cannot read " + file("none.jsonl") + "\n");
}

TEST_F(PatchesCommand, ALibraryThatIsNoDatabaseIsAClearErrorAndStaysAsItWas) {
  const std::string library = file("notes.sqlite");
  std::ofstream(library) << "not a database\n";
  const CommandResult listed = patches("'" + library + "' list");
  EXPECT_EQ(listed.exit_code, 1);
  EXPECT_EQ(listed.err.rfind("p2p_patches: patch library " + library + ": ", 0), 0u) << listed.err;
  EXPECT_EQ(readText(library), "not a database\n");
  const CommandResult shown = patches("'" + file("source.sqlite") + "' show 7");
  EXPECT_EQ(shown.exit_code, 1);
  EXPECT_NE(shown.err.find("7"), std::string::npos) << shown.err;
}

TEST_F(PatchesCommand, BadArgumentsPrintTheUsageAndExitWithTwo) {
  const std::string library = file("library.sqlite");
  for (const std::string& arguments :
       {std::string(""), "'" + library + "'", "'" + library + "' list extra",
        "'" + library + "' show", "'" + library + "' show abc", "'" + library + "' rm 0",
        "'" + library + "' purge"}) {
    const CommandResult result = patches(arguments);
    EXPECT_EQ(result.exit_code, 2) << arguments;
    EXPECT_EQ(result.err.rfind("usage: p2p_patches LIBRARY list\n", 0), 0u) << arguments;
  }
  EXPECT_FALSE(fs::exists(library)) << "bad arguments open no library";
}

}  // namespace
}  // namespace p2p::library
