#include "prompts_to_pavement/bt/btlog.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <sstream>

#include <tinyxml2.h>

#include "prompts_to_pavement/bt/tree.hpp"

namespace p2p::bt {
namespace {

constexpr std::uint64_t kTimeMask = (std::uint64_t{1} << 48) - 1;  // the 6 bytes of a time
// The ofstream's buffer reaches the disk at least once per second of tree time.
constexpr Duration kFlushInterval = std::chrono::seconds(1);

void appendLittleEndian(std::string& out, std::uint64_t value, std::size_t bytes) {
  for (std::size_t index = 0; index < bytes; ++index) {
    out.push_back(static_cast<char>((value >> (8 * index)) & 0xFF));
  }
}

std::uint64_t readLittleEndian(std::string_view bytes, std::size_t offset, std::size_t count) {
  std::uint64_t value = 0;
  for (std::size_t index = 0; index < count; ++index) {
    value |= std::uint64_t{static_cast<unsigned char>(bytes[offset + index])} << (8 * index);
  }
  return value;
}

/// The nodes of the XML's <BehaviorTree> instances with their paths, in uid order.
Expected<std::vector<BtlogNode>> nodesOf(const tinyxml2::XMLElement& root,
                                         std::string& main_tree_id) {
  std::vector<BtlogNode> nodes;
  std::string problem;
  const std::function<void(const tinyxml2::XMLElement&, const std::string&)> visit =
      [&](const tinyxml2::XMLElement& element, const std::string& parent_path) {
        const char* name = element.Attribute("name");
        BtlogNode node;
        node.tag = element.Name();
        node.name = name != nullptr ? name : node.tag;
        node.path = parent_path + "/" + node.name;
        unsigned uid = 0;
        if (element.QueryUnsignedAttribute("_uid", &uid) != tinyxml2::XML_SUCCESS || uid == 0 ||
            uid > 0xFFFF) {
          if (problem.empty()) problem = "the node '" + node.path + "' has no valid _uid";
          return;
        }
        node.uid = static_cast<std::uint16_t>(uid);
        nodes.push_back(node);
        for (const tinyxml2::XMLElement* child = element.FirstChildElement(); child != nullptr;
             child = child->NextSiblingElement()) {
          visit(*child, node.path);
        }
      };
  for (const tinyxml2::XMLElement* tree = root.FirstChildElement("BehaviorTree"); tree != nullptr;
       tree = tree->NextSiblingElement("BehaviorTree")) {
    const char* id = tree->Attribute("ID");
    const char* full_path = tree->Attribute("_fullpath");
    if (main_tree_id.empty() && id != nullptr) main_tree_id = id;
    // The main tree's nodes start from its ID, a SubTree's from the SubTree node's path.
    const std::string base = full_path != nullptr && *full_path != '\0' ? full_path
                             : id != nullptr                            ? id
                                                                        : "";
    if (const tinyxml2::XMLElement* first = tree->FirstChildElement()) visit(*first, base);
  }
  if (!problem.empty()) return Expected<std::vector<BtlogNode>>::failure(problem);
  if (nodes.empty()) {
    return Expected<std::vector<BtlogNode>>::failure("the tree XML has no <BehaviorTree> nodes");
  }
  std::sort(nodes.begin(), nodes.end(),
            [](const BtlogNode& a, const BtlogNode& b) { return a.uid < b.uid; });
  for (std::size_t index = 1; index < nodes.size(); ++index) {
    if (nodes[index].uid == nodes[index - 1].uid) {
      return Expected<std::vector<BtlogNode>>::failure(
          "the uid " + std::to_string(nodes[index].uid) + " is given to two nodes");
    }
  }
  return nodes;
}

}  // namespace

Expected<std::shared_ptr<BtlogWriter>> BtlogWriter::open(const std::filesystem::path& path,
                                                         const Tree& tree) {
  using Failure = Expected<std::shared_ptr<BtlogWriter>>;
  auto numbered = NumberedTree::number(tree);
  if (!numbered) return Failure::failure(path.string() + ": " + numbered.error());
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return Failure::failure("cannot open '" + path.string() + "' for writing");
  const std::string& xml = numbered->xml();
  std::string header(btlog::kMagic);
  header.push_back(static_cast<char>(btlog::kProtocol));
  appendLittleEndian(header, xml.size(), 4);
  header += xml;
  const auto wall_now = std::chrono::duration_cast<std::chrono::microseconds>(
      std::chrono::system_clock::now().time_since_epoch());
  appendLittleEndian(header, static_cast<std::uint64_t>(wall_now.count()), 8);
  file.write(header.data(), static_cast<std::streamsize>(header.size()));
  file.flush();
  if (!file) return Failure::failure("cannot write '" + path.string() + "'");
  return std::shared_ptr<BtlogWriter>(
      new BtlogWriter(std::move(file), std::move(numbered).value(), tree.clock().now()));
}

BtlogWriter::BtlogWriter(std::ofstream file, NumberedTree numbered, Duration origin)
    : file_(std::move(file)),
      numbered_(std::move(numbered)),
      origin_(origin),
      flushed_at_(origin) {}

void BtlogWriter::onTransition(Duration timestamp, const TreeNode& node, NodeStatus /*previous*/,
                               NodeStatus current) {
  const std::uint16_t uid = numbered_.uid(node);
  if (uid == 0) return;  // not a node of the tree this file describes
  const auto since_start = std::chrono::duration_cast<std::chrono::microseconds>(
      std::max(timestamp - origin_, Duration::zero()));
  std::string record;
  appendLittleEndian(record, static_cast<std::uint64_t>(since_start.count()) & kTimeMask, 6);
  appendLittleEndian(record, uid, 2);
  appendLittleEndian(record, static_cast<std::uint8_t>(current), 1);
  file_.write(record.data(), static_cast<std::streamsize>(record.size()));
  if (timestamp - flushed_at_ >= kFlushInterval) {
    file_.flush();
    flushed_at_ = timestamp;
  }
}

void BtlogWriter::flush() {
  file_.flush();
}

BtlogSeries::BtlogSeries(Tree& tree, std::filesystem::path folder)
    : tree_(tree), folder_(std::move(folder)) {}

BtlogSeries::~BtlogSeries() {
  closeCurrent();
}

void BtlogSeries::closeCurrent() {
  if (!current_) return;
  tree_.removeLogger(current_.get());
  current_->flush();
  current_.reset();
}

std::string TreeVersion::name() const {
  return "tree_" + std::to_string(number) + "_" + kind;
}

const TreeVersion& TreeVersions::next(std::string_view kind) {
  current_ = {current_.number + 1, std::string(kind)};
  return current_;
}

Expected<std::filesystem::path> BtlogSeries::startVersion(const TreeVersion& version) {
  closeCurrent();
  const std::filesystem::path path = folder_ / (version.name() + ".btlog");
  auto writer = BtlogWriter::open(path, tree_);
  if (!writer) return Expected<std::filesystem::path>::failure(writer.error());
  current_ = std::move(writer).value();
  tree_.addLogger(current_);
  files_.push_back(path);
  return path;
}

const BtlogNode* Btlog::node(std::uint16_t uid) const {
  const auto found = std::lower_bound(
      nodes.begin(), nodes.end(), uid,
      [](const BtlogNode& node, std::uint16_t wanted) { return node.uid < wanted; });
  return found != nodes.end() && found->uid == uid ? &*found : nullptr;
}

std::vector<const BtlogNode*> Btlog::find(std::string_view uid_path_or_name) const {
  std::vector<const BtlogNode*> found;
  const bool digits =
      !uid_path_or_name.empty() && std::all_of(uid_path_or_name.begin(), uid_path_or_name.end(),
                                               [](char c) { return c >= '0' && c <= '9'; });
  if (digits && uid_path_or_name.size() <= 5) {
    const unsigned long uid = std::stoul(std::string(uid_path_or_name));
    if (uid <= 0xFFFF) {
      if (const BtlogNode* by_uid = node(static_cast<std::uint16_t>(uid))) found.push_back(by_uid);
    }
  }
  for (const BtlogNode& candidate : nodes) {
    if (candidate.path == uid_path_or_name) found.push_back(&candidate);
  }
  if (!found.empty()) return found;
  for (const BtlogNode& candidate : nodes) {
    if (candidate.name == uid_path_or_name) found.push_back(&candidate);
  }
  return found;
}

Expected<Btlog> parseBtlog(std::string_view bytes) {
  using Failure = Expected<Btlog>;
  const std::size_t magic_size = btlog::kMagic.size();
  if (bytes.substr(0, magic_size) != btlog::kMagic) {
    return Failure::failure("not a BehaviorTree.CPP FileLogger2 log: it does not start with \"" +
                            std::string(btlog::kMagic) + "\"");
  }
  Btlog log;
  std::size_t offset = magic_size;
  if (bytes.size() < offset + 1 + 4) {
    return Failure::failure("truncated: the file ends inside its header (" +
                            std::to_string(bytes.size()) + " bytes)");
  }
  log.protocol = static_cast<std::uint8_t>(bytes[offset]);
  if (log.protocol != btlog::kProtocol) {
    return Failure::failure("protocol " + std::to_string(log.protocol) +
                            " is not known; this reader reads protocol " +
                            std::to_string(btlog::kProtocol));
  }
  offset += 1;
  const auto xml_size = static_cast<std::int32_t>(readLittleEndian(bytes, offset, 4));
  offset += 4;
  if (xml_size <= 0 || bytes.size() - offset < static_cast<std::size_t>(xml_size) + 8) {
    return Failure::failure("truncated: the header announces " + std::to_string(xml_size) +
                            " bytes of tree XML and a start time, the file has " +
                            std::to_string(bytes.size() - offset) + " bytes after the size");
  }
  log.tree_xml = std::string(bytes.substr(offset, static_cast<std::size_t>(xml_size)));
  offset += static_cast<std::size_t>(xml_size);
  log.start_time_us = static_cast<std::int64_t>(readLittleEndian(bytes, offset, 8));
  offset += 8;
  const std::size_t trailing = (bytes.size() - offset) % btlog::kTransitionBytes;
  if (trailing != 0) {
    return Failure::failure("truncated: " + std::to_string(trailing) +
                            " bytes after the last whole transition (each has " +
                            std::to_string(btlog::kTransitionBytes) + ")");
  }

  tinyxml2::XMLDocument document;
  if (document.Parse(log.tree_xml.data(), log.tree_xml.size()) != tinyxml2::XML_SUCCESS ||
      document.RootElement() == nullptr) {
    return Failure::failure(std::string("the tree XML does not parse: ") + document.ErrorStr());
  }
  auto nodes = nodesOf(*document.RootElement(), log.main_tree_id);
  if (!nodes) return Failure::failure("the tree XML: " + nodes.error());
  log.nodes = std::move(nodes).value();

  for (std::size_t index = 0; offset < bytes.size(); ++index, offset += btlog::kTransitionBytes) {
    BtlogTransition transition;
    transition.time_us = readLittleEndian(bytes, offset, 6);
    transition.uid = static_cast<std::uint16_t>(readLittleEndian(bytes, offset + 6, 2));
    const auto status = static_cast<std::uint8_t>(bytes[offset + 8]);
    if (status > static_cast<std::uint8_t>(NodeStatus::SKIPPED)) {
      return Failure::failure("transition " + std::to_string(index + 1) + " has status " +
                              std::to_string(status) + ", which is none of IDLE..SKIPPED (0..4)");
    }
    if (log.node(transition.uid) == nullptr) {
      return Failure::failure("transition " + std::to_string(index + 1) + " names uid " +
                              std::to_string(transition.uid) + ", which the tree does not have");
    }
    transition.status = static_cast<NodeStatus>(status);
    log.transitions.push_back(transition);
  }
  return log;
}

Expected<Btlog> readBtlog(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return Expected<Btlog>::failure("cannot open '" + path.string() + "'");
  std::ostringstream bytes;
  bytes << file.rdbuf();
  auto log = parseBtlog(bytes.str());
  if (!log) return Expected<Btlog>::failure(path.string() + ": " + log.error());
  return log;
}

namespace {

std::string formatSeconds(std::uint64_t time_us) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.6f s", static_cast<double>(time_us) / 1e6);
  return text;
}

std::string formatWallClock(std::int64_t time_us) {
  const std::time_t seconds = static_cast<std::time_t>(time_us / 1000000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[48];
  const std::size_t length = std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%S", &utc);
  std::snprintf(text + length, sizeof(text) - length, ".%06lldZ",
                static_cast<long long>(time_us % 1000000));
  return text;
}

std::string describe(const BtlogNode& node) {
  return "uid " + std::to_string(node.uid) + " " + node.tag + " " + node.path;
}

}  // namespace

std::string btlogSummary(const Btlog& log) {
  std::ostringstream out;
  out << "format: BehaviorTree.CPP FileLogger2, protocol " << int(log.protocol) << '\n'
      << "started: " << formatWallClock(log.start_time_us) << " (wall clock)\n"
      << "tree: " << log.main_tree_id << ", " << log.nodes.size() << " nodes\n";
  std::vector<std::size_t> per_node(log.nodes.size(), 0);
  std::size_t per_status[5] = {0, 0, 0, 0, 0};
  for (const BtlogTransition& transition : log.transitions) {
    ++per_status[static_cast<std::size_t>(transition.status)];
    ++per_node[static_cast<std::size_t>(log.node(transition.uid) - log.nodes.data())];
  }
  out << "transitions: " << log.transitions.size();
  if (!log.transitions.empty()) {
    out << " from " << formatSeconds(log.transitions.front().time_us) << " to "
        << formatSeconds(log.transitions.back().time_us);
  }
  std::string counts;
  for (NodeStatus status : {NodeStatus::IDLE, NodeStatus::RUNNING, NodeStatus::SUCCESS,
                            NodeStatus::FAILURE, NodeStatus::SKIPPED}) {
    const std::size_t count = per_status[static_cast<std::size_t>(status)];
    if (count == 0) continue;
    counts +=
        (counts.empty() ? "" : ", ") + std::string(toString(status)) + " " + std::to_string(count);
  }
  if (!counts.empty()) out << " (" << counts << ")";
  out << '\n';
  const BtlogNode& root = log.nodes.front();
  const auto last_of_root = std::find_if(
      log.transitions.rbegin(), log.transitions.rend(),
      [&root](const BtlogTransition& transition) { return transition.uid == root.uid; });
  out << "root: " << describe(root);
  if (last_of_root != log.transitions.rend()) {
    out << ", last " << toString(last_of_root->status) << " at "
        << formatSeconds(last_of_root->time_us);
  }
  out << "\n\n  uid  transitions  node\n";
  for (std::size_t index = 0; index < log.nodes.size(); ++index) {
    char row[32];
    std::snprintf(row, sizeof(row), "%5u  %11zu  ", static_cast<unsigned>(log.nodes[index].uid),
                  per_node[index]);
    out << row << log.nodes[index].tag << " " << log.nodes[index].path << '\n';
  }
  return out.str();
}

Expected<std::string> btlogNodeHistory(const Btlog& log, std::string_view node) {
  const std::vector<const BtlogNode*> found = log.find(node);
  if (found.size() != 1) {
    std::string message = "'" + std::string(node) + "' names " +
                          (found.empty() ? "no node" : std::to_string(found.size()) + " nodes") +
                          "; give a uid or a path";
    for (const BtlogNode* candidate : found) message += "\n  " + describe(*candidate);
    return Expected<std::string>::failure(message);
  }
  const BtlogNode& wanted = *found.front();
  std::ostringstream out;
  std::size_t count = 0;
  NodeStatus previous = NodeStatus::IDLE;
  std::ostringstream lines;
  for (const BtlogTransition& transition : log.transitions) {
    if (transition.uid != wanted.uid) continue;
    char time[32];
    std::snprintf(time, sizeof(time), "[%12.6f s] ", static_cast<double>(transition.time_us) / 1e6);
    lines << time << toString(previous) << " -> " << toString(transition.status) << '\n';
    previous = transition.status;
    ++count;
  }
  out << describe(wanted) << ": " << count << " transitions\n" << lines.str();
  return out.str();
}

}  // namespace p2p::bt
