#pragma once

/// The scene signature of a repaired failure: what the car perceived when its tree failed,
/// in the car's own frame (stations ahead of it, offsets from its lane's centre, lanes
/// counted from its own), so that the same kind of blockage elsewhere on another road
/// compares as near. Built from the perceived world the repair loop verifies in, never
/// from an obstacle list. docs/patch_library.md documents the distance.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/verify/perceived_world.hpp"

namespace p2p::library {

/// One lane of the road at the car, counted from the car's own lane (0), positive to the
/// left of the car's direction of travel.
struct LaneSignature {
  int index = 0;
  double width_m = 0.0;
  bool same_direction = true;  ///< driven in the car's direction
};

/// A standing object ahead of the car.
struct BlockerSignature {
  std::string kind;        ///< world::ObstacleType's spelling, as perception classed it
  double ahead_m = 0.0;    ///< from the car's reference point to the box's near end
  double lateral_m = 0.0;  ///< box centre from the own lane's centre, > 0 left
  double length_m = 0.0;
  double width_m = 0.0;
  int first_lane = 0;  ///< the lanes (LaneSignature::index) the box takes, right to left
  int last_lane = 0;
};

struct SceneSignature {
  /// The failure it repaired: the failed node's path and the kind of its reason (the reason
  /// with its numbers and track labels taken out).
  std::string failed_node_path;
  std::string reason_kind;
  std::vector<LaneSignature> lanes;        ///< right to left
  std::vector<BlockerSignature> blockers;  ///< nearest first, at most kMaxBlockers
  /// Moving objects ahead in lanes of the other direction, and the nearest one's distance
  /// ahead (0 when there is none).
  int oncoming = 0;
  double nearest_oncoming_m = 0.0;
  /// The road's largest curvature (1/m, unsigned) from the car to kLookAhead_m ahead.
  double curvature_per_m = 0.0;
};

/// How far ahead standing objects, oncoming traffic and curvature count.
inline constexpr double kLookAhead_m = 80.0;
inline constexpr std::size_t kMaxBlockers = 4;

/// The reason without what changes from one occurrence to the next: digits, track labels
/// (T12, S3) and signs become '#'. "IsLaneClear: T4 arrives in 3.2 s" -> "IsLaneClear: # arrives in
/// # s".
std::string reasonKind(const std::string& reason);

SceneSignature signatureOf(const verify::PerceivedWorld& world, const std::string& failed_node_path,
                           const std::string& reason);

/// The signature distance (docs/patch_library.md): 0 for equal scenes, growing with every
/// difference; lane layouts that differ cost most, then the failure, the blockers, the
/// oncoming traffic and the curvature.
double distance(const SceneSignature& a, const SceneSignature& b);

nlohmann::json toJson(const SceneSignature& signature);
/// Throws nlohmann::json::exception on a malformed signature.
SceneSignature signatureFromJson(const nlohmann::json& json);

/// A compact binary form for the library's lookups (decoding 10,000 of them takes well under
/// a millisecond, where JSON would take hundreds).
std::string encode(const SceneSignature& signature);
/// False when `bytes` is not an encoded signature.
bool decode(const std::string& bytes, SceneSignature& signature);

}  // namespace p2p::library
