#include "prompts_to_pavement/sim/camera.hpp"

#include <cmath>

namespace p2p::sim {

CameraIntrinsics CameraIntrinsics::fromHorizontalFov(int width, int height, double hfov_rad) {
  CameraIntrinsics intrinsics;
  intrinsics.width = width;
  intrinsics.height = height;
  intrinsics.fx = 0.5 * width / std::tan(0.5 * hfov_rad);
  intrinsics.fy = intrinsics.fx;
  intrinsics.cx = 0.5 * width;
  intrinsics.cy = 0.5 * height;
  return intrinsics;
}

CameraModel CameraModel::withResolution(int width, int height) {
  return CameraModel(CameraIntrinsics::fromHorizontalFov(width, height, kDefaultHfovRad),
                     CameraMount());
}

geometry::Pose2D CameraModel::cameraGroundPose(const geometry::Pose2D& vehicle_pose) const {
  return geometry::offsetPose(vehicle_pose, mount_.forward_m);
}

Eigen::Vector3d CameraModel::worldToCamera(const geometry::Pose2D& vehicle_pose,
                                           const Eigen::Vector3d& world_point) const {
  const geometry::Vec2 local = geometry::toLocal(cameraGroundPose(vehicle_pose),
                                                 geometry::Vec2(world_point.x(), world_point.y()));
  return {-local.y(), mount_.height_m - world_point.z(), local.x()};
}

std::optional<Eigen::Vector2d> CameraModel::cameraToPixel(
    const Eigen::Vector3d& camera_point) const {
  if (camera_point.z() <= 1e-6) return std::nullopt;
  return Eigen::Vector2d(intrinsics_.fx * camera_point.x() / camera_point.z() + intrinsics_.cx,
                         intrinsics_.fy * camera_point.y() / camera_point.z() + intrinsics_.cy);
}

std::optional<Eigen::Vector2d> CameraModel::projectToPixel(
    const geometry::Pose2D& vehicle_pose, const Eigen::Vector3d& world_point) const {
  return cameraToPixel(worldToCamera(vehicle_pose, world_point));
}

std::optional<geometry::Vec2> CameraModel::pixelToGround(double u, double v) const {
  if (v <= intrinsics_.cy + 1e-9) return std::nullopt;
  const double forward = intrinsics_.fy * mount_.height_m / (v - intrinsics_.cy);
  const double right = (u - intrinsics_.cx) * forward / intrinsics_.fx;
  return geometry::Vec2(forward, -right);
}

}  // namespace p2p::sim
