#pragma once

/// The library of verified patches (docs/patch_library.md): one SQLite file in WAL mode that
/// parallel p2p_eval jobs and the ROS trigger share. Each entry is a patch that passed
/// verification and reached its goal, with the failure and the scene it repaired; lookups
/// give the nearest entries by scene signature, and the repair loop verifies each again in
/// the world at hand before any swap. Every error is a value: a file that cannot be used
/// leaves the stack without a library, never stops it, and is never rewritten.

#include <cstdint>
#include <istream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/library/scene_signature.hpp"
#include "prompts_to_pavement/world/result.hpp"

struct sqlite3;

namespace p2p::library {

/// The schema this build writes (PRAGMA user_version); older files are migrated on open,
/// newer ones are left untouched.
inline constexpr int kSchemaVersion = 2;

/// How a swapped library patch ended. Every ending but `succeeded` is bad and demotes it.
enum class ReuseEnding { succeeded, collision, patch_failed, operator_called };
const char* toString(ReuseEnding ending);
std::optional<ReuseEnding> parseReuseEnding(const std::string& text);

/// What a new entry records.
struct NewEntry {
  std::string patch_xml;
  /// The catalog the patch was validated against (catalogVersion of its text).
  std::string catalog_version;
  /// The scene and the failure it repaired (failed node path, reason kind).
  SceneSignature signature;
  std::string reason;  ///< the failure's reason as it was
  /// The verification that accepted it: decision, copies, passed, seed, chosen setting.
  nlohmann::json verification = nlohmann::json::object();
  /// What generating it cost the agents: what each reuse saves.
  int generation_tokens = 0;
  double generation_ms = 0.0;
};

struct ReuseRecord {
  double at_unix_s = 0.0;
  std::string ending;
  std::string detail;
};

struct Entry : NewEntry {
  std::int64_t id = 0;
  double created_unix_s = 0.0;
  double last_used_unix_s = 0.0;
  int reuses = 0;
  int good_ends = 0;
  int bad_ends = 0;
  int bad_ends_in_a_row = 0;
  bool retired = false;
  std::vector<ReuseRecord> history;  ///< oldest first
};

nlohmann::json toJson(const Entry& entry);
/// An entry as toJson wrote it; throws nlohmann::json::exception when malformed.
Entry entryFromJson(const nlohmann::json& json);

/// The version of a catalog (trees/catalog.xml's text): 16 hex digits of its FNV-1a hash.
std::string catalogVersion(const std::string& catalog_xml);

struct LibraryLimits {
  /// Size bound: beyond either, the least useful entries go (retired first, then by
  /// usefulness, then least recently used).
  int max_entries = 2000;
  std::int64_t max_bytes = 64LL << 20;
  /// Bad endings in a row that retire an entry; each bad ending adds `demotion_per_bad_end`
  /// to its distance in lookups.
  int retire_after_bad_ends = 2;
  double demotion_per_bad_end = 4.0;
  /// How long a statement waits for another process's lock before it gives up.
  int busy_timeout_ms = 5000;
};

/// A lookup's answer: an entry and its distance (signature distance plus its demotion).
struct Candidate {
  std::int64_t id = 0;
  double distance = 0.0;
};

/// Safe to share between threads (the ROS trigger's worker and its callbacks): one call at a
/// time.
class PatchLibrary {
 public:
  /// The library at `path`, or why it cannot be used (`warning`, and no library). A file
  /// that does not exist is created, with a `notice`, when its folder exists.
  struct Opened {
    std::unique_ptr<PatchLibrary> library;
    std::string warning;
    std::string notice;
  };
  static Opened open(const std::string& path, LibraryLimits limits = {});

  ~PatchLibrary();
  PatchLibrary(const PatchLibrary&) = delete;
  PatchLibrary& operator=(const PatchLibrary&) = delete;

  /// The `k` nearest entries to `signature` that are not retired and not in `excluded`,
  /// nearest first, at most `max_distance` away.
  world::Result<std::vector<Candidate>> nearest(const SceneSignature& signature, int k,
                                                double max_distance,
                                                const std::vector<std::int64_t>& excluded = {});
  /// One entry with its history of reuses.
  world::Result<Entry> get(std::int64_t id);
  /// Every entry (without histories), by id.
  world::Result<std::vector<Entry>> list();
  /// Stores a new entry, then keeps the library within its limits; returns its id.
  world::Result<std::int64_t> store(const NewEntry& entry);
  /// A swap of entry `id` ended so: counts and demotes it; enough bad endings in a row
  /// retire it.
  world::Result<bool> recordReuse(std::int64_t id, ReuseEnding ending, const std::string& detail);
  /// Removes entry `id`; false when there was none.
  world::Result<bool> remove(std::int64_t id);
  /// Every entry with its history as one JSON object per line.
  world::Result<std::string> exportJsonLines();
  /// Entries as exportJsonLines writes them, each stored as a new entry with its counts and
  /// history, in one transaction: a malformed line imports nothing and names the line.
  world::Result<int> importJsonLines(std::istream& in);

  const std::string& path() const { return path_; }
  const LibraryLimits& limits() const { return limits_; }

 private:
  PatchLibrary(sqlite3* db, std::string path, LibraryLimits limits);
  world::Result<std::int64_t> insert(const Entry& entry);
  world::Result<bool> enforceLimits();
  world::Result<bool> refreshCache();

  std::recursive_mutex mutex_;
  sqlite3* db_ = nullptr;
  std::string path_;
  LibraryLimits limits_;
  /// The decoded signatures of the live entries, reloaded when the file changed (another
  /// connection's commit or our own write): lookups among 10,000 entries stay in memory.
  struct Cached {
    std::int64_t id = 0;
    int bad_ends = 0;
    SceneSignature signature;
  };
  std::vector<Cached> cache_;
  std::optional<std::int64_t> cached_data_version_;
  bool cache_stale_ = true;
};

}  // namespace p2p::library
