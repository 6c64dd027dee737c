#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "prompts_to_pavement/sim/camera.hpp"
#include "prompts_to_pavement/world/obstacle.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace p2p::sim {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
};

/// Scene colours (RGB, before face shading; the image itself is BGR, OpenCV's order).
/// Faces are shaded by orientation: top x1.0, an obstacle's front and rear faces x0.85, its
/// sides x0.7, so hue and saturation stay those below.
///  - sky: gradient from (110,160,225) at the top to (190,215,240) at the horizon
///  - grass (off-road ground): (95,140,70); shoulder: (125,118,105); asphalt: (80,80,85)
///  - markings: white (235,235,235) solid at the carriageway edges and dashed between
///    lanes of one direction; yellow (240,200,40) solid between opposite directions
///  - ground contact: every obstacle stands on a dark shadow (25,25,25) 0.15 m wider than
///    its footprint, so the lowest row of an obstacle is where dark meets road
///  - fire_truck: saturated red body (210,20,20), white stripe (240,240,240) along every
///    side at 40-50 % height, a dark bumper band (40,40,40) at the bottom 6 %, a light bar at each
///    end of the roof (left half blue (30,60,255), right half red (255,30,30)), dark windows
///    (35,40,50) on the cab's front
///  - car: blue body (40,90,200) up to 55 % of its height, above it a narrower dark glass
///    cabin (35,40,50) with a blue roof
///  - truck: light grey cargo box (220,220,215), dark window band on the cab front
///  - bus: yellow body (245,190,20), dark window band on the upper 40 %
///  - pedestrian: 0.5 m wide column: trousers (40,40,60) lower 45 %, shirt (150,50,170),
///    head (225,180,150) top 15 %
///  - cyclist: a thin black bicycle (20,20,20) up to 40 % of the height, a green rider
///    (40,160,70) with a skin-coloured head above it
///  - cone: orange (255,120,0) pyramid with a white band (240,240,240) at mid-height
///  - barrier: vertical stripes alternating orange-red (255,80,0) and white (240,240,240),
///    0.5 m each
struct SceneColors {
  static Rgb body(world::ObstacleType type);
  static constexpr Rgb kSkyTop{110, 160, 225};
  static constexpr Rgb kSkyHorizon{190, 215, 240};
  static constexpr Rgb kGrass{95, 140, 70};
  static constexpr Rgb kShoulder{125, 118, 105};
  static constexpr Rgb kAsphalt{80, 80, 85};
  static constexpr Rgb kMarkingWhite{235, 235, 235};
  static constexpr Rgb kMarkingYellow{240, 200, 40};
  static constexpr Rgb kShadow{25, 25, 25};
  static constexpr Rgb kWindow{35, 40, 50};
  static constexpr Rgb kStripeWhite{240, 240, 240};
};

/// Renders the front camera's view: sky, ground, road surface with markings, then obstacle
/// boxes sorted far to near (painter's order) after clipping at the near plane.
class CameraRenderer {
 public:
  explicit CameraRenderer(const CameraModel& camera = CameraModel());

  const CameraModel& camera() const { return camera_; }

  /// A BGR image (CV_8UC3) of the scene at time `t` seen by a car at `vehicle_pose`.
  cv::Mat render(const world::Road& road, const std::vector<world::Obstacle>& obstacles, double t,
                 const geometry::Pose2D& vehicle_pose) const;

 private:
  CameraModel camera_;
  cv::Mat background_;  ///< sky and grass; the horizon is fixed (level camera, flat ground)
};

}  // namespace p2p::sim
