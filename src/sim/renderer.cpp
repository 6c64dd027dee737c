#include "prompts_to_pavement/sim/renderer.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace p2p::sim {

using geometry::Vec2;
using Polygon3 = std::vector<Eigen::Vector3d>;

Rgb SceneColors::body(world::ObstacleType type) {
  switch (type) {
    case world::ObstacleType::fire_truck:
      return {210, 20, 20};
    case world::ObstacleType::car:
      return {40, 90, 200};
    case world::ObstacleType::truck:
      return {220, 220, 215};
    case world::ObstacleType::bus:
      return {245, 190, 20};
    case world::ObstacleType::pedestrian:
      return {150, 50, 170};
    case world::ObstacleType::cyclist:
      return {40, 160, 70};
    case world::ObstacleType::cone:
      return {255, 120, 0};
    case world::ObstacleType::barrier:
      return {255, 80, 0};
  }
  return {128, 128, 128};
}

namespace {

constexpr double kNearPlaneM = 0.1;
constexpr double kMarkingWidthM = 0.15;
constexpr double kDashLengthM = 3.0;
constexpr double kDashPeriodM = 9.0;
constexpr double kMarkingRangeM = 150.0;
constexpr double kShadowMarginM = 0.15;
constexpr double kBarrierStripeM = 0.5;
constexpr int kSubpixelBits = 4;

cv::Scalar toBgr(const Rgb& colour, double shade = 1.0) {
  return cv::Scalar(colour.b * shade, colour.g * shade, colour.r * shade);
}

// The part of a convex polygon where normal . p >= offset (Sutherland-Hodgman, one plane).
Polygon3 clipPolygon(const Polygon3& polygon, const Eigen::Vector3d& normal, double offset) {
  Polygon3 kept;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector3d& a = polygon[i];
    const Eigen::Vector3d& b = polygon[(i + 1) % polygon.size()];
    const double da = normal.dot(a) - offset;
    const double db = normal.dot(b) - offset;
    if (da >= 0.0) kept.push_back(a);
    if ((da >= 0.0) != (db >= 0.0)) kept.push_back(a + (b - a) * (da / (da - db)));
  }
  return kept;
}

// The part of `polygon` between two parallel planes normal . p in [low, high].
Polygon3 clipSlab(const Polygon3& polygon, const Eigen::Vector3d& normal, double low, double high) {
  return clipPolygon(clipPolygon(polygon, normal, low), -normal, -high);
}

// Fills world-space convex polygons into one frame.
class FramePainter {
 public:
  FramePainter(cv::Mat& image, const CameraModel& camera, const geometry::Pose2D& vehicle_pose)
      : image_(image), camera_(camera), vehicle_pose_(vehicle_pose) {}

  void fill(const Polygon3& world_polygon, const cv::Scalar& colour) const {
    Polygon3 in_camera;
    in_camera.reserve(world_polygon.size());
    for (const Eigen::Vector3d& point : world_polygon) {
      in_camera.push_back(camera_.worldToCamera(vehicle_pose_, point));
    }
    const Polygon3 visible = clipPolygon(in_camera, Eigen::Vector3d::UnitZ(), kNearPlaneM);
    if (visible.size() < 3) return;
    std::vector<cv::Point> pixels;
    pixels.reserve(visible.size());
    for (const Eigen::Vector3d& point : visible) {
      const Eigen::Vector2d pixel = *camera_.cameraToPixel(point);
      pixels.emplace_back(static_cast<int>(std::lround(pixel.x() * (1 << kSubpixelBits))),
                          static_cast<int>(std::lround(pixel.y() * (1 << kSubpixelBits))));
    }
    cv::fillConvexPoly(image_, pixels, colour, cv::LINE_8, kSubpixelBits);
  }

  // A flat quad on the ground between two lateral offsets of a polyline.
  void fillGroundBand(const geometry::Polyline& centerline, double right_m, double left_m,
                      const cv::Scalar& colour) const {
    const geometry::Polyline left = centerline.offset(left_m);
    const geometry::Polyline right = centerline.offset(right_m);
    for (std::size_t i = 0; i + 1 < left.points().size(); ++i) {
      fill({ground(left.points()[i]), ground(left.points()[i + 1]), ground(right.points()[i + 1]),
            ground(right.points()[i])},
           colour);
    }
  }

  static Eigen::Vector3d ground(const Vec2& point, double z = 0.0) {
    return {point.x(), point.y(), z};
  }

 private:
  cv::Mat& image_;
  const CameraModel& camera_;
  geometry::Pose2D vehicle_pose_;
};

void drawRoad(const FramePainter& painter, const world::Road& road, const Vec2& camera_position) {
  const geometry::Polyline& centerline = road.centerline();
  painter.fillGroundBand(centerline, road.edgeRight(), road.edgeLeft(),
                         toBgr(SceneColors::kShoulder));
  painter.fillGroundBand(centerline, road.carriagewayRight(), road.carriagewayLeft(),
                         toBgr(SceneColors::kAsphalt));

  const auto solidLine = [&](double lateral_m, const Rgb& colour) {
    painter.fillGroundBand(centerline, lateral_m - 0.5 * kMarkingWidthM,
                           lateral_m + 0.5 * kMarkingWidthM, toBgr(colour));
  };
  const auto dashedLine = [&](double lateral_m, const Rgb& colour) {
    for (double s = 0.0; s < road.length(); s += kDashPeriodM) {
      const double end = std::min(s + kDashLengthM, road.length());
      if ((centerline.pointAt(s) - camera_position).norm() > kMarkingRangeM) continue;
      const double half = 0.5 * kMarkingWidthM;
      painter.fill({FramePainter::ground(centerline.offsetPoint(s, lateral_m + half)),
                    FramePainter::ground(centerline.offsetPoint(end, lateral_m + half)),
                    FramePainter::ground(centerline.offsetPoint(end, lateral_m - half)),
                    FramePainter::ground(centerline.offsetPoint(s, lateral_m - half))},
                   toBgr(colour));
    }
  };

  std::vector<const world::Lane*> lanes;
  for (const world::Lane& lane : road.lanes()) lanes.push_back(&lane);
  std::sort(lanes.begin(), lanes.end(),
            [](const world::Lane* a, const world::Lane* b) { return a->offset < b->offset; });
  if (lanes.empty()) return;
  solidLine(road.carriagewayRight() + 0.5 * kMarkingWidthM, SceneColors::kMarkingWhite);
  solidLine(road.carriagewayLeft() - 0.5 * kMarkingWidthM, SceneColors::kMarkingWhite);
  for (std::size_t i = 0; i + 1 < lanes.size(); ++i) {
    const double boundary = 0.5 * (lanes[i]->leftEdge() + lanes[i + 1]->rightEdge());
    if (lanes[i]->direction == lanes[i + 1]->direction) {
      dashedLine(boundary, SceneColors::kMarkingWhite);
    } else {
      solidLine(boundary, SceneColors::kMarkingYellow);
    }
  }
}

// A horizontal band of a part's vertical faces, as fractions of the part's height.
struct Band {
  double from = 0.0;
  double to = 1.0;
  Rgb colour;
};

// One box (or, for cones, pyramid) of an obstacle's look, in the obstacle's frame.
struct Part {
  double forward_m = 0.0;
  double left_m = 0.0;
  double z0_m = 0.0;
  double length = 0.0;
  double width = 0.0;
  double height = 0.0;
  Rgb colour;
  std::vector<Band> bands;        ///< on every vertical face
  std::vector<Band> front_bands;  ///< on the front face only (windscreens)
  bool is_pyramid = false;
  bool is_striped = false;  ///< barrier stripes across its length
};

std::vector<Part> partsOf(const world::Obstacle& obstacle) {
  const double length = obstacle.length;
  const double width = obstacle.width;
  const double height = obstacle.height;
  Part body{0.0, 0.0, 0.0,   length, width, height, SceneColors::body(obstacle.type),
            {},  {},  false, false};
  constexpr Rgb kBumper{40, 40, 40};
  switch (obstacle.type) {
    case world::ObstacleType::fire_truck: {
      body.bands = {{0.0, 0.06, kBumper}, {0.4, 0.5, SceneColors::kStripeWhite}};
      body.front_bands = {{0.55, 0.85, SceneColors::kWindow}};
      std::vector<Part> parts = {body};
      // Light bars at both ends of the roof so one shows from either side.
      constexpr double kBarLength = 0.3;
      constexpr double kBarHeight = 0.25;
      for (const double end : {-1.0, 1.0}) {
        const double forward = end * (0.5 * length - kBarLength);
        parts.push_back({forward,
                         0.225 * width,
                         height,
                         kBarLength,
                         0.45 * width,
                         kBarHeight,
                         Rgb{30, 60, 255},
                         {},
                         {},
                         false,
                         false});
        parts.push_back({forward,
                         -0.225 * width,
                         height,
                         kBarLength,
                         0.45 * width,
                         kBarHeight,
                         Rgb{255, 30, 30},
                         {},
                         {},
                         false,
                         false});
      }
      return parts;
    }
    case world::ObstacleType::car: {
      // Lower body plus a narrower glass cabin with a body-coloured roof.
      body.height = 0.55 * height;
      Part cabin{
          -0.05 * length,       0.0, body.height, 0.55 * length, 0.9 * width, height - body.height,
          SceneColors::kWindow, {},  {},          false,         false};
      cabin.bands = {{0.8, 1.0, body.colour}};
      return {body, cabin};
    }
    case world::ObstacleType::truck:
      body.bands = {{0.0, 0.06, kBumper}};
      body.front_bands = {{0.6, 0.85, SceneColors::kWindow}};
      break;
    case world::ObstacleType::bus:
      body.bands = {{0.0, 0.06, kBumper}, {0.55, 0.9, SceneColors::kWindow}};
      break;
    case world::ObstacleType::pedestrian:
      body.bands = {{0.0, 0.45, Rgb{40, 40, 60}}, {0.85, 1.0, Rgb{225, 180, 150}}};
      break;
    case world::ObstacleType::cyclist: {
      // A thin black bicycle with the rider's torso above its middle.
      const double bike_height = 0.4 * height;
      Part bike{0.0, 0.0, 0.0,   length, std::min(width, 0.2), bike_height, Rgb{20, 20, 20},
                {},  {},  false, false};
      Part rider{0.0,         0.0,
                 bike_height, std::min(length, 0.6),
                 width,       height - bike_height,
                 body.colour, {},
                 {},          false,
                 false};
      rider.bands = {{0.8, 1.0, Rgb{225, 180, 150}}};
      return {bike, rider};
    }
    case world::ObstacleType::cone:
      body.is_pyramid = true;
      body.bands = {{0.4, 0.6, SceneColors::kStripeWhite}};
      break;
    case world::ObstacleType::barrier:
      body.is_striped = true;
      break;
  }
  return {body};
}

// Draws one part of an obstacle standing at `pose` (centre of the obstacle's footprint):
// only the faces turned toward the camera, so a part's faces never overlap each other.
class PartPainter {
 public:
  PartPainter(const FramePainter& painter, const Eigen::Vector3d& camera_position, const Part& part,
              const geometry::Pose2D& pose)
      : painter_(painter),
        camera_(camera_position),
        part_(part),
        frame_(geometry::offsetPose(pose, part.forward_m, part.left_m)),
        heading_(std::cos(frame_.yaw), std::sin(frame_.yaw), 0.0),
        stripe_origin_(heading_.dot(
            FramePainter::ground(geometry::toWorld(frame_, {-0.5 * part.length, 0.0})))) {}

  void draw() const {
    const geometry::OrientedBox box{geometry::position(frame_), frame_.yaw, part_.length,
                                    part_.width};
    const auto corners = box.corners();  // FL, RL, RR, FR: counter-clockwise
    std::array<Eigen::Vector3d, 4> base;
    for (std::size_t i = 0; i < 4; ++i) base[i] = FramePainter::ground(corners[i], part_.z0_m);
    const Eigen::Vector3d up(0.0, 0.0, part_.height);
    if (part_.is_pyramid) {
      const Eigen::Vector3d apex = FramePainter::ground(box.center, part_.z0_m + part_.height);
      for (std::size_t i = 0; i < 4; ++i) drawFace({base[i], base[(i + 1) % 4], apex}, false);
      return;
    }
    // The face over edge i -> i+1 has its outward normal on the edge's right; edge 3
    // (FR -> FL) is the front.
    for (std::size_t i = 0; i < 4; ++i) {
      const Eigen::Vector3d& a = base[i];
      const Eigen::Vector3d& b = base[(i + 1) % 4];
      drawFace({a, b, b + up, a + up}, i == 3);
    }
    if (camera_.z() > part_.z0_m + part_.height) {
      fillStriped({base[0] + up, base[1] + up, base[2] + up, base[3] + up}, 1.0);
    }
  }

 private:
  void drawFace(const Polygon3& face, bool is_front) const {
    const Eigen::Vector3d normal = (face[1] - face[0]).cross(face[2] - face[0]).normalized();
    if (normal.dot(camera_ - face[0]) <= 0.0) return;  // turned away
    const Eigen::Vector3d horizontal(normal.x(), normal.y(), 0.0);
    const double along =
        horizontal.norm() > 1e-9 ? std::abs(horizontal.normalized().dot(heading_)) : 1.0;
    const double shade = 0.7 + 0.15 * along;
    fillStriped(face, shade);
    fillBands(face, part_.bands, shade);
    if (is_front) fillBands(face, part_.front_bands, shade);
  }

  void fillBands(const Polygon3& face, const std::vector<Band>& bands, double shade) const {
    for (const Band& band : bands) {
      painter_.fill(clipSlab(face, Eigen::Vector3d::UnitZ(), part_.z0_m + band.from * part_.height,
                             part_.z0_m + band.to * part_.height),
                    toBgr(band.colour, shade));
    }
  }

  // Fills `polygon` in the part's colour; for striped parts every second stripe in white.
  void fillStriped(const Polygon3& polygon, double shade) const {
    painter_.fill(polygon, toBgr(part_.colour, shade));
    if (!part_.is_striped) return;
    for (double from = kBarrierStripeM; from < part_.length; from += 2.0 * kBarrierStripeM) {
      painter_.fill(clipSlab(polygon, heading_, stripe_origin_ + from,
                             stripe_origin_ + std::min(from + kBarrierStripeM, part_.length)),
                    toBgr(SceneColors::kStripeWhite, shade));
    }
  }

  const FramePainter& painter_;
  const Eigen::Vector3d camera_;
  const Part& part_;
  const geometry::Pose2D frame_;
  const Eigen::Vector3d heading_;
  const double stripe_origin_;  ///< heading_ . p of the part's rear edge
};

}  // namespace

CameraRenderer::CameraRenderer(const CameraModel& camera) : camera_(camera) {
  const CameraIntrinsics& intrinsics = camera_.intrinsics();
  background_ = cv::Mat(intrinsics.height, intrinsics.width, CV_8UC3, toBgr(SceneColors::kGrass));
  const int horizon = std::clamp(static_cast<int>(std::ceil(intrinsics.cy)), 0, intrinsics.height);
  for (int row = 0; row < horizon; ++row) {
    const double f = horizon > 1 ? static_cast<double>(row) / (horizon - 1) : 1.0;
    const Rgb& top = SceneColors::kSkyTop;
    const Rgb& low = SceneColors::kSkyHorizon;
    const cv::Scalar colour((1 - f) * top.b + f * low.b, (1 - f) * top.g + f * low.g,
                            (1 - f) * top.r + f * low.r);
    background_.row(row).setTo(colour);
  }
}

cv::Mat CameraRenderer::render(const world::Road& road,
                               const std::vector<world::Obstacle>& obstacles, double t,
                               const geometry::Pose2D& vehicle_pose) const {
  cv::Mat image = background_.clone();
  const FramePainter painter(image, camera_, vehicle_pose);
  const geometry::Pose2D camera_pose = camera_.cameraGroundPose(vehicle_pose);
  const Vec2 camera_position = geometry::position(camera_pose);
  if (!road.centerline().empty()) drawRoad(painter, road, camera_position);

  struct Placed {
    const Part* part;
    geometry::Pose2D obstacle_pose;
    double distance_m;
  };
  std::vector<std::vector<Part>> parts;
  std::vector<geometry::Pose2D> poses;
  parts.reserve(obstacles.size());
  for (const world::Obstacle& obstacle : obstacles) {
    parts.push_back(partsOf(obstacle));
    poses.push_back(obstacle.poseAt(t));
  }
  std::vector<Placed> placed;
  std::vector<std::pair<double, std::size_t>> shadows;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    shadows.emplace_back((geometry::position(poses[i]) - camera_position).norm(), i);
    for (const Part& part : parts[i]) {
      const Vec2 centre = geometry::toWorld(poses[i], {part.forward_m, part.left_m});
      placed.push_back({&part, poses[i], (centre - camera_position).norm()});
    }
  }
  // Painter's order: far to near; all ground shadows before any body.
  std::sort(shadows.begin(), shadows.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [distance, index] : shadows) {
    const world::Obstacle& obstacle = obstacles[index];
    const geometry::OrientedBox shadow{geometry::position(poses[index]), poses[index].yaw,
                                       obstacle.length + 2 * kShadowMarginM,
                                       obstacle.width + 2 * kShadowMarginM};
    Polygon3 polygon;
    for (const Vec2& corner : shadow.corners()) polygon.push_back(FramePainter::ground(corner));
    painter.fill(polygon, toBgr(SceneColors::kShadow));
  }
  std::sort(placed.begin(), placed.end(),
            [](const Placed& a, const Placed& b) { return a.distance_m > b.distance_m; });
  const Eigen::Vector3d camera_point(camera_position.x(), camera_position.y(),
                                     camera_.mount().height_m);
  for (const Placed& item : placed) {
    PartPainter(painter, camera_point, *item.part, item.obstacle_pose).draw();
  }
  return image;
}

}  // namespace p2p::sim
