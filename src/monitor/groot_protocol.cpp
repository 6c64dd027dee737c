#include "prompts_to_pavement/monitor/groot_protocol.hpp"

#include <random>

namespace p2p::monitor::groot {
namespace {

void appendLittleEndian(std::string& out, std::uint32_t value, std::size_t bytes) {
  for (std::size_t index = 0; index < bytes; ++index) {
    out.push_back(static_cast<char>((value >> (8 * index)) & 0xFF));
  }
}

std::uint32_t readLittleEndian(std::string_view bytes, std::size_t offset, std::size_t count) {
  std::uint32_t value = 0;
  for (std::size_t index = 0; index < count; ++index) {
    value |= std::uint32_t{static_cast<unsigned char>(bytes[offset + index])} << (8 * index);
  }
  return value;
}

}  // namespace

std::optional<std::string_view> requestName(std::uint8_t type) {
  switch (static_cast<RequestType>(type)) {
    case RequestType::full_tree:
      return "full_tree";
    case RequestType::status:
      return "status";
    case RequestType::blackboard:
      return "blackboard";
    case RequestType::hook_insert:
      return "hook_insert";
    case RequestType::hook_remove:
      return "hook_remove";
    case RequestType::breakpoint_reached:
      return "breakpoint_reached";
    case RequestType::breakpoint_unlock:
      return "breakpoint_unlock";
    case RequestType::hooks_dump:
      return "hooks_dump";
    case RequestType::remove_all_hooks:
      return "hooks_remove_all";
    case RequestType::disable_all_hooks:
      return "disable_hooks";
    case RequestType::toggle_recording:
      return "toggle_recording";
    case RequestType::get_transitions:
      return "get_transitions";
  }
  return std::nullopt;
}

std::string encode(const RequestHeader& header) {
  std::string bytes;
  bytes.push_back(static_cast<char>(header.protocol));
  bytes.push_back(static_cast<char>(header.type));
  appendLittleEndian(bytes, header.request_id, 4);
  return bytes;
}

std::string encode(const ReplyHeader& header) {
  std::string bytes = encode(header.request);
  bytes.append(reinterpret_cast<const char*>(header.tree_id.data()), header.tree_id.size());
  return bytes;
}

bt::Expected<RequestHeader> decodeRequestHeader(std::string_view bytes) {
  if (bytes.size() != kRequestHeaderBytes) {
    return bt::Expected<RequestHeader>::failure(
        "wrong request header: expected " + std::to_string(kRequestHeaderBytes) +
        " bytes (protocol, type, request id), got " + std::to_string(bytes.size()));
  }
  RequestHeader header;
  header.protocol = static_cast<std::uint8_t>(bytes[0]);
  header.type = static_cast<std::uint8_t>(bytes[1]);
  header.request_id = readLittleEndian(bytes, 2, 4);
  return header;
}

bt::Expected<ReplyHeader> decodeReplyHeader(std::string_view bytes) {
  if (bytes.size() != kReplyHeaderBytes) {
    return bt::Expected<ReplyHeader>::failure("wrong reply header: expected " +
                                              std::to_string(kReplyHeaderBytes) + " bytes, got " +
                                              std::to_string(bytes.size()));
  }
  ReplyHeader header;
  header.request = decodeRequestHeader(bytes.substr(0, kRequestHeaderBytes)).value();
  for (std::size_t index = 0; index < header.tree_id.size(); ++index) {
    header.tree_id[index] = static_cast<std::uint8_t>(bytes[kRequestHeaderBytes + index]);
  }
  return header;
}

TreeId randomTreeId() {
  static thread_local std::mt19937 generator{std::random_device{}()};
  std::uniform_int_distribution<int> byte(0, 255);
  TreeId id;
  for (auto& value : id) value = static_cast<std::uint8_t>(byte(generator));
  id[6] = static_cast<std::uint8_t>((id[6] & 0x0F) | 0x40);  // version 4
  id[8] = static_cast<std::uint8_t>((id[8] & 0x3F) | 0x80);  // variant 10xxxxxx
  return id;
}

std::uint8_t statusCode(bt::NodeStatus previous, bt::NodeStatus current) {
  if (current == bt::NodeStatus::IDLE)
    return static_cast<std::uint8_t>(10 + static_cast<int>(previous));
  return static_cast<std::uint8_t>(current);
}

bt::Expected<std::vector<StatusEntry>> decodeStatus(std::string_view bytes) {
  if (bytes.size() % 3 != 0) {
    return bt::Expected<std::vector<StatusEntry>>::failure(
        "a status part has 3 bytes per node; " + std::to_string(bytes.size()) + " bytes is not");
  }
  std::vector<StatusEntry> entries;
  for (std::size_t offset = 0; offset < bytes.size(); offset += 3) {
    entries.push_back({static_cast<std::uint16_t>(readLittleEndian(bytes, offset, 2)),
                       static_cast<std::uint8_t>(bytes[offset + 2])});
  }
  return entries;
}

}  // namespace p2p::monitor::groot
