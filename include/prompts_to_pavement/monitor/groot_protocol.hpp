#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "prompts_to_pavement/bt/result.hpp"
#include "prompts_to_pavement/bt/status.hpp"

/// The messages of Groot2's monitor protocol (protocol 2), as BehaviorTree.CPP's
/// Groot2Publisher exchanges them: ZMQ multipart request/reply, little-endian integers.
///   request: [header (6 bytes: protocol, type, request id uint32), body parts...]
///   reply:   [header (the request's 6 bytes, protocol set to 2, then the 16-byte id of the
///            tree served), body parts...], or ["error", message]
/// No ZMQ here: the encoding alone, shared by the server and the test clients.
namespace p2p::monitor::groot {

inline constexpr std::uint8_t kProtocol = 2;
inline constexpr std::size_t kRequestHeaderBytes = 6;
inline constexpr std::size_t kReplyHeaderBytes = kRequestHeaderBytes + 16;
/// The first part of an error reply; the second is the message.
inline constexpr std::string_view kErrorPart = "error";

/// Groot2's request types (BT.CPP's Monitor::RequestType).
enum class RequestType : std::uint8_t {
  full_tree = 'T',
  status = 'S',
  blackboard = 'B',
  hook_insert = 'I',
  hook_remove = 'R',
  breakpoint_reached = 'N',
  breakpoint_unlock = 'U',
  hooks_dump = 'D',
  remove_all_hooks = 'A',
  disable_all_hooks = 'X',
  toggle_recording = 'r',
  get_transitions = 't',
};

/// "full_tree", "status", ... as BT.CPP names them; nullopt for a byte that is no type.
std::optional<std::string_view> requestName(std::uint8_t type);

struct RequestHeader {
  std::uint8_t protocol = kProtocol;
  std::uint8_t type = 0;  ///< a RequestType, or whatever byte a client sent
  std::uint32_t request_id = 0;
};

using TreeId = std::array<std::uint8_t, 16>;

struct ReplyHeader {
  RequestHeader request;
  TreeId tree_id{};
};

std::string encode(const RequestHeader& header);
std::string encode(const ReplyHeader& header);
/// Fails unless `bytes` is exactly one request header.
bt::Expected<RequestHeader> decodeRequestHeader(std::string_view bytes);
/// Fails unless `bytes` is exactly one reply header.
bt::Expected<ReplyHeader> decodeReplyHeader(std::string_view bytes);

/// A random version-4 UUID, as Groot2Publisher names the tree it serves.
TreeId randomTreeId();

/// A node's code in the status part: its status, or 10 + the status it left for IDLE
/// (11 IDLE from RUNNING, 12 from SUCCESS, 13 from FAILURE), so that Groot2 can still
/// colour a node that has finished.
std::uint8_t statusCode(bt::NodeStatus previous, bt::NodeStatus current);

/// One entry of a status reply: 3 bytes, the uid (uint16) then the code.
struct StatusEntry {
  std::uint16_t uid = 0;
  std::uint8_t code = 0;
  bool operator==(const StatusEntry& other) const { return uid == other.uid && code == other.code; }
};
/// Fails when the part is not a whole number of entries.
bt::Expected<std::vector<StatusEntry>> decodeStatus(std::string_view bytes);

}  // namespace p2p::monitor::groot
