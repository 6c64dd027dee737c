#include "prompts_to_pavement/monitor/groot_client.hpp"

#include <zmq.hpp>
#include <zmq_addon.hpp>

namespace p2p::monitor {
namespace {

bt::Expected<GrootClient::Parts> receive(zmq::socket_t& socket, std::chrono::milliseconds timeout,
                                         const char* what) {
  zmq::pollitem_t items[] = {{socket.handle(), 0, ZMQ_POLLIN, 0}};
  zmq::poll(items, 1, timeout);
  zmq::multipart_t message;
  if ((items[0].revents & ZMQ_POLLIN) == 0 ||
      !message.recv(socket, static_cast<int>(zmq::recv_flags::dontwait))) {
    return bt::Expected<GrootClient::Parts>::failure(std::string("no ") + what + " within " +
                                                     std::to_string(timeout.count()) + " ms");
  }
  GrootClient::Parts parts;
  for (const zmq::message_t& part : message) parts.push_back(part.to_string());
  return parts;
}

}  // namespace

struct GrootClient::Sockets {
  zmq::context_t context;
  zmq::socket_t requests{context, zmq::socket_type::req};
  zmq::socket_t publications{context, zmq::socket_type::sub};
};

GrootClient::GrootClient(const std::string& host, int request_port, int publisher_port,
                         std::chrono::milliseconds timeout)
    : host_(host),
      request_port_(request_port),
      timeout_(timeout),
      sockets_(std::make_unique<Sockets>()) {
  sockets_->requests.set(zmq::sockopt::linger, 0);
  sockets_->requests.connect("tcp://" + host_ + ":" + std::to_string(request_port_));
  sockets_->publications.set(zmq::sockopt::linger, 0);
  sockets_->publications.set(zmq::sockopt::subscribe, "");
  sockets_->publications.connect("tcp://" + host_ + ":" + std::to_string(publisher_port));
}

GrootClient::~GrootClient() = default;

bt::Expected<GrootClient::Parts> GrootClient::exchange(const Parts& request) {
  zmq::multipart_t message;
  for (const std::string& part : request) message.addstr(part);
  message.send(sockets_->requests);
  auto reply = receive(sockets_->requests, timeout_, "reply");
  if (!reply) {
    // A REQ socket that lost its reply cannot send again: start a new one.
    sockets_->requests = zmq::socket_t(sockets_->context, zmq::socket_type::req);
    sockets_->requests.set(zmq::sockopt::linger, 0);
    sockets_->requests.connect("tcp://" + host_ + ":" + std::to_string(request_port_));
  }
  return reply;
}

bt::Expected<GrootClient::Reply> GrootClient::request(groot::RequestType type, const Parts& body) {
  using Failure = bt::Expected<Reply>;
  groot::RequestHeader header;
  header.type = static_cast<std::uint8_t>(type);
  header.request_id = next_request_id_++;
  Parts request = {groot::encode(header)};
  request.insert(request.end(), body.begin(), body.end());
  auto parts = exchange(request);
  if (!parts) return Failure::failure(parts.error());
  if (parts->size() == 2 && parts->front() == groot::kErrorPart) {
    return Failure::failure("error reply: " + parts->back());
  }
  auto reply_header = groot::decodeReplyHeader(parts->empty() ? "" : parts->front());
  if (!reply_header) return Failure::failure(reply_header.error());
  if (reply_header->request.type != header.type ||
      reply_header->request.request_id != header.request_id ||
      reply_header->request.protocol != groot::kProtocol) {
    return Failure::failure("the reply header does not answer the request");
  }
  return Reply{reply_header.value(), Parts(parts->begin() + 1, parts->end())};
}

bt::Expected<std::string> GrootClient::fullTree(groot::TreeId* tree_id) {
  auto reply = request(groot::RequestType::full_tree);
  if (!reply) return bt::Expected<std::string>::failure(reply.error());
  if (reply->body.size() != 1) {
    return bt::Expected<std::string>::failure("a full_tree reply has one body part");
  }
  if (tree_id != nullptr) *tree_id = reply->header.tree_id;
  return reply->body.front();
}

bt::Expected<std::vector<groot::StatusEntry>> GrootClient::status(groot::TreeId* tree_id) {
  using Failure = bt::Expected<std::vector<groot::StatusEntry>>;
  auto reply = request(groot::RequestType::status);
  if (!reply) return Failure::failure(reply.error());
  if (reply->body.size() != 1) return Failure::failure("a status reply has one body part");
  if (tree_id != nullptr) *tree_id = reply->header.tree_id;
  return groot::decodeStatus(reply->body.front());
}

bt::Expected<nlohmann::json> GrootClient::blackboards(const std::string& names) {
  using Failure = bt::Expected<nlohmann::json>;
  auto reply = request(groot::RequestType::blackboard, {names});
  if (!reply) return Failure::failure(reply.error());
  if (reply->body.size() != 1) return Failure::failure("a blackboard reply has one body part");
  const nlohmann::json dump = nlohmann::json::from_msgpack(reply->body.front(), true, false);
  if (dump.is_discarded()) return Failure::failure("the blackboard reply is not MessagePack");
  return dump;
}

bt::Expected<GrootClient::Reply> GrootClient::nextPublication() {
  using Failure = bt::Expected<Reply>;
  auto parts = receive(sockets_->publications, timeout_, "publication");
  if (!parts) return Failure::failure(parts.error());
  if (parts->size() != 2) return Failure::failure("a publication has 2 parts");
  auto header = groot::decodeReplyHeader(parts->front());
  if (!header) return Failure::failure(header.error());
  return Reply{header.value(), {parts->back()}};
}

}  // namespace p2p::monitor
