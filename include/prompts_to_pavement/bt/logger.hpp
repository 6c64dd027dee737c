#pragma once

#include <fstream>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "prompts_to_pavement/bt/clock.hpp"
#include "prompts_to_pavement/bt/result.hpp"
#include "prompts_to_pavement/bt/status.hpp"

namespace p2p::bt {

class TreeNode;

/// Observes status changes of a tree's nodes (attach with `Tree::addLogger`).
class TransitionLogger {
 public:
  virtual ~TransitionLogger() = default;
  /// `timestamp` is the tree clock's time of the change.
  virtual void onTransition(Duration timestamp, const TreeNode& node, NodeStatus previous,
                            NodeStatus current) = 0;
  virtual void flush() {}
};

/// One logged status change, as written to and read back from a log.
struct TransitionRecord {
  double time_s = 0.0;
  std::string node_path;
  NodeStatus previous = NodeStatus::IDLE;
  NodeStatus current = NodeStatus::IDLE;

  bool operator==(const TransitionRecord& other) const {
    return time_s == other.time_s && node_path == other.node_path && previous == other.previous &&
           current == other.current;
  }
};

/// `{"t":1.25,"node":"MainTree/Sequence/Wait","from":"IDLE","to":"RUNNING"}`
std::string toJsonLine(const TransitionRecord& record);
Expected<TransitionRecord> parseJsonLine(std::string_view line);
/// "[1.250 s] MainTree/Sequence/Wait: IDLE -> RUNNING"
std::string toText(const TransitionRecord& record);

/// Writes one human-readable line per transition.
class ConsoleLogger : public TransitionLogger {
 public:
  /// Writes to std::cout.
  ConsoleLogger();
  explicit ConsoleLogger(std::ostream& out) : out_(&out) {}
  void onTransition(Duration timestamp, const TreeNode& node, NodeStatus previous,
                    NodeStatus current) override;
  void flush() override;

 private:
  std::ostream* out_;
};

/// Keeps every transition in memory (tests, failure reports, the demo).
class TransitionRecorder : public TransitionLogger {
 public:
  void onTransition(Duration timestamp, const TreeNode& node, NodeStatus previous,
                    NodeStatus current) override;
  const std::vector<TransitionRecord>& records() const { return records_; }
  void clear() { records_.clear(); }

 private:
  std::vector<TransitionRecord> records_;
};

/// Writes JSON lines (see `toJsonLine`) to a file; `readTransitionLog` replays them.
class JsonLinesFileLogger : public TransitionLogger {
 public:
  /// Opens (truncates) `path`; fails when the file cannot be written.
  static Expected<std::shared_ptr<JsonLinesFileLogger>> open(const std::string& path);
  void onTransition(Duration timestamp, const TreeNode& node, NodeStatus previous,
                    NodeStatus current) override;
  void flush() override;

 private:
  explicit JsonLinesFileLogger(std::ofstream file) : file_(std::move(file)) {}
  std::ofstream file_;
};

/// Reads a JSON-lines log back; the error names the first bad line.
Expected<std::vector<TransitionRecord>> readTransitionLog(const std::string& path);
/// Feeds recorded transitions, in order, to a callback (replay into a UI or a check).
template <typename Callback>
void replayTransitions(const std::vector<TransitionRecord>& records, Callback&& callback) {
  for (const TransitionRecord& record : records) callback(record);
}

}  // namespace p2p::bt
