#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "prompts_to_pavement/sim/camera.hpp"

namespace p2p::offline {

/// Assumptions of the classical vision: the road geometry a front camera expects to see.
struct VisionSettings {
  double lane_width_m = 3.5;
  double max_range_m = 120.0;  ///< blobs whose base maps farther are ignored
  double min_height_m = 0.3;   ///< flat paint (markings) is lower than this
  int min_area_px = 12;
};

/// An obstacle found in a frame, measured on the ground plane from its lowest row.
struct DetectedObstacle {
  std::string type;       ///< fire_truck, car, truck, bus, pedestrian, cyclist, cone, barrier
  cv::Rect box;           ///< pixels
  double distance_m = 0;  ///< ahead of the camera
  double lateral_m = 0;   ///< centre, left of the camera positive
  double left_m = 0;      ///< lateral of the left edge
  double right_m = 0;     ///< lateral of the right edge
  double width_m = 0;
  double height_m = 0;
  std::string lane;  ///< ego, oncoming, shoulder, off_road
};

/// What the frame shows: obstacles (near to far) and where the lanes lie.
struct SceneGeometry {
  std::vector<DetectedObstacle> obstacles;
  /// Lateral of the yellow centre line (left positive); lane_width/2 when it is not seen.
  double centre_line_lateral_m = 0;
  bool centre_line_seen = false;
};

/// Finds obstacles by the renderer's documented colours (sim/renderer.hpp SceneColors) and
/// blob shape, measures distance from each blob's base row with the camera's pinhole model
/// and assigns lanes from the lateral position relative to the yellow centre line
/// (right-hand traffic: the ego lane is right of it).
SceneGeometry analyseFrame(const cv::Mat& frame_bgr, const sim::CameraModel& camera,
                           const VisionSettings& settings = {});

}  // namespace p2p::offline
