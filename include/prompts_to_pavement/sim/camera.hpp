#pragma once

#include <optional>

#include <Eigen/Core>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/geometry/vec2.hpp"

namespace p2p::sim {

/// Pinhole intrinsics, pixels. Square pixels; the principal point is the image centre.
struct CameraIntrinsics {
  int width = 640;
  int height = 360;
  double fx = 320.0;
  double fy = 320.0;
  double cx = 320.0;
  double cy = 180.0;

  /// Intrinsics for an image of width x height with horizontal field of view `hfov_rad`.
  static CameraIntrinsics fromHorizontalFov(int width, int height, double hfov_rad);
};

/// Where the camera sits on the car: `forward_m` ahead of the rear axle, `height_m` above
/// the ground, looking along the car's heading, level (no pitch, no roll).
struct CameraMount {
  double forward_m = 3.8;  ///< the front bumper of the default car
  double height_m = 1.5;
};

/// The front camera: 90 deg HFOV, 640x360 by default. Camera frame: x right, y down,
/// z forward. One definition of the projection for the renderer, tests and the offline
/// vision backend.
class CameraModel {
 public:
  CameraModel() = default;
  CameraModel(const CameraIntrinsics& intrinsics, const CameraMount& mount)
      : intrinsics_(intrinsics), mount_(mount) {}

  static constexpr double kDefaultHfovRad = 1.5707963267948966;  // 90 deg
  /// The default camera at another resolution (same 90 deg HFOV).
  static CameraModel withResolution(int width, int height);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const CameraMount& mount() const { return mount_; }

  /// Ground pose (x, y, yaw) of the camera for a car at `vehicle_pose` (rear axle).
  geometry::Pose2D cameraGroundPose(const geometry::Pose2D& vehicle_pose) const;

  /// A world point (x, y on the ground plane, z up) in the camera frame.
  Eigen::Vector3d worldToCamera(const geometry::Pose2D& vehicle_pose,
                                const Eigen::Vector3d& world_point) const;
  /// Pixel (u right, v down) of a camera-frame point; nullopt behind the camera.
  std::optional<Eigen::Vector2d> cameraToPixel(const Eigen::Vector3d& camera_point) const;
  /// Pixel of a world point seen from a car at `vehicle_pose`; nullopt when it is behind
  /// the camera (it may still fall outside the image bounds).
  std::optional<Eigen::Vector2d> projectToPixel(const geometry::Pose2D& vehicle_pose,
                                                const Eigen::Vector3d& world_point) const;

  /// The ground point seen at pixel (u, v), in the camera's ground frame (x forward from
  /// the camera, y left); nullopt at or above the horizon. Inverse of projectToPixel for
  /// z = 0: an obstacle's lowest visible row gives its distance.
  std::optional<geometry::Vec2> pixelToGround(double u, double v) const;

 private:
  CameraIntrinsics intrinsics_ = CameraIntrinsics::fromHorizontalFov(640, 360, kDefaultHfovRad);
  CameraMount mount_;
};

}  // namespace p2p::sim
