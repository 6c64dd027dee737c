#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include "prompts_to_pavement/bt/result.hpp"
#include "prompts_to_pavement/monitor/groot_protocol.hpp"

namespace p2p::bt {
class Tree;
}

namespace p2p::monitor {

struct GrootServerSettings {
  /// The address the sockets bind, as ZMQ writes it ("*": every interface).
  std::string interface = "*";
  /// 0 binds a free port (see GrootServer::requestPort, publisherPort).
  int request_port = 1667;    ///< REP: full tree, status, blackboard
  int publisher_port = 1668;  ///< PUB: the status, whenever it changed
  /// The status is published at most this often (wall time).
  std::chrono::milliseconds publish_period{100};
};

/// A Groot2 monitor of a running tree: BehaviorTree.CPP's Groot2Publisher protocol
/// (groot_protocol.hpp) on two ZMQ sockets, served from a thread of its own.
///  - full_tree ('T'): the tree's XML with uids (bt::NumberedTree::xml);
///  - status ('S'): 3 bytes per node, uid and status code (groot::statusCode), in the
///    order of the instances' nodes, as Groot2Publisher lists them;
///  - blackboard ('B', second part "name;name"): MessagePack of {name: {key: value}} for
///    the named instances (the main tree by its ID, a SubTree by its `_fullpath`); names
///    that are no instance are left out, as Groot2Publisher does;
///  - hooks, breakpoints and recording: an error reply that says they are not supported;
///    a malformed request (a header that is not 6 bytes, another protocol, a blackboard
///    request without its names, an unknown type): an error reply that says what is wrong.
/// Every reply carries the id of the tree it describes; `treeChanged` serves a new id.
/// The publisher sends [reply header (type 'S', a running count as request id), status]
/// whenever a status changed, at most once per `publish_period` (Groot2Publisher's
/// publisher carries only breakpoint notifications; this one is ours, and a client that
/// polls 'S' does not need it).
class GrootServer {
 public:
  /// Binds both ports and starts serving `tree`. `tree_mutex` is the lock its owner holds
  /// while it ticks, swaps or writes the blackboards: the server takes it to read the
  /// blackboards. Call from the thread that ticks the tree (or before ticking starts).
  static bt::Expected<std::unique_ptr<GrootServer>> start(bt::Tree& tree, std::mutex& tree_mutex,
                                                          const GrootServerSettings& settings);
  /// Stops serving and detaches from the tree: destroy it as `start` is called.
  ~GrootServer();
  GrootServer(const GrootServer&) = delete;
  GrootServer& operator=(const GrootServer&) = delete;

  /// Serves the tree as it is now under a new tree id: call right after each swap, with
  /// `tree_mutex` held (the nodes are numbered afresh; changes until then are not shown).
  bt::Expected<void> treeChanged();
  /// The id of the tree served now.
  groot::TreeId treeId() const;
  /// The ports bound (the settings' ports, or the free ones found for 0).
  int requestPort() const;
  int publisherPort() const;

  struct State;

 private:
  GrootServer() = default;
  std::unique_ptr<State> state_;
};

}  // namespace p2p::monitor
