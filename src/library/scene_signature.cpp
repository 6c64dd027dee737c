#include "prompts_to_pavement/library/scene_signature.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "prompts_to_pavement/geometry/angles.hpp"

namespace p2p::library {
namespace {

/// Below this speed an object stands (verify::PerceptionAssumptions::moving_speed_m_s).
constexpr double kStandingSpeed_m_s = 0.5;
/// A box takes a lane when it reaches this far into its band.
constexpr double kLaneOverlap_m = 0.1;
/// Stations between curvature samples.
constexpr double kCurvatureStep_m = 2.0;

// The distance's weights (docs/patch_library.md): each is what one unit of a difference costs.
constexpr double kLaneMismatch = 10.0;       // a lane missing or of the other direction
constexpr double kPerLaneWidth_m = 0.5;      // lane width difference per cost unit
constexpr double kFailedNodeMismatch = 6.0;  // another failed node
constexpr double kReasonMismatch = 3.0;      // another kind of reason
constexpr double kBlockerMissing = 8.0;      // a blocker one scene has and the other not
constexpr double kBlockerKindMismatch = 2.0;
constexpr double kBlockerLanesMismatch = 4.0;  // it takes other lanes
constexpr double kPerBlockerLength_m = 5.0;
constexpr double kPerBlockerWidth_m = 1.0;
constexpr double kPerBlockerLateral_m = 0.5;
constexpr double kPerBlockerAhead_m = 20.0;
constexpr double kOncomingPresence = 3.0;  // traffic in one scene, none in the other
constexpr double kPerOncomingCount = 1.0;
constexpr double kPerOncomingDistance_m = 40.0;
constexpr double kPerCurvature = 0.005;  // a 200 m radius against a straight costs 1

bool isLabelStart(const std::string& text, std::size_t at) {
  const bool letter = text[at] == 'T' || text[at] == 'S' || text[at] == 'U';
  const bool word_start = at == 0 || !std::isalnum(static_cast<unsigned char>(text[at - 1]));
  return letter && word_start && at + 1 < text.size() &&
         std::isdigit(static_cast<unsigned char>(text[at + 1]));
}

/// The car's lane, or the nearest lane of its direction when it stands between lanes.
const world::Lane* ownLane(const verify::PerceivedWorld& world, const geometry::Vec2& car,
                           double car_lateral_m) {
  if (const auto match = world.road.laneAt(car)) return match->lane;
  const world::Lane* nearest = nullptr;
  for (const world::Lane& lane : world.road.lanes()) {
    if (lane.direction != world.own_direction) continue;
    if (!nearest ||
        std::abs(lane.offset - car_lateral_m) < std::abs(nearest->offset - car_lateral_m)) {
      nearest = &lane;
    }
  }
  return nearest;
}

double maxCurvature(const world::Road& road, double from_station_m, double direction) {
  const geometry::Polyline& line = road.centerline();
  double largest = 0.0;
  for (double travelled = 0.0; travelled + kCurvatureStep_m <= kLookAhead_m;
       travelled += kCurvatureStep_m) {
    const double a = from_station_m + direction * travelled;
    const double b = a + direction * kCurvatureStep_m;
    if (std::min(a, b) < 0.0 || std::max(a, b) > line.length()) break;
    const double turn = geometry::angleDifference(line.headingAt(b), line.headingAt(a));
    largest = std::max(largest, std::abs(turn) / kCurvatureStep_m);
  }
  return largest;
}

double blockerDistance(const BlockerSignature& a, const BlockerSignature& b) {
  return (a.kind == b.kind ? 0.0 : kBlockerKindMismatch) +
         (a.first_lane == b.first_lane && a.last_lane == b.last_lane ? 0.0
                                                                     : kBlockerLanesMismatch) +
         std::abs(a.length_m - b.length_m) / kPerBlockerLength_m +
         std::abs(a.width_m - b.width_m) / kPerBlockerWidth_m +
         std::abs(a.lateral_m - b.lateral_m) / kPerBlockerLateral_m +
         std::abs(a.ahead_m - b.ahead_m) / kPerBlockerAhead_m;
}

/// The writer and reader of the signature's binary form, in the machine's byte order: the
/// little-endian machines the stack runs on (x86-64, aarch64) share files, and export and
/// import move JSON.
class Writer {
 public:
  template <typename T>
  void put(T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out_.append(bytes, sizeof(T));
  }
  void put(const std::string& text) {
    put(static_cast<std::uint32_t>(text.size()));
    out_ += text;
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& bytes) : bytes_(bytes) {}
  template <typename T>
  bool get(T& value) {
    if (at_ + sizeof(T) > bytes_.size()) return false;
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  bool get(std::string& text) {
    std::uint32_t size = 0;
    if (!get(size) || at_ + size > bytes_.size()) return false;
    text.assign(bytes_, at_, size);
    at_ += size;
    return true;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  const std::string& bytes_;
  std::size_t at_ = 0;
};

constexpr std::uint8_t kEncodingVersion = 1;
/// Bounds that only a corrupt blob exceeds.
constexpr std::uint32_t kMaxEncodedItems = 64;

}  // namespace

std::string reasonKind(const std::string& reason) {
  std::string kind;
  for (std::size_t at = 0; at < reason.size();) {
    const unsigned char c = static_cast<unsigned char>(reason[at]);
    const bool number =
        std::isdigit(c) || ((c == '-' || c == '+' || c == '.') && at + 1 < reason.size() &&
                            std::isdigit(static_cast<unsigned char>(reason[at + 1])));
    if (number || isLabelStart(reason, at)) {
      ++at;
      while (at < reason.size() &&
             (std::isdigit(static_cast<unsigned char>(reason[at])) || reason[at] == '.')) {
        ++at;
      }
      if (kind.empty() || kind.back() != '#') kind += '#';
      continue;
    }
    kind += reason[at++];
  }
  return kind;
}

SceneSignature signatureOf(const verify::PerceivedWorld& world, const std::string& failed_node_path,
                           const std::string& reason) {
  SceneSignature signature;
  signature.failed_node_path = failed_node_path;
  signature.reason_kind = reasonKind(reason);
  const geometry::Vec2 car = geometry::position(world.ego);
  const geometry::PolylineProjection at_car = world.road.locate(car);
  // Stations and offsets in the car's direction of travel: +1 along the centerline.
  const double direction = world.own_direction == world::LaneDirection::forward ? 1.0 : -1.0;
  const world::Lane* own = ownLane(world, car, at_car.lateral_m);
  const double own_offset = own ? own->offset : at_car.lateral_m;

  std::vector<std::pair<double, const world::Lane*>> by_side;
  for (const world::Lane& lane : world.road.lanes()) {
    by_side.emplace_back(direction * (lane.offset - own_offset), &lane);
  }
  std::sort(by_side.begin(), by_side.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const auto own_at = std::find_if(by_side.begin(), by_side.end(),
                                   [own](const auto& entry) { return entry.second == own; });
  const int own_position = own_at == by_side.end() ? 0 : static_cast<int>(own_at - by_side.begin());
  // The lane index of a road-frame lane, for the blockers' bands.
  const auto laneIndex = [&](const world::Lane* lane) {
    for (std::size_t k = 0; k < by_side.size(); ++k) {
      if (by_side[k].second == lane) return static_cast<int>(k) - own_position;
    }
    return 0;
  };
  for (std::size_t k = 0; k < by_side.size(); ++k) {
    signature.lanes.push_back({static_cast<int>(k) - own_position, by_side[k].second->width,
                               by_side[k].second->direction == world.own_direction});
  }

  for (const verify::PerceivedObject& object : world.objects) {
    const geometry::PolylineProjection at = world.road.locate(object.position);
    const double ahead_centre = direction * (at.station_m - at_car.station_m);
    const bool moving = object.velocity.norm() >= kStandingSpeed_m_s;
    if (moving) {
      const auto lane = world.road.laneAt(object.position);
      if (lane && lane->direction != world.own_direction && ahead_centre > 0.0 &&
          ahead_centre <= 2.0 * kLookAhead_m) {
        signature.nearest_oncoming_m = signature.oncoming == 0
                                           ? ahead_centre
                                           : std::min(signature.nearest_oncoming_m, ahead_centre);
        ++signature.oncoming;
      }
      continue;
    }
    const double near_end = ahead_centre - 0.5 * object.length_m;
    const double far_end = ahead_centre + 0.5 * object.length_m;
    if (far_end <= 0.0 || near_end > kLookAhead_m) continue;
    BlockerSignature blocker;
    blocker.kind = world::toString(object.type);
    blocker.ahead_m = near_end;
    blocker.lateral_m = direction * (at.lateral_m - own_offset);
    blocker.length_m = object.length_m;
    blocker.width_m = object.width_m;
    const double right = at.lateral_m - 0.5 * object.width_m;
    const double left = at.lateral_m + 0.5 * object.width_m;
    bool any = false;
    for (const world::Lane& lane : world.road.lanes()) {
      const double overlap = std::min(left, lane.leftEdge()) - std::max(right, lane.rightEdge());
      if (overlap < kLaneOverlap_m) continue;
      const int index = laneIndex(&lane);
      blocker.first_lane = any ? std::min(blocker.first_lane, index) : index;
      blocker.last_lane = any ? std::max(blocker.last_lane, index) : index;
      any = true;
    }
    signature.blockers.push_back(blocker);
  }
  std::sort(
      signature.blockers.begin(), signature.blockers.end(),
      [](const BlockerSignature& a, const BlockerSignature& b) { return a.ahead_m < b.ahead_m; });
  if (signature.blockers.size() > kMaxBlockers) signature.blockers.resize(kMaxBlockers);
  signature.curvature_per_m = maxCurvature(world.road, at_car.station_m, direction);
  return signature;
}

double distance(const SceneSignature& a, const SceneSignature& b) {
  double total = 0.0;
  total += a.failed_node_path == b.failed_node_path ? 0.0 : kFailedNodeMismatch;
  total += a.reason_kind == b.reason_kind ? 0.0 : kReasonMismatch;
  // Lanes by their index from the car's own: one missing in either costs a mismatch.
  for (const LaneSignature& lane : a.lanes) {
    const auto other = std::find_if(b.lanes.begin(), b.lanes.end(),
                                    [&](const LaneSignature& l) { return l.index == lane.index; });
    if (other == b.lanes.end() || other->same_direction != lane.same_direction) {
      total += kLaneMismatch;
    } else {
      total += std::abs(other->width_m - lane.width_m) / kPerLaneWidth_m;
    }
  }
  for (const LaneSignature& lane : b.lanes) {
    const bool in_a = std::any_of(a.lanes.begin(), a.lanes.end(),
                                  [&](const LaneSignature& l) { return l.index == lane.index; });
    if (!in_a) total += kLaneMismatch;
  }
  // Blockers in order ahead, the k-th against the k-th.
  const std::size_t shared = std::min(a.blockers.size(), b.blockers.size());
  for (std::size_t k = 0; k < shared; ++k) total += blockerDistance(a.blockers[k], b.blockers[k]);
  total += kBlockerMissing *
           static_cast<double>(std::max(a.blockers.size(), b.blockers.size()) - shared);
  if ((a.oncoming > 0) != (b.oncoming > 0)) {
    total += kOncomingPresence;
  } else if (a.oncoming > 0) {
    total += std::abs(a.oncoming - b.oncoming) / kPerOncomingCount +
             std::abs(a.nearest_oncoming_m - b.nearest_oncoming_m) / kPerOncomingDistance_m;
  }
  total += std::abs(a.curvature_per_m - b.curvature_per_m) / kPerCurvature;
  return total;
}

nlohmann::json toJson(const SceneSignature& signature) {
  nlohmann::json lanes = nlohmann::json::array();
  for (const LaneSignature& lane : signature.lanes) {
    lanes.push_back({{"index", lane.index},
                     {"width_m", lane.width_m},
                     {"same_direction", lane.same_direction}});
  }
  nlohmann::json blockers = nlohmann::json::array();
  for (const BlockerSignature& blocker : signature.blockers) {
    blockers.push_back({{"kind", blocker.kind},
                        {"ahead_m", blocker.ahead_m},
                        {"lateral_m", blocker.lateral_m},
                        {"length_m", blocker.length_m},
                        {"width_m", blocker.width_m},
                        {"lanes", {blocker.first_lane, blocker.last_lane}}});
  }
  return {{"failed_node_path", signature.failed_node_path},
          {"reason_kind", signature.reason_kind},
          {"lanes", lanes},
          {"blockers", blockers},
          {"oncoming", signature.oncoming},
          {"nearest_oncoming_m", signature.nearest_oncoming_m},
          {"curvature_per_m", signature.curvature_per_m}};
}

SceneSignature signatureFromJson(const nlohmann::json& json) {
  SceneSignature signature;
  signature.failed_node_path = json.at("failed_node_path").get<std::string>();
  signature.reason_kind = json.at("reason_kind").get<std::string>();
  for (const auto& lane : json.at("lanes")) {
    signature.lanes.push_back({lane.at("index").get<int>(), lane.at("width_m").get<double>(),
                               lane.at("same_direction").get<bool>()});
  }
  for (const auto& blocker : json.at("blockers")) {
    BlockerSignature read;
    read.kind = blocker.at("kind").get<std::string>();
    read.ahead_m = blocker.at("ahead_m").get<double>();
    read.lateral_m = blocker.at("lateral_m").get<double>();
    read.length_m = blocker.at("length_m").get<double>();
    read.width_m = blocker.at("width_m").get<double>();
    read.first_lane = blocker.at("lanes").at(0).get<int>();
    read.last_lane = blocker.at("lanes").at(1).get<int>();
    signature.blockers.push_back(read);
  }
  signature.oncoming = json.at("oncoming").get<int>();
  signature.nearest_oncoming_m = json.at("nearest_oncoming_m").get<double>();
  signature.curvature_per_m = json.at("curvature_per_m").get<double>();
  return signature;
}

std::string encode(const SceneSignature& signature) {
  Writer out;
  out.put(kEncodingVersion);
  out.put(signature.failed_node_path);
  out.put(signature.reason_kind);
  out.put(static_cast<std::uint32_t>(signature.lanes.size()));
  for (const LaneSignature& lane : signature.lanes) {
    out.put(static_cast<std::int32_t>(lane.index));
    out.put(lane.width_m);
    out.put(static_cast<std::uint8_t>(lane.same_direction));
  }
  out.put(static_cast<std::uint32_t>(signature.blockers.size()));
  for (const BlockerSignature& blocker : signature.blockers) {
    out.put(blocker.kind);
    out.put(blocker.ahead_m);
    out.put(blocker.lateral_m);
    out.put(blocker.length_m);
    out.put(blocker.width_m);
    out.put(static_cast<std::int32_t>(blocker.first_lane));
    out.put(static_cast<std::int32_t>(blocker.last_lane));
  }
  out.put(static_cast<std::int32_t>(signature.oncoming));
  out.put(signature.nearest_oncoming_m);
  out.put(signature.curvature_per_m);
  return out.take();
}

bool decode(const std::string& bytes, SceneSignature& signature) {
  Reader in(bytes);
  std::uint8_t version = 0;
  std::uint32_t count = 0;
  if (!in.get(version) || version != kEncodingVersion || !in.get(signature.failed_node_path) ||
      !in.get(signature.reason_kind) || !in.get(count) || count > kMaxEncodedItems) {
    return false;
  }
  signature.lanes.resize(count);
  for (LaneSignature& lane : signature.lanes) {
    std::int32_t index = 0;
    std::uint8_t same = 0;
    if (!in.get(index) || !in.get(lane.width_m) || !in.get(same)) return false;
    lane.index = index;
    lane.same_direction = same != 0;
  }
  if (!in.get(count) || count > kMaxEncodedItems) return false;
  signature.blockers.resize(count);
  for (BlockerSignature& blocker : signature.blockers) {
    std::int32_t first = 0, last = 0;
    if (!in.get(blocker.kind) || !in.get(blocker.ahead_m) || !in.get(blocker.lateral_m) ||
        !in.get(blocker.length_m) || !in.get(blocker.width_m) || !in.get(first) || !in.get(last)) {
      return false;
    }
    blocker.first_lane = first;
    blocker.last_lane = last;
  }
  std::int32_t oncoming = 0;
  if (!in.get(oncoming) || !in.get(signature.nearest_oncoming_m) ||
      !in.get(signature.curvature_per_m)) {
    return false;
  }
  signature.oncoming = oncoming;
  return in.done();
}

}  // namespace p2p::library
