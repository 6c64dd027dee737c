#include "prompts_to_pavement/monitor/groot_server.hpp"

#include <atomic>
#include <optional>
#include <thread>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>
#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "prompts_to_pavement/bt/logger.hpp"
#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/bt/numbered_tree.hpp"
#include "prompts_to_pavement/bt/tree.hpp"

namespace p2p::monitor {
namespace {

using Parts = std::vector<std::string>;

/// The tree as served: its numbering, id, XML and the status part, kept current by the
/// tree's transitions. Shared by the server thread and the logger the tree calls.
struct Snapshot {
  std::mutex mutex;
  std::optional<bt::NumberedTree> numbered;
  groot::TreeId id{};
  std::string status;  ///< the status part: uid (2 bytes) and code, per node
  std::unordered_map<std::uint16_t, std::size_t> code_offsets;
  bool changed = false;  ///< since the last publication
};

class StatusLogger : public bt::TransitionLogger {
 public:
  explicit StatusLogger(std::shared_ptr<Snapshot> snapshot) : snapshot_(std::move(snapshot)) {}
  void onTransition(bt::Duration /*timestamp*/, const bt::TreeNode& node, bt::NodeStatus previous,
                    bt::NodeStatus current) override {
    std::lock_guard<std::mutex> lock(snapshot_->mutex);
    if (!snapshot_->numbered) return;
    const auto offset = snapshot_->code_offsets.find(snapshot_->numbered->uid(node));
    if (offset == snapshot_->code_offsets.end()) return;  // a node of an older version
    snapshot_->status[offset->second] = static_cast<char>(groot::statusCode(previous, current));
    snapshot_->changed = true;
  }

 private:
  std::shared_ptr<Snapshot> snapshot_;
};

/// A blackboard value as JSON: numbers, booleans and strings as they are, anything else as
/// its text (BT.CPP's JsonExporter writes types it has no converter for as null).
nlohmann::json jsonOf(const bt::Blackboard::Entry& entry) {
  const std::any& value = entry.value;
  if (!value.has_value()) return nullptr;
  if (const auto* flag = std::any_cast<bool>(&value)) return *flag;
  if (const auto* number = std::any_cast<int>(&value)) return *number;
  if (const auto* number = std::any_cast<long>(&value)) return *number;
  if (const auto* number = std::any_cast<long long>(&value)) return *number;
  if (const auto* number = std::any_cast<unsigned>(&value)) return *number;
  if (const auto* number = std::any_cast<unsigned long>(&value)) return *number;
  if (const auto* number = std::any_cast<double>(&value)) return *number;
  if (const auto* number = std::any_cast<float>(&value)) return *number;
  if (const auto* text = std::any_cast<std::string>(&value)) return *text;
  return entry.toString();
}

Parts errorReply(std::string message) {
  return {std::string(groot::kErrorPart), std::move(message)};
}

std::string endpoint(const std::string& interface, int port) {
  return "tcp://" + interface + ":" + (port == 0 ? std::string("*") : std::to_string(port));
}

/// The port of a bound socket ("tcp://0.0.0.0:40123").
int boundPort(const zmq::socket_t& socket) {
  const std::string bound = socket.get(zmq::sockopt::last_endpoint);
  return std::stoi(bound.substr(bound.rfind(':') + 1));
}

}  // namespace

struct GrootServer::State {
  State(bt::Tree& served, std::mutex& served_mutex, const GrootServerSettings& config)
      : tree(served),
        tree_mutex(served_mutex),
        settings(config),
        snapshot(std::make_shared<Snapshot>()),
        logger(std::make_shared<StatusLogger>(snapshot)),
        replies(context, zmq::socket_type::rep),
        publisher(context, zmq::socket_type::pub) {
    for (zmq::socket_t* socket : {&replies, &publisher}) {
      socket->set(zmq::sockopt::linger, 0);
      socket->set(zmq::sockopt::sndtimeo, 1000);
    }
  }

  bt::Expected<void> number() {
    auto numbered = bt::NumberedTree::number(tree);
    if (!numbered) return bt::Expected<void>::failure(numbered.error());
    std::unordered_map<std::uint16_t, bt::NodeStatus> statuses;
    tree.forEachNode(
        [&](const bt::TreeNode& node) { statuses[numbered->uid(node)] = node.status(); });
    std::lock_guard<std::mutex> lock(snapshot->mutex);
    snapshot->status.clear();
    snapshot->code_offsets.clear();
    for (const bt::NumberedTree::Instance& instance : numbered->instances()) {
      for (const std::uint16_t uid : instance.uids) {
        snapshot->status.push_back(static_cast<char>(uid & 0xFF));
        snapshot->status.push_back(static_cast<char>(uid >> 8));
        snapshot->code_offsets[uid] = snapshot->status.size();
        // A node that is IDLE when numbered (a swap halts them all) shows as never run.
        snapshot->status.push_back(static_cast<char>(statuses[uid]));
      }
    }
    snapshot->numbered = std::move(numbered).value();
    snapshot->id = groot::randomTreeId();
    snapshot->changed = true;
    return {};
  }

  Parts blackboards(const std::string& names) {
    std::vector<bt::NumberedTree::Instance> instances;
    {
      std::lock_guard<std::mutex> lock(snapshot->mutex);
      instances = snapshot->numbered->instances();
    }
    nlohmann::json dump = nlohmann::json::object();
    std::lock_guard<std::mutex> lock(tree_mutex);
    for (std::size_t start = 0; start <= names.size();) {
      const std::size_t end = std::min(names.find(';', start), names.size());
      const std::string name = names.substr(start, end - start);
      start = end + 1;
      for (const bt::NumberedTree::Instance& instance : instances) {
        if (name.empty() || bt::NumberedTree::blackboardName(instance) != name) continue;
        nlohmann::json entries = nlohmann::json::object();
        for (const std::string& key : instance.blackboard->keys()) {
          if (const auto entry = instance.blackboard->getEntry(key)) entries[key] = jsonOf(*entry);
        }
        dump[name] = std::move(entries);
      }
    }
    const std::vector<std::uint8_t> packed = nlohmann::json::to_msgpack(dump);
    return {std::string(packed.begin(), packed.end())};
  }

  /// The reply to one request.
  Parts answer(const Parts& request) {
    auto header = groot::decodeRequestHeader(request.empty() ? std::string() : request.front());
    if (!header) return errorReply(header.error());
    if (header->protocol != groot::kProtocol) {
      return errorReply("protocol " + std::to_string(header->protocol) +
                        " is not supported; this server speaks Groot2 protocol " +
                        std::to_string(groot::kProtocol));
    }
    const auto name = groot::requestName(header->type);
    if (!name) {
      return errorReply("request type " + std::to_string(header->type) +
                        " is not a Groot2 request");
    }
    groot::ReplyHeader reply_header;
    reply_header.request = header.value();
    Parts body;
    switch (static_cast<groot::RequestType>(header->type)) {
      case groot::RequestType::full_tree: {
        std::lock_guard<std::mutex> lock(snapshot->mutex);
        body = {snapshot->numbered->xml()};
        break;
      }
      case groot::RequestType::status: {
        std::lock_guard<std::mutex> lock(snapshot->mutex);
        body = {snapshot->status};
        break;
      }
      case groot::RequestType::blackboard:
        if (request.size() != 2) {
          return errorReply(
              "a blackboard request has 2 parts, the header and the names "
              "separated by ';'; this one has " +
              std::to_string(request.size()));
        }
        body = blackboards(request[1]);
        break;
      case groot::RequestType::toggle_recording:
      case groot::RequestType::get_transitions:
        return errorReply(std::string(*name) +
                          " is not supported: this server does not record transitions (the "
                          ".btlog files of bt_navigator's ~btlog_dir do)");
      default:
        return errorReply(std::string(*name) +
                          " is not supported: this server monitors the tree (full tree, "
                          "status, blackboard) and has no hooks or breakpoints");
    }
    {
      std::lock_guard<std::mutex> lock(snapshot->mutex);
      reply_header.tree_id = snapshot->id;
    }
    Parts reply = {groot::encode(reply_header)};
    reply.insert(reply.end(), body.begin(), body.end());
    return reply;
  }

  void publishIfChanged() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_publication < settings.publish_period) return;
    groot::ReplyHeader header;
    header.request.type = static_cast<std::uint8_t>(groot::RequestType::status);
    std::string status;
    {
      std::lock_guard<std::mutex> lock(snapshot->mutex);
      if (!snapshot->changed) return;
      snapshot->changed = false;
      header.tree_id = snapshot->id;
      status = snapshot->status;
    }
    header.request.request_id = ++publications;
    zmq::multipart_t message;
    message.addstr(groot::encode(header));
    message.addstr(status);
    message.send(publisher, static_cast<int>(zmq::send_flags::dontwait));
    last_publication = now;
  }

  void serve() {
    zmq::pollitem_t items[] = {{replies.handle(), 0, ZMQ_POLLIN, 0}};
    while (running) {
      zmq::poll(items, 1, std::chrono::milliseconds(20));
      if ((items[0].revents & ZMQ_POLLIN) != 0) {
        zmq::multipart_t request;
        if (request.recv(replies, static_cast<int>(zmq::recv_flags::dontwait))) {
          Parts parts;
          for (const zmq::message_t& part : request) parts.push_back(part.to_string());
          zmq::multipart_t reply;
          for (const std::string& part : answer(parts)) reply.addstr(part);
          reply.send(replies);
        }
      }
      publishIfChanged();
    }
  }

  bt::Tree& tree;
  std::mutex& tree_mutex;
  GrootServerSettings settings;
  std::shared_ptr<Snapshot> snapshot;
  std::shared_ptr<StatusLogger> logger;
  zmq::context_t context;
  zmq::socket_t replies;
  zmq::socket_t publisher;
  int request_port = 0;
  int publisher_port = 0;
  std::atomic<bool> running{true};
  std::chrono::steady_clock::time_point last_publication{};
  std::uint32_t publications = 0;
  std::thread thread;
};

bt::Expected<std::unique_ptr<GrootServer>> GrootServer::start(bt::Tree& tree,
                                                              std::mutex& tree_mutex,
                                                              const GrootServerSettings& settings) {
  using Failure = bt::Expected<std::unique_ptr<GrootServer>>;
  std::unique_ptr<GrootServer> server(new GrootServer());
  server->state_ = std::make_unique<State>(tree, tree_mutex, settings);
  State& state = *server->state_;
  for (const auto& [socket, port, role] :
       {std::tuple{&state.replies, settings.request_port, "request"},
        std::tuple{&state.publisher, settings.publisher_port, "publisher"}}) {
    const std::string address = endpoint(settings.interface, port);
    try {
      socket->bind(address);
    } catch (const zmq::error_t& error) {
      return Failure::failure("cannot bind the Groot2 " + std::string(role) + " socket to " +
                              address + ": " + error.what());
    }
  }
  state.request_port = boundPort(state.replies);
  state.publisher_port = boundPort(state.publisher);
  if (auto numbered = state.number(); !numbered) return Failure::failure(numbered.error());
  tree.addLogger(state.logger);
  state.thread = std::thread([&state] { state.serve(); });
  return server;
}

GrootServer::~GrootServer() {
  if (!state_) return;
  state_->running = false;
  if (state_->thread.joinable()) state_->thread.join();
  state_->tree.removeLogger(state_->logger.get());
}

bt::Expected<void> GrootServer::treeChanged() {
  return state_->number();
}

groot::TreeId GrootServer::treeId() const {
  std::lock_guard<std::mutex> lock(state_->snapshot->mutex);
  return state_->snapshot->id;
}

int GrootServer::requestPort() const {
  return state_->request_port;
}

int GrootServer::publisherPort() const {
  return state_->publisher_port;
}

}  // namespace p2p::monitor
