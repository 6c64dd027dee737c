#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/bt/result.hpp"
#include "prompts_to_pavement/monitor/groot_protocol.hpp"

namespace p2p::monitor {

/// A client of a Groot2 monitor (GrootServer, or BT.CPP's Groot2Publisher): what Groot2
/// asks, for tests and probes. Each call waits at most `timeout` for its answer.
class GrootClient {
 public:
  using Parts = std::vector<std::string>;

  GrootClient(const std::string& host, int request_port, int publisher_port,
              std::chrono::milliseconds timeout);
  ~GrootClient();

  /// Sends `request` as it is and returns the reply's parts (an error reply too); fails
  /// only when no reply came in time.
  bt::Expected<Parts> exchange(const Parts& request);

  /// A reply whose header matches its request, split into header and body.
  struct Reply {
    groot::ReplyHeader header;
    Parts body;
  };
  /// Sends a request of `type` with a fresh id and `body`; fails on an error reply (with
  /// its message), a reply header that does not answer the request, or no reply.
  bt::Expected<Reply> request(groot::RequestType type, const Parts& body = {});
  bt::Expected<std::string> fullTree(groot::TreeId* tree_id = nullptr);
  bt::Expected<std::vector<groot::StatusEntry>> status(groot::TreeId* tree_id = nullptr);
  /// The blackboards of the instances `names` names ("MainTree;MainTree/Root/Slot").
  bt::Expected<nlohmann::json> blackboards(const std::string& names);

  /// The next message of the publisher (a status publication: header, status part).
  bt::Expected<Reply> nextPublication();

 private:
  struct Sockets;
  std::string host_;
  int request_port_;
  std::chrono::milliseconds timeout_;
  std::unique_ptr<Sockets> sockets_;
  std::uint32_t next_request_id_ = 1;
};

}  // namespace p2p::monitor
