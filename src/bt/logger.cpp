#include "prompts_to_pavement/bt/logger.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>

#include "prompts_to_pavement/bt/convert.hpp"
#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {
namespace {

double toSeconds(Duration timestamp) {
  return std::chrono::duration<double>(timestamp).count();
}

TransitionRecord makeRecord(Duration timestamp, const TreeNode& node, NodeStatus previous,
                            NodeStatus current) {
  return TransitionRecord{toSeconds(timestamp), node.path(), previous, current};
}

std::string escapeJson(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::optional<NodeStatus> statusFromString(std::string_view text) {
  for (NodeStatus status : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                            NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
    if (toString(status) == text) return status;
  }
  return std::nullopt;
}

// Reads the flat objects that toJsonLine writes: string and number values only.
class FlatJsonReader {
 public:
  explicit FlatJsonReader(std::string_view text) : text_(text) {}

  bool read(std::vector<std::pair<std::string, std::string>>& fields) {
    skipSpace();
    if (!consume('{')) return false;
    skipSpace();
    if (consume('}')) return true;
    while (true) {
      std::string key;
      std::string value;
      skipSpace();
      if (!readString(key)) return false;
      skipSpace();
      if (!consume(':')) return false;
      skipSpace();
      if (pos_ < text_.size() && text_[pos_] == '"') {
        if (!readString(value)) return false;
      } else {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '}' &&
               text_[pos_] != ' ') {
          ++pos_;
        }
        value = std::string(text_.substr(start, pos_ - start));
      }
      fields.emplace_back(std::move(key), std::move(value));
      skipSpace();
      if (consume('}')) return true;
      if (!consume(',')) return false;
    }
  }

 private:
  void skipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t')) ++pos_;
  }
  bool consume(char c) {
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  bool readString(std::string& out) {
    if (!consume('"')) return false;
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (c == '"') return true;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (pos_ >= text_.size()) return false;
      const char escaped = text_[pos_++];
      switch (escaped) {
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case 'r':
          out += '\r';
          break;
        case 'u': {
          if (pos_ + 4 > text_.size()) return false;
          out += static_cast<char>(std::stoi(std::string(text_.substr(pos_, 4)), nullptr, 16));
          pos_ += 4;
          break;
        }
        default:
          out += escaped;
      }
    }
    return false;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string toJsonLine(const TransitionRecord& record) {
  return "{\"t\":" + detail::formatDouble(record.time_s) + ",\"node\":\"" +
         escapeJson(record.node_path) + "\",\"from\":\"" + std::string(toString(record.previous)) +
         "\",\"to\":\"" + std::string(toString(record.current)) + "\"}";
}

Expected<TransitionRecord> parseJsonLine(std::string_view line) {
  std::vector<std::pair<std::string, std::string>> fields;
  if (!FlatJsonReader(line).read(fields)) {
    return Expected<TransitionRecord>::failure("not a JSON object");
  }
  TransitionRecord record;
  bool has_time = false;
  bool has_node = false;
  std::optional<NodeStatus> from;
  std::optional<NodeStatus> to;
  for (const auto& [key, value] : fields) {
    if (key == "t") {
      auto seconds = detail::parseDouble(value);
      if (!seconds) return Expected<TransitionRecord>::failure("\"t\" is not a number");
      record.time_s = *seconds;
      has_time = true;
    } else if (key == "node") {
      record.node_path = value;
      has_node = true;
    } else if (key == "from") {
      from = statusFromString(value);
    } else if (key == "to") {
      to = statusFromString(value);
    }
  }
  if (!has_time || !has_node || !from || !to) {
    return Expected<TransitionRecord>::failure(
        "expected the fields \"t\", \"node\", \"from\" and \"to\" with valid statuses");
  }
  record.previous = *from;
  record.current = *to;
  return record;
}

std::string toText(const TransitionRecord& record) {
  char time[32];
  std::snprintf(time, sizeof(time), "[%.3f s] ", record.time_s);
  return time + record.node_path + ": " + std::string(toString(record.previous)) + " -> " +
         std::string(toString(record.current));
}

ConsoleLogger::ConsoleLogger() : out_(&std::cout) {}

void ConsoleLogger::onTransition(Duration timestamp, const TreeNode& node, NodeStatus previous,
                                 NodeStatus current) {
  *out_ << toText(makeRecord(timestamp, node, previous, current)) << '\n';
}

void ConsoleLogger::flush() {
  out_->flush();
}

void TransitionRecorder::onTransition(Duration timestamp, const TreeNode& node, NodeStatus previous,
                                      NodeStatus current) {
  records_.push_back(makeRecord(timestamp, node, previous, current));
}

Expected<std::shared_ptr<JsonLinesFileLogger>> JsonLinesFileLogger::open(const std::string& path) {
  std::ofstream file(path, std::ios::trunc);
  if (!file) {
    return Expected<std::shared_ptr<JsonLinesFileLogger>>::failure("cannot open '" + path +
                                                                   "' for writing");
  }
  return std::shared_ptr<JsonLinesFileLogger>(new JsonLinesFileLogger(std::move(file)));
}

void JsonLinesFileLogger::onTransition(Duration timestamp, const TreeNode& node,
                                       NodeStatus previous, NodeStatus current) {
  file_ << toJsonLine(makeRecord(timestamp, node, previous, current)) << '\n';
}

void JsonLinesFileLogger::flush() {
  file_.flush();
}

Expected<std::vector<TransitionRecord>> readTransitionLog(const std::string& path) {
  std::ifstream file(path);
  if (!file) {
    return Expected<std::vector<TransitionRecord>>::failure("cannot open '" + path + "'");
  }
  std::vector<TransitionRecord> records;
  std::string line;
  for (int number = 1; std::getline(file, line); ++number) {
    if (line.empty()) continue;
    auto record = parseJsonLine(line);
    if (!record) {
      return Expected<std::vector<TransitionRecord>>::failure(path + ":" + std::to_string(number) +
                                                              ": " + record.error());
    }
    records.push_back(std::move(record).value());
  }
  return records;
}

}  // namespace p2p::bt
