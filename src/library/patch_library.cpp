#include "prompts_to_pavement/library/patch_library.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>

namespace p2p::library {
namespace fs = std::filesystem;
namespace {

using world::Error;

double nowUnixS() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// The migrations, one per schema version: migration k brings a file of version k to k + 1.
/// A file is only ever moved forward, in one transaction, so an interrupted migration leaves
/// it as it was.
const std::vector<const char*>& migrations() {
  static const std::vector<const char*> steps = {
      // 0 -> 1: entries and their reuses.
      "CREATE TABLE entries ("
      " id INTEGER PRIMARY KEY AUTOINCREMENT,"
      " created_unix_s REAL NOT NULL, last_used_unix_s REAL NOT NULL,"
      " patch_xml TEXT NOT NULL, catalog_version TEXT NOT NULL,"
      " failed_node_path TEXT NOT NULL, reason_kind TEXT NOT NULL, reason TEXT NOT NULL,"
      " signature_json TEXT NOT NULL, signature_blob BLOB NOT NULL,"
      " verification_json TEXT NOT NULL,"
      " reuses INTEGER NOT NULL DEFAULT 0, good_ends INTEGER NOT NULL DEFAULT 0,"
      " bad_ends INTEGER NOT NULL DEFAULT 0, bad_ends_in_a_row INTEGER NOT NULL DEFAULT 0,"
      " retired INTEGER NOT NULL DEFAULT 0);"
      "CREATE TABLE reuses ("
      " id INTEGER PRIMARY KEY AUTOINCREMENT,"
      " entry_id INTEGER NOT NULL REFERENCES entries(id) ON DELETE CASCADE,"
      " at_unix_s REAL NOT NULL, ending TEXT NOT NULL, detail TEXT NOT NULL);",
      // 1 -> 2: what generating an entry cost, so that reuses report what they saved; the
      // histories by entry.
      "ALTER TABLE entries ADD COLUMN generation_tokens INTEGER NOT NULL DEFAULT 0;"
      "ALTER TABLE entries ADD COLUMN generation_ms REAL NOT NULL DEFAULT 0;"
      "CREATE INDEX reuses_by_entry ON reuses(entry_id);",
  };
  return steps;
}

/// What an entry's row takes in the file, near enough for the size bound.
constexpr const char* kEntryBytes =
    "(length(patch_xml) + length(signature_json) + length(signature_blob) +"
    " length(verification_json) + length(reason) + 128)";

/// A prepared statement, finalized when it goes.
class Statement {
 public:
  Statement(sqlite3* db, const std::string& sql) : db_(db) {
    code_ = sqlite3_prepare_v2(db, sql.c_str(), -1, &statement_, nullptr);
  }
  ~Statement() { sqlite3_finalize(statement_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool prepared() const { return code_ == SQLITE_OK; }
  Statement& bind(int index, const std::string& text) {
    sqlite3_bind_text(statement_, index, text.data(), static_cast<int>(text.size()),
                      SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bindBlob(int index, const std::string& bytes) {
    sqlite3_bind_blob(statement_, index, bytes.data(), static_cast<int>(bytes.size()),
                      SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int index, double value) {
    sqlite3_bind_double(statement_, index, value);
    return *this;
  }
  Statement& bind(int index, std::int64_t value) {
    sqlite3_bind_int64(statement_, index, value);
    return *this;
  }
  /// SQLITE_ROW, SQLITE_DONE or an error code.
  int step() { return code_ = sqlite3_step(statement_); }
  int code() const { return code_; }
  std::string text(int column) const {
    const auto* data = reinterpret_cast<const char*>(sqlite3_column_text(statement_, column));
    return data ? std::string(data, sqlite3_column_bytes(statement_, column)) : std::string();
  }
  std::string blob(int column) const {
    const auto* data = static_cast<const char*>(sqlite3_column_blob(statement_, column));
    return data ? std::string(data, sqlite3_column_bytes(statement_, column)) : std::string();
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }
  double real(int column) const { return sqlite3_column_double(statement_, column); }

 private:
  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
  int code_ = SQLITE_OK;
};

/// Plain words for a SQLite failure of `what`: a lock held too long, a file that is not a
/// database, or SQLite's own message.
std::string describeFailure(sqlite3* db, int code, const std::string& what) {
  const int primary = code & 0xff;
  if (primary == SQLITE_BUSY || primary == SQLITE_LOCKED) {
    return what + ": the file is locked by another process";
  }
  if (primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT) {
    return what + ": the file is not a readable SQLite database (corrupt?)";
  }
  return what + ": " + (db ? sqlite3_errmsg(db) : sqlite3_errstr(code));
}

world::Result<bool> execute(sqlite3* db, const std::string& sql, const std::string& what) {
  char* message = nullptr;
  const int code = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
  sqlite3_free(message);
  if (code != SQLITE_OK) return Error{describeFailure(db, code, what)};
  return true;
}

world::Result<std::int64_t> pragmaInteger(sqlite3* db, const std::string& pragma,
                                          const std::string& what) {
  Statement statement(db, "PRAGMA " + pragma);
  if (!statement.prepared()) return Error{describeFailure(db, statement.code(), what)};
  if (statement.step() != SQLITE_ROW) return Error{describeFailure(db, statement.code(), what)};
  return statement.integer(0);
}

/// A transaction that rolls back unless committed.
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) {}
  ~Transaction() {
    if (open_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  world::Result<bool> begin(const std::string& what) {
    auto begun = execute(db_, "BEGIN IMMEDIATE", what);
    open_ = begun.ok();
    return begun;
  }
  world::Result<bool> commit(const std::string& what) {
    auto committed = execute(db_, "COMMIT", what);
    if (committed.ok()) open_ = false;
    return committed;
  }

 private:
  sqlite3* db_;
  bool open_ = false;
};

world::Result<bool> migrate(sqlite3* db, const std::string& what) {
  Transaction transaction(db);
  if (auto begun = transaction.begin(what); !begun) return begun;
  // Another process may have migrated it since we looked.
  const auto version = pragmaInteger(db, "user_version", what);
  if (!version) return Error{version.error()};
  for (std::int64_t step = version.value(); step < kSchemaVersion; ++step) {
    if (auto done = execute(db, migrations()[step], what); !done) return done;
  }
  if (auto set = execute(db, "PRAGMA user_version = " + std::to_string(kSchemaVersion), what);
      !set) {
    return set;
  }
  return transaction.commit(what);
}

constexpr const char* kEntryColumns =
    "id, created_unix_s, last_used_unix_s, patch_xml, catalog_version, reason, signature_json,"
    " verification_json, reuses, good_ends, bad_ends, bad_ends_in_a_row, retired,"
    " generation_tokens, generation_ms";

world::Result<Entry> entryFromRow(const Statement& row) {
  Entry entry;
  entry.id = row.integer(0);
  entry.created_unix_s = row.real(1);
  entry.last_used_unix_s = row.real(2);
  entry.patch_xml = row.text(3);
  entry.catalog_version = row.text(4);
  entry.reason = row.text(5);
  try {
    entry.signature = signatureFromJson(nlohmann::json::parse(row.text(6)));
    entry.verification = nlohmann::json::parse(row.text(7));
  } catch (const nlohmann::json::exception& error) {
    return Error{"entry " + std::to_string(entry.id) + " is damaged: " + error.what()};
  }
  entry.reuses = static_cast<int>(row.integer(8));
  entry.good_ends = static_cast<int>(row.integer(9));
  entry.bad_ends = static_cast<int>(row.integer(10));
  entry.bad_ends_in_a_row = static_cast<int>(row.integer(11));
  entry.retired = row.integer(12) != 0;
  entry.generation_tokens = static_cast<int>(row.integer(13));
  entry.generation_ms = row.real(14);
  return entry;
}

}  // namespace

const char* toString(ReuseEnding ending) {
  switch (ending) {
    case ReuseEnding::succeeded:
      return "succeeded";
    case ReuseEnding::collision:
      return "collision";
    case ReuseEnding::patch_failed:
      return "patch_failed";
    case ReuseEnding::operator_called:
      return "operator_called";
  }
  return "unknown";
}

std::optional<ReuseEnding> parseReuseEnding(const std::string& text) {
  for (const ReuseEnding ending : {ReuseEnding::succeeded, ReuseEnding::collision,
                                   ReuseEnding::patch_failed, ReuseEnding::operator_called}) {
    if (text == toString(ending)) return ending;
  }
  return std::nullopt;
}

std::string catalogVersion(const std::string& catalog_xml) {
  std::uint64_t hash = 1469598103934665603ULL;
  for (const unsigned char c : catalog_xml) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

nlohmann::json toJson(const Entry& entry) {
  nlohmann::json history = nlohmann::json::array();
  for (const ReuseRecord& reuse : entry.history) {
    history.push_back(
        {{"at_unix_s", reuse.at_unix_s}, {"ending", reuse.ending}, {"detail", reuse.detail}});
  }
  return {{"id", entry.id},
          {"created_unix_s", entry.created_unix_s},
          {"last_used_unix_s", entry.last_used_unix_s},
          {"patch_xml", entry.patch_xml},
          {"catalog_version", entry.catalog_version},
          {"reason", entry.reason},
          {"signature", toJson(entry.signature)},
          {"verification", entry.verification},
          {"generation_tokens", entry.generation_tokens},
          {"generation_ms", entry.generation_ms},
          {"reuses", entry.reuses},
          {"good_ends", entry.good_ends},
          {"bad_ends", entry.bad_ends},
          {"bad_ends_in_a_row", entry.bad_ends_in_a_row},
          {"retired", entry.retired},
          {"history", history}};
}

Entry entryFromJson(const nlohmann::json& json) {
  Entry entry;
  entry.id = json.value("id", std::int64_t{0});
  entry.created_unix_s = json.at("created_unix_s").get<double>();
  entry.last_used_unix_s = json.at("last_used_unix_s").get<double>();
  entry.patch_xml = json.at("patch_xml").get<std::string>();
  entry.catalog_version = json.at("catalog_version").get<std::string>();
  entry.reason = json.at("reason").get<std::string>();
  entry.signature = signatureFromJson(json.at("signature"));
  entry.verification = json.at("verification");
  entry.generation_tokens = json.at("generation_tokens").get<int>();
  entry.generation_ms = json.at("generation_ms").get<double>();
  entry.reuses = json.at("reuses").get<int>();
  entry.good_ends = json.at("good_ends").get<int>();
  entry.bad_ends = json.at("bad_ends").get<int>();
  entry.bad_ends_in_a_row = json.at("bad_ends_in_a_row").get<int>();
  entry.retired = json.at("retired").get<bool>();
  for (const auto& reuse : json.at("history")) {
    entry.history.push_back({reuse.at("at_unix_s").get<double>(),
                             reuse.at("ending").get<std::string>(),
                             reuse.at("detail").get<std::string>()});
  }
  if (entry.patch_xml.empty())
    throw nlohmann::json::other_error::create(501, "empty patch_xml", nullptr);
  return entry;
}

PatchLibrary::Opened PatchLibrary::open(const std::string& path, LibraryLimits limits) {
  Opened opened;
  const std::string what = "patch library " + path;
  const fs::path file(path);
  std::error_code error;
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, error)) {
    opened.warning = what + ": its folder " + folder.string() + " does not exist";
    return opened;
  }
  const bool existed = fs::exists(file, error);
  if (existed && !fs::is_regular_file(file, error)) {
    opened.warning = what + ": not a regular file";
    return opened;
  }
  sqlite3* db = nullptr;
  const int code =
      sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (code != SQLITE_OK) {
    opened.warning = describeFailure(db, code, what);
    sqlite3_close(db);
    return opened;
  }
  std::unique_ptr<PatchLibrary> library(new PatchLibrary(db, path, limits));
  sqlite3_busy_timeout(db, limits.busy_timeout_ms);
  const auto version = pragmaInteger(db, "user_version", what);
  if (!version) {
    opened.warning = version.error();
    return opened;
  }
  if (version.value() > kSchemaVersion) {
    opened.warning = what + ": written with schema " + std::to_string(version.value()) +
                     ", newer than this build's " + std::to_string(kSchemaVersion) +
                     "; left untouched";
    return opened;
  }
  // WAL: readers never wait for a writer, and parallel jobs append without blocking lookups.
  {
    Statement wal(db, "PRAGMA journal_mode = WAL");
    const int code = wal.prepared() ? wal.step() : wal.code();
    if (code != SQLITE_ROW || wal.text(0) != "wal") {
      // A row with another mode: another process holds the file in its own journal mode.
      opened.warning = describeFailure(db, code == SQLITE_ROW ? SQLITE_BUSY : code, what);
      return opened;
    }
  }
  for (const char* pragma : {"PRAGMA foreign_keys = ON", "PRAGMA synchronous = NORMAL"}) {
    if (auto set = execute(db, pragma, what); !set) {
      opened.warning = set.error();
      return opened;
    }
  }
  if (version.value() < kSchemaVersion) {
    if (auto migrated = migrate(db, what); !migrated) {
      opened.warning = migrated.error();
      return opened;
    }
  }
  // A damaged file can have a readable header: read every entry's signature once.
  if (auto read = library->refreshCache(); !read) {
    opened.warning = read.error();
    return opened;
  }
  if (!existed) opened.notice = what + ": did not exist, created empty";
  opened.library = std::move(library);
  return opened;
}

PatchLibrary::PatchLibrary(sqlite3* db, std::string path, LibraryLimits limits)
    : db_(db), path_(std::move(path)), limits_(limits) {}

PatchLibrary::~PatchLibrary() {
  sqlite3_close(db_);
}

world::Result<bool> PatchLibrary::refreshCache() {
  const std::string what = "patch library " + path_;
  const auto version = pragmaInteger(db_, "data_version", what);
  if (!version) return Error{version.error()};
  if (!cache_stale_ && cached_data_version_ == version.value()) return true;
  Statement rows(db_, "SELECT id, bad_ends, signature_blob FROM entries WHERE retired = 0");
  if (!rows.prepared()) return Error{describeFailure(db_, rows.code(), what)};
  std::vector<Cached> loaded;
  while (rows.step() == SQLITE_ROW) {
    Cached entry;
    entry.id = rows.integer(0);
    entry.bad_ends = static_cast<int>(rows.integer(1));
    // An entry whose signature does not decode is never a candidate; the rest still are.
    if (decode(rows.blob(2), entry.signature)) loaded.push_back(std::move(entry));
  }
  if (rows.code() != SQLITE_DONE) return Error{describeFailure(db_, rows.code(), what)};
  cache_ = std::move(loaded);
  cached_data_version_ = version.value();
  cache_stale_ = false;
  return true;
}

world::Result<std::vector<Candidate>> PatchLibrary::nearest(
    const SceneSignature& signature, int k, double max_distance,
    const std::vector<std::int64_t>& excluded) {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  if (auto read = refreshCache(); !read) return Error{read.error()};
  std::vector<Candidate> candidates;
  for (const Cached& entry : cache_) {
    if (std::find(excluded.begin(), excluded.end(), entry.id) != excluded.end()) continue;
    const double d =
        distance(signature, entry.signature) + limits_.demotion_per_bad_end * entry.bad_ends;
    if (d <= max_distance) candidates.push_back({entry.id, d});
  }
  const std::size_t keep = std::min<std::size_t>(std::max(k, 0), candidates.size());
  std::partial_sort(candidates.begin(), candidates.begin() + keep, candidates.end(),
                    [](const Candidate& a, const Candidate& b) {
                      return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
                    });
  candidates.resize(keep);
  return candidates;
}

world::Result<Entry> PatchLibrary::get(std::int64_t id) {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::string what = "patch library " + path_;
  Statement row(db_, std::string("SELECT ") + kEntryColumns + " FROM entries WHERE id = ?");
  if (!row.prepared()) return Error{describeFailure(db_, row.code(), what)};
  row.bind(1, id);
  if (row.step() != SQLITE_ROW) {
    if (row.code() == SQLITE_DONE) return Error{"no entry " + std::to_string(id) + " in " + what};
    return Error{describeFailure(db_, row.code(), what)};
  }
  auto entry = entryFromRow(row);
  if (!entry) return entry;
  Statement history(db_,
                    "SELECT at_unix_s, ending, detail FROM reuses WHERE entry_id = ? ORDER BY id");
  if (!history.prepared()) return Error{describeFailure(db_, history.code(), what)};
  history.bind(1, id);
  while (history.step() == SQLITE_ROW) {
    entry.value().history.push_back({history.real(0), history.text(1), history.text(2)});
  }
  if (history.code() != SQLITE_DONE) return Error{describeFailure(db_, history.code(), what)};
  return entry;
}

world::Result<std::vector<Entry>> PatchLibrary::list() {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::string what = "patch library " + path_;
  Statement rows(db_, std::string("SELECT ") + kEntryColumns + " FROM entries ORDER BY id");
  if (!rows.prepared()) return Error{describeFailure(db_, rows.code(), what)};
  std::vector<Entry> entries;
  while (rows.step() == SQLITE_ROW) {
    auto entry = entryFromRow(rows);
    if (!entry) return Error{entry.error()};
    entries.push_back(std::move(entry.value()));
  }
  if (rows.code() != SQLITE_DONE) return Error{describeFailure(db_, rows.code(), what)};
  return entries;
}

world::Result<std::int64_t> PatchLibrary::insert(const Entry& entry) {
  const std::string what = "patch library " + path_;
  Statement insert(
      db_,
      "INSERT INTO entries (created_unix_s, last_used_unix_s, patch_xml, catalog_version,"
      " failed_node_path, reason_kind, reason, signature_json, signature_blob,"
      " verification_json, reuses, good_ends, bad_ends, bad_ends_in_a_row, retired,"
      " generation_tokens, generation_ms)"
      " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!insert.prepared()) return Error{describeFailure(db_, insert.code(), what)};
  insert.bind(1, entry.created_unix_s)
      .bind(2, entry.last_used_unix_s)
      .bind(3, entry.patch_xml)
      .bind(4, entry.catalog_version)
      .bind(5, entry.signature.failed_node_path)
      .bind(6, entry.signature.reason_kind)
      .bind(7, entry.reason)
      .bind(8, toJson(entry.signature).dump())
      .bindBlob(9, encode(entry.signature))
      .bind(10, entry.verification.dump())
      .bind(11, std::int64_t{entry.reuses})
      .bind(12, std::int64_t{entry.good_ends})
      .bind(13, std::int64_t{entry.bad_ends})
      .bind(14, std::int64_t{entry.bad_ends_in_a_row})
      .bind(15, std::int64_t{entry.retired ? 1 : 0})
      .bind(16, std::int64_t{entry.generation_tokens})
      .bind(17, entry.generation_ms);
  if (insert.step() != SQLITE_DONE) return Error{describeFailure(db_, insert.code(), what)};
  const std::int64_t id = sqlite3_last_insert_rowid(db_);
  for (const ReuseRecord& reuse : entry.history) {
    Statement record(
        db_, "INSERT INTO reuses (entry_id, at_unix_s, ending, detail) VALUES (?, ?, ?, ?)");
    record.bind(1, id).bind(2, reuse.at_unix_s).bind(3, reuse.ending).bind(4, reuse.detail);
    if (record.step() != SQLITE_DONE) return Error{describeFailure(db_, record.code(), what)};
  }
  cache_stale_ = true;
  return id;
}

world::Result<bool> PatchLibrary::enforceLimits() {
  const std::string what = "patch library " + path_ + " (size bound)";
  while (true) {
    Statement size(
        db_, std::string("SELECT COUNT(*), COALESCE(SUM(") + kEntryBytes + "), 0) FROM entries");
    if (!size.prepared() || size.step() != SQLITE_ROW)
      return Error{describeFailure(db_, size.code(), what)};
    if (size.integer(0) <= limits_.max_entries && size.integer(1) <= limits_.max_bytes) return true;
    // Least useful first: retired, then fewest good endings against bad ones, then the one
    // used longest ago.
    if (auto evicted = execute(db_,
                               "DELETE FROM entries WHERE id = (SELECT id FROM entries ORDER BY"
                               " retired DESC, good_ends - 2 * bad_ends ASC, last_used_unix_s ASC,"
                               " id ASC LIMIT 1)",
                               what);
        !evicted) {
      return evicted;
    }
    cache_stale_ = true;
  }
}

world::Result<std::int64_t> PatchLibrary::store(const NewEntry& entry) {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::string what = "patch library " + path_;
  Entry stored;
  static_cast<NewEntry&>(stored) = entry;
  stored.created_unix_s = stored.last_used_unix_s = nowUnixS();
  Transaction transaction(db_);
  if (auto begun = transaction.begin(what); !begun) return Error{begun.error()};
  const auto id = insert(stored);
  if (!id) return id;
  if (auto bounded = enforceLimits(); !bounded) return Error{bounded.error()};
  if (auto committed = transaction.commit(what); !committed) return Error{committed.error()};
  return id;
}

world::Result<bool> PatchLibrary::recordReuse(std::int64_t id, ReuseEnding ending,
                                              const std::string& detail) {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::string what = "patch library " + path_;
  const bool bad = ending != ReuseEnding::succeeded;
  Transaction transaction(db_);
  if (auto begun = transaction.begin(what); !begun) return begun;
  Statement update(db_,
                   "UPDATE entries SET reuses = reuses + 1, last_used_unix_s = ?,"
                   " good_ends = good_ends + ?, bad_ends = bad_ends + ?,"
                   " bad_ends_in_a_row = CASE WHEN ? THEN bad_ends_in_a_row + 1 ELSE 0 END,"
                   " retired = CASE WHEN ? AND bad_ends_in_a_row + 1 >= ? THEN 1 ELSE retired END"
                   " WHERE id = ?");
  update.bind(1, nowUnixS())
      .bind(2, std::int64_t{bad ? 0 : 1})
      .bind(3, std::int64_t{bad ? 1 : 0})
      .bind(4, std::int64_t{bad ? 1 : 0})
      .bind(5, std::int64_t{bad ? 1 : 0})
      .bind(6, std::int64_t{limits_.retire_after_bad_ends})
      .bind(7, id);
  if (update.step() != SQLITE_DONE) return Error{describeFailure(db_, update.code(), what)};
  if (sqlite3_changes(db_) == 0) return Error{"no entry " + std::to_string(id) + " in " + what};
  Statement record(db_,
                   "INSERT INTO reuses (entry_id, at_unix_s, ending, detail) VALUES (?, ?, ?, ?)");
  record.bind(1, id).bind(2, nowUnixS()).bind(3, std::string(toString(ending))).bind(4, detail);
  if (record.step() != SQLITE_DONE) return Error{describeFailure(db_, record.code(), what)};
  cache_stale_ = true;
  return transaction.commit(what);
}

world::Result<bool> PatchLibrary::remove(std::int64_t id) {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  const std::string what = "patch library " + path_;
  Statement erase(db_, "DELETE FROM entries WHERE id = ?");
  erase.bind(1, id);
  if (erase.step() != SQLITE_DONE) return Error{describeFailure(db_, erase.code(), what)};
  cache_stale_ = true;
  return sqlite3_changes(db_) > 0;
}

world::Result<std::string> PatchLibrary::exportJsonLines() {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  const auto entries = list();
  if (!entries) return Error{entries.error()};
  std::ostringstream out;
  for (const Entry& listed : entries.value()) {
    const auto entry = get(listed.id);
    if (!entry) return Error{entry.error()};
    out << toJson(entry.value()).dump() << '\n';
  }
  return out.str();
}

world::Result<int> PatchLibrary::importJsonLines(std::istream& in) {
  const std::lock_guard<std::recursive_mutex> lock(mutex_);
  std::vector<Entry> entries;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      entries.push_back(entryFromJson(nlohmann::json::parse(line)));
    } catch (const nlohmann::json::exception& error) {
      return Error{"line " + std::to_string(number) + ": not an entry: " + error.what()};
    }
  }
  const std::string what = "patch library " + path_;
  Transaction transaction(db_);
  if (auto begun = transaction.begin(what); !begun) return Error{begun.error()};
  for (const Entry& entry : entries) {
    if (auto id = insert(entry); !id) return Error{id.error()};
  }
  if (auto bounded = enforceLimits(); !bounded) return Error{bounded.error()};
  if (auto committed = transaction.commit(what); !committed) return Error{committed.error()};
  return static_cast<int>(entries.size());
}

}  // namespace p2p::library
