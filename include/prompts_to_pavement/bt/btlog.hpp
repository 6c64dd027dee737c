#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "prompts_to_pavement/bt/logger.hpp"
#include "prompts_to_pavement/bt/numbered_tree.hpp"

namespace p2p::bt {

class Tree;

/// BehaviorTree.CPP's FileLogger2 format (the .btlog files Groot2 replays), all integers
/// little-endian:
///   "BTCPP4-FileLogger2", protocol (1 byte, 1), the tree XML's size (int32) and the XML
///   (NumberedTree::xml: nodes with their `_uid`), the start time (int64, microseconds
///   since the Unix epoch, wall clock), then 9 bytes per status change: the time since the
///   start (6 bytes, microseconds), the node's uid (2 bytes), its new status (1 byte:
///   IDLE 0, RUNNING 1, SUCCESS 2, FAILURE 3, SKIPPED 4).
namespace btlog {
inline constexpr std::string_view kMagic = "BTCPP4-FileLogger2";
inline constexpr std::uint8_t kProtocol = 1;
inline constexpr std::size_t kTransitionBytes = 9;
}  // namespace btlog

/// Writes one .btlog: the tree as numbered when opened, then every status change of its
/// nodes. Times are the tree clock's (sim time in the stacks) since the file was opened;
/// the header's start time is the wall clock at that moment. A swap renumbers the tree:
/// open a new file right after it (BtlogSeries does).
class BtlogWriter : public TransitionLogger {
 public:
  /// Creates (truncates) `path` and writes the header; does not attach to the tree.
  static Expected<std::shared_ptr<BtlogWriter>> open(const std::filesystem::path& path,
                                                     const Tree& tree);
  void onTransition(Duration timestamp, const TreeNode& node, NodeStatus previous,
                    NodeStatus current) override;
  void flush() override;

 private:
  BtlogWriter(std::ofstream file, NumberedTree numbered, Duration origin);
  std::ofstream file_;
  NumberedTree numbered_;
  Duration origin_;      ///< the tree clock when the file was opened
  Duration flushed_at_;  ///< the tree clock at the last flush
};

/// One version of a running tree: the n-th since it was loaded (1: as loaded; each swap and
/// each return to a slot's default makes the next) and the caller's word for it (baseline,
/// patch, default).
struct TreeVersion {
  int number = 0;
  std::string kind;
  /// "tree_<n>_<kind>": the name of its .btlog and how the stacks' status names it.
  std::string name() const;
};

/// Numbers the versions of one tree in order.
class TreeVersions {
 public:
  /// The next version, of `kind`; it is the current one from now on.
  const TreeVersion& next(std::string_view kind);
  /// Number 0 before the first.
  const TreeVersion& current() const { return current_; }

 private:
  TreeVersion current_;
};

/// The .btlog files of one tree, one per version, in a folder: tree_1_baseline.btlog, then
/// tree_2_patch.btlog at a swap, and so on (TreeVersion::name). Use from the thread that
/// ticks the tree; the tree must outlive the series.
class BtlogSeries {
 public:
  BtlogSeries(Tree& tree, std::filesystem::path folder);
  ~BtlogSeries();
  BtlogSeries(const BtlogSeries&) = delete;
  BtlogSeries& operator=(const BtlogSeries&) = delete;

  /// Closes the current file and starts "<version's name>.btlog" with the tree as it is
  /// now; returns its path, or why it cannot be written (nothing is logged until the next
  /// version then).
  Expected<std::filesystem::path> startVersion(const TreeVersion& version);
  /// The files started so far, in order.
  const std::vector<std::filesystem::path>& files() const { return files_; }

 private:
  void closeCurrent();
  Tree& tree_;
  std::filesystem::path folder_;
  std::shared_ptr<BtlogWriter> current_;
  std::vector<std::filesystem::path> files_;
};

/// One node of a .btlog's tree, from its XML.
struct BtlogNode {
  std::uint16_t uid = 0;
  std::string tag;  ///< the registration ID ("Sequence", "SubTree", "FollowPath")
  std::string name;
  std::string path;  ///< as TreeNode::path(): "NavigateToPose/PatchThenNavigate/AgentPatch"
};

/// One status change as the file holds it.
struct BtlogTransition {
  std::uint64_t time_us = 0;  ///< since the file's start
  std::uint16_t uid = 0;
  NodeStatus status = NodeStatus::IDLE;

  bool operator==(const BtlogTransition& other) const {
    return time_us == other.time_us && uid == other.uid && status == other.status;
  }
};

/// A whole .btlog, read back and checked.
struct Btlog {
  std::uint8_t protocol = 0;
  std::string tree_xml;
  std::int64_t start_time_us = 0;  ///< wall clock, since the Unix epoch
  std::string main_tree_id;        ///< the first <BehaviorTree>'s ID
  std::vector<BtlogNode> nodes;    ///< in uid order
  std::vector<BtlogTransition> transitions;

  /// The node with `uid`, or null.
  const BtlogNode* node(std::uint16_t uid) const;
  /// The nodes a user's word names: a uid ("7"), a path or a name (several may share it).
  std::vector<const BtlogNode*> find(std::string_view uid_path_or_name) const;
};

/// Parses the bytes of a .btlog. The error says what is wrong: not a FileLogger2 file,
/// another protocol, a truncated header or XML, a trailing partial transition, an XML
/// without uids, a transition naming a uid the tree lacks or an unknown status.
Expected<Btlog> parseBtlog(std::string_view bytes);
/// Reads and parses `path`; the error starts with the path.
Expected<Btlog> readBtlog(const std::filesystem::path& path);

/// What `p2p_btlog FILE` prints: the start time, the tree, its node count, the
/// transitions (count, span, per status), the root's last status and a table of the
/// nodes with their transition counts.
std::string btlogSummary(const Btlog& log);
/// What `p2p_btlog FILE --node NODE` prints: one line per status change of the node NODE
/// names (a uid, a path, or a name only one node has), "[  12.300000 s] IDLE -> RUNNING",
/// the previous status counted from IDLE. Fails, listing the candidates, when NODE names
/// no node or several.
Expected<std::string> btlogNodeHistory(const Btlog& log, std::string_view node);

}  // namespace p2p::bt
