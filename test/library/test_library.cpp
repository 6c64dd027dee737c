#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/library/patch_library.hpp"
#include "prompts_to_pavement/library/scene_signature.hpp"

namespace p2p::library {
namespace {

namespace fs = std::filesystem;

/// A fresh folder under the temporary directory, removed with the test.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(fs::temp_directory_path() / ("p2p_library_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

/// A two-lane road along x (own lane forward at -1.75, oncoming at +1.75), the car at x = 10.
verify::PerceivedWorld twoLaneRoad() {
  verify::PerceivedWorld world;
  world.road = world::Road(geometry::Polyline({{0.0, 0.0}, {200.0, 0.0}}),
                           {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                            {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                           1.0);
  world.ego = {40.0, -1.75, 0.0};
  world.goal = {120.0, -1.75, 0.0};
  return world;
}

verify::PerceivedObject box(const std::string& label, world::ObstacleType type, double x, double y,
                            double length, double width, double speed_x = 0.0) {
  verify::PerceivedObject object;
  object.label = label;
  object.type = type;
  object.position = {x, y};
  object.length_m = length;
  object.width_m = width;
  object.velocity = {speed_x, 0.0};
  return object;
}

SceneSignature truckAhead(double x = 60.0, double length = 10.0) {
  verify::PerceivedWorld world = twoLaneRoad();
  world.objects.push_back(box("T1", world::ObstacleType::truck, x, -1.75, length, 2.5));
  return signatureOf(world, "/Nav/FollowPath", "blocked for 10.0 s by T1");
}

NewEntry entryFor(const SceneSignature& signature, const std::string& xml = "<root/>") {
  NewEntry entry;
  entry.patch_xml = xml;
  entry.catalog_version = "0123456789abcdef";
  entry.signature = signature;
  entry.reason = "blocked";
  entry.verification = {{"decision", "verified"}, {"copies", 16}, {"passed", 16}, {"chosen", ""}};
  entry.generation_tokens = 7600;
  entry.generation_ms = 850.0;
  return entry;
}

std::unique_ptr<PatchLibrary> openOrFail(const std::string& path, LibraryLimits limits = {}) {
  PatchLibrary::Opened opened = PatchLibrary::open(path, limits);
  EXPECT_TRUE(opened.library) << opened.warning;
  EXPECT_TRUE(opened.warning.empty()) << opened.warning;
  return std::move(opened.library);
}

TEST(SceneSignature, DescribesTheBlockerTheLanesAndTheOncomingTrafficInTheCarsFrame) {
  verify::PerceivedWorld world = twoLaneRoad();
  world.objects.push_back(box("T1", world::ObstacleType::fire_truck, 60.0, -1.75, 10.0, 2.5));
  world.objects.push_back(box("T2", world::ObstacleType::car, 150.0, 1.75, 4.5, 1.8, -6.0));
  world.objects.push_back(box("S1", world::ObstacleType::cone, 5.0, -1.75, 0.5, 0.5));  // behind
  const SceneSignature signature = signatureOf(world, "/Nav/FollowPath", "T1 blocks for 12.5 s");
  EXPECT_EQ(signature.reason_kind, "# blocks for # s");
  ASSERT_EQ(signature.lanes.size(), 2u);
  EXPECT_EQ(signature.lanes[0].index, 0);
  EXPECT_TRUE(signature.lanes[0].same_direction);
  EXPECT_EQ(signature.lanes[1].index, 1);
  EXPECT_FALSE(signature.lanes[1].same_direction);
  ASSERT_EQ(signature.blockers.size(), 1u) << "the cone behind the car is no blocker";
  EXPECT_EQ(signature.blockers[0].kind, "fire_truck");
  EXPECT_DOUBLE_EQ(signature.blockers[0].ahead_m, 15.0);
  EXPECT_DOUBLE_EQ(signature.blockers[0].lateral_m, 0.0);
  EXPECT_EQ(signature.blockers[0].first_lane, 0);
  EXPECT_EQ(signature.blockers[0].last_lane, 0);
  EXPECT_EQ(signature.oncoming, 1);
  EXPECT_DOUBLE_EQ(signature.nearest_oncoming_m, 110.0);
  EXPECT_DOUBLE_EQ(signature.curvature_per_m, 0.0);
}

TEST(SceneSignature, ACarDrivingTheOtherWayOnTheSameRoadSeesTheSameScene) {
  verify::PerceivedWorld forward = twoLaneRoad();
  forward.objects.push_back(box("T1", world::ObstacleType::truck, 60.0, -1.75, 10.0, 2.5));
  verify::PerceivedWorld backward = twoLaneRoad();
  backward.own_direction = world::LaneDirection::backward;
  backward.ego = {160.0, 1.75, geometry::kPi};
  backward.objects.push_back(box("T1", world::ObstacleType::truck, 140.0, 1.75, 10.0, 2.5));
  const SceneSignature a = signatureOf(forward, "/Nav/FollowPath", "blocked");
  const SceneSignature b = signatureOf(backward, "/Nav/FollowPath", "blocked");
  EXPECT_DOUBLE_EQ(distance(a, b), 0.0);
}

TEST(SceneSignature, TheDistanceGrowsWithEachDifference) {
  const SceneSignature same = truckAhead();
  EXPECT_DOUBLE_EQ(distance(same, truckAhead()), 0.0);
  const double moved = distance(same, truckAhead(80.0));
  EXPECT_DOUBLE_EQ(moved, 1.0) << "20 m farther ahead costs 1";
  EXPECT_GT(distance(same, truckAhead(60.0, 16.0)), 1.0);
  SceneSignature with_oncoming = same;
  with_oncoming.oncoming = 1;
  with_oncoming.nearest_oncoming_m = 80.0;
  EXPECT_DOUBLE_EQ(distance(same, with_oncoming), 3.0);
  SceneSignature three_lanes = same;
  three_lanes.lanes.push_back({2, 3.5, false});
  EXPECT_DOUBLE_EQ(distance(same, three_lanes), 10.0);
  EXPECT_DOUBLE_EQ(distance(three_lanes, same), 10.0);
}

TEST(SceneSignature, TheBinaryFormAndJsonKeepEveryField) {
  SceneSignature signature = truckAhead();
  signature.oncoming = 2;
  signature.nearest_oncoming_m = 42.5;
  signature.curvature_per_m = 0.01;
  SceneSignature decoded;
  ASSERT_TRUE(decode(encode(signature), decoded));
  EXPECT_EQ(toJson(decoded), toJson(signature));
  EXPECT_EQ(toJson(signatureFromJson(toJson(signature))), toJson(signature));
  std::string truncated = encode(signature);
  truncated.pop_back();
  EXPECT_FALSE(decode(truncated, decoded));
}

TEST(PatchLibrary, StoresAndFindsTheNearestEntryFirstAcrossReopens) {
  const TempFolder folder("nearest");
  const std::string path = folder.file("library.sqlite");
  {
    PatchLibrary::Opened opened = PatchLibrary::open(path);
    ASSERT_TRUE(opened.library) << opened.warning;
    EXPECT_EQ(opened.notice, "patch library " + path + ": did not exist, created empty");
    ASSERT_TRUE(opened.library->store(entryFor(truckAhead(90.0), "<far/>")).ok());
    ASSERT_TRUE(opened.library->store(entryFor(truckAhead(62.0), "<near/>")).ok());
  }
  const auto library = openOrFail(path);
  const auto found = library->nearest(truckAhead(60.0), 3, 40.0);
  ASSERT_TRUE(found.ok()) << found.error();
  ASSERT_EQ(found->size(), 2u);
  EXPECT_EQ(library->get(found->at(0).id)->patch_xml, "<near/>");
  EXPECT_NEAR(found->at(0).distance, 0.1, 1e-9);
  EXPECT_NEAR(found->at(1).distance, 1.5, 1e-9);
  const auto excluded = library->nearest(truckAhead(60.0), 3, 40.0, {found->at(0).id});
  ASSERT_EQ(excluded->size(), 1u);
  EXPECT_EQ(excluded->at(0).id, found->at(1).id);
  EXPECT_TRUE(library->nearest(truckAhead(60.0), 3, 1.0)->size() == 1u) << "max_distance bounds it";
  const Entry entry = library->get(found->at(0).id).value();
  EXPECT_EQ(entry.catalog_version, "0123456789abcdef");
  EXPECT_EQ(entry.verification.at("copies"), 16);
  EXPECT_EQ(entry.generation_tokens, 7600);
  EXPECT_EQ(entry.signature.failed_node_path, "/Nav/FollowPath");
}

TEST(PatchLibrary, ABadEndingDemotesAndRepeatedBadEndingsRetire) {
  const TempFolder folder("demote");
  const auto library = openOrFail(folder.file("library.sqlite"));
  const std::int64_t id = library->store(entryFor(truckAhead())).value();
  ASSERT_TRUE(library->recordReuse(id, ReuseEnding::succeeded, "goal reached").ok());
  ASSERT_TRUE(library->recordReuse(id, ReuseEnding::collision, "hit a car").ok());
  auto found = library->nearest(truckAhead(), 1, 40.0);
  ASSERT_EQ(found->size(), 1u);
  EXPECT_DOUBLE_EQ(found->at(0).distance, 4.0) << "one bad ending adds its demotion";
  ASSERT_TRUE(library->recordReuse(id, ReuseEnding::patch_failed, "PassObstacle failed").ok());
  EXPECT_TRUE(library->nearest(truckAhead(), 1, 40.0)->empty()) << "two bad endings in a row";
  const Entry entry = library->get(id).value();
  EXPECT_TRUE(entry.retired);
  EXPECT_EQ(entry.reuses, 3);
  EXPECT_EQ(entry.good_ends, 1);
  EXPECT_EQ(entry.bad_ends, 2);
  ASSERT_EQ(entry.history.size(), 3u);
  EXPECT_EQ(entry.history[1].ending, "collision");
  EXPECT_EQ(entry.history[1].detail, "hit a car");
  EXPECT_FALSE(library->recordReuse(id + 100, ReuseEnding::succeeded, "").ok());
}

TEST(PatchLibrary, StaysWithinItsBoundsDroppingTheLeastUsefulFirst) {
  const TempFolder folder("bounds");
  LibraryLimits limits;
  limits.max_entries = 2;
  const auto library = openOrFail(folder.file("library.sqlite"), limits);
  const std::int64_t useful = library->store(entryFor(truckAhead(), "<useful/>")).value();
  ASSERT_TRUE(library->recordReuse(useful, ReuseEnding::succeeded, "").ok());
  const std::int64_t bad = library->store(entryFor(truckAhead(), "<bad/>")).value();
  ASSERT_TRUE(library->recordReuse(bad, ReuseEnding::collision, "").ok());
  const std::int64_t fresh = library->store(entryFor(truckAhead(), "<fresh/>")).value();
  const auto entries = library->list().value();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].id, useful);
  EXPECT_EQ(entries[1].id, fresh);

  LibraryLimits small;
  small.max_bytes = 5000;
  const auto by_bytes = openOrFail(folder.file("bytes.sqlite"), small);
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(by_bytes->store(entryFor(truckAhead(), std::string(1500, 'x'))).ok());
  }
  EXPECT_LE(by_bytes->list()->size(), 3u);
  EXPECT_GE(by_bytes->list()->size(), 1u);
}

TEST(PatchLibrary, ExportsAndImportsEntriesWithTheirHistoryAsJsonLines) {
  const TempFolder folder("export");
  const auto source = openOrFail(folder.file("a.sqlite"));
  const std::int64_t id = source->store(entryFor(truckAhead(), "<one/>")).value();
  ASSERT_TRUE(source->recordReuse(id, ReuseEnding::succeeded, "goal").ok());
  ASSERT_TRUE(source->store(entryFor(truckAhead(70.0), "<two/>")).ok());
  const std::string lines = source->exportJsonLines().value();
  EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 2);

  const auto target = openOrFail(folder.file("b.sqlite"));
  std::istringstream in(lines);
  ASSERT_EQ(target->importJsonLines(in).value(), 2);
  const auto entries = target->list().value();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].patch_xml, "<one/>");
  EXPECT_EQ(entries[0].good_ends, 1);
  EXPECT_EQ(target->get(entries[0].id)->history.size(), 1u);

  std::istringstream broken(lines + "{\"patch_xml\": 3}\n");
  const auto refused = target->importJsonLines(broken);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().rfind("line 3: not an entry: ", 0), 0u) << refused.error();
  EXPECT_EQ(target->list()->size(), 2u) << "a malformed line imports nothing";
}

// Bad input: each case warns, leaves no library and never changes the file.

TEST(PatchLibraryBadInput, AFileInAMissingFolderIsAWarning) {
  const TempFolder folder("missing");
  const std::string path = folder.file("no/such/folder/library.sqlite");
  const PatchLibrary::Opened opened = PatchLibrary::open(path);
  EXPECT_FALSE(opened.library);
  EXPECT_EQ(opened.warning, "patch library " + path + ": its folder " +
                                folder.file("no/such/folder") + " does not exist");
  EXPECT_FALSE(fs::exists(folder.file("no")));
}

TEST(PatchLibraryBadInput, ACorruptFileIsAWarningAndStaysAsItWas) {
  const TempFolder folder("corrupt");
  const std::string path = folder.file("library.sqlite");
  const std::string garbage(4096, '\x5a');
  std::ofstream(path, std::ios::binary) << garbage;
  const PatchLibrary::Opened opened = PatchLibrary::open(path);
  EXPECT_FALSE(opened.library);
  EXPECT_EQ(opened.warning,
            "patch library " + path + ": the file is not a readable SQLite database (corrupt?)");
  std::ifstream in(path, std::ios::binary);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(in)), {}), garbage);
}

TEST(PatchLibraryBadInput, ALockedFileIsAWarningAndItsEntriesSurvive) {
  const TempFolder folder("locked");
  const std::string path = folder.file("library.sqlite");
  ASSERT_TRUE(openOrFail(path)->store(entryFor(truckAhead())).ok());
  // Another process holds the file exclusively (EXCLUSIVE locking mode and a write).
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "PRAGMA locking_mode = EXCLUSIVE; BEGIN EXCLUSIVE;", nullptr,
                         nullptr, nullptr),
            SQLITE_OK);
  LibraryLimits impatient;
  impatient.busy_timeout_ms = 100;
  const PatchLibrary::Opened opened = PatchLibrary::open(path, impatient);
  EXPECT_FALSE(opened.library);
  EXPECT_EQ(opened.warning, "patch library " + path + ": the file is locked by another process");
  ASSERT_EQ(sqlite3_exec(holder, "COMMIT;", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(holder);
  EXPECT_EQ(openOrFail(path)->list()->size(), 1u);
}

TEST(PatchLibraryBadInput, AWriteWhileAnotherProcessWritesIsAWarningAndLosesNothing) {
  const TempFolder folder("busy_write");
  const std::string path = folder.file("library.sqlite");
  LibraryLimits impatient;
  impatient.busy_timeout_ms = 100;
  const auto library = openOrFail(path, impatient);
  const std::int64_t id = library->store(entryFor(truckAhead())).value();
  sqlite3* writer = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &writer), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(writer, "BEGIN IMMEDIATE;", nullptr, nullptr, nullptr), SQLITE_OK);
  const auto refused = library->recordReuse(id, ReuseEnding::succeeded, "");
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error(), "patch library " + path + ": the file is locked by another process");
  EXPECT_EQ(library->nearest(truckAhead(), 1, 40.0)->size(), 1u) << "a WAL reader never waits";
  ASSERT_EQ(sqlite3_exec(writer, "COMMIT;", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(writer);
  EXPECT_TRUE(library->recordReuse(id, ReuseEnding::succeeded, "").ok());
  EXPECT_EQ(library->get(id)->reuses, 1);
}

TEST(PatchLibraryBadInput, ANewerSchemaIsAWarningAndTheFileIsLeftUntouched) {
  const TempFolder folder("newer");
  const std::string path = folder.file("library.sqlite");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "CREATE TABLE future (x); PRAGMA user_version = 99;", nullptr, nullptr,
                         nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  const PatchLibrary::Opened opened = PatchLibrary::open(path);
  EXPECT_FALSE(opened.library);
  EXPECT_EQ(opened.warning, "patch library " + path +
                                ": written with schema 99, newer than this "
                                "build's " +
                                std::to_string(kSchemaVersion) + "; left untouched");
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &statement, nullptr);
  ASSERT_EQ(sqlite3_step(statement), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(statement, 0), 99);
  sqlite3_finalize(statement);
  sqlite3_close(db);
}

TEST(PatchLibraryMigration, AFileOfSchemaOneKeepsItsEntries) {
  const TempFolder folder("migrate");
  const std::string path = folder.file("library.sqlite");
  {
    // Write a file as schema 1 did, through today's code, then take it back to schema 1.
    const auto library = openOrFail(path);
    ASSERT_TRUE(library->store(entryFor(truckAhead(), "<old/>")).ok());
  }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "DROP INDEX reuses_by_entry;"
                         "ALTER TABLE entries DROP COLUMN generation_tokens;"
                         "ALTER TABLE entries DROP COLUMN generation_ms;"
                         "PRAGMA user_version = 1;",
                         nullptr, nullptr, nullptr),
            SQLITE_OK)
      << sqlite3_errmsg(db);
  sqlite3_close(db);
  const auto migrated = openOrFail(path);
  const auto entries = migrated->list().value();
  ASSERT_EQ(entries.size(), 1u);
  EXPECT_EQ(entries[0].patch_xml, "<old/>");
  EXPECT_EQ(entries[0].generation_tokens, 0) << "a column schema 1 had not";
  ASSERT_TRUE(migrated->store(entryFor(truckAhead())).ok());
}

TEST(CatalogVersion, IsTheSameForTheSameTextAndChangesWithIt) {
  EXPECT_EQ(catalogVersion("<TreeNodesModel/>"), catalogVersion("<TreeNodesModel/>"));
  EXPECT_NE(catalogVersion("<TreeNodesModel/>"), catalogVersion("<TreeNodesModel />"));
  EXPECT_EQ(catalogVersion("").size(), 16u);
}

}  // namespace
}  // namespace p2p::library
