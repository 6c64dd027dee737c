#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/core.hpp>

#include "prompts_to_pavement/sim/camera.hpp"
#include "prompts_to_pavement/sim/renderer.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::sim {
namespace {

using geometry::Vec2;

const world::Scenario& fireTruck() {
  static const world::Scenario scenario = [] {
    auto result = world::loadScenario(std::string(P2P_SOURCE_DIR) +
                                      "/config/scenarios/fire_truck_blockage.yaml");
    if (!result.ok()) throw std::runtime_error(result.error());
    return std::move(result).value();
  }();
  return scenario;
}

bool isFireTruckRed(const cv::Vec3b& bgr) {
  return bgr[2] > 150 && bgr[1] < 60 && bgr[0] < 60;
}

cv::Vec3b pixelAt(const cv::Mat& image, const Eigen::Vector2d& pixel) {
  return image.at<cv::Vec3b>(static_cast<int>(pixel.y()), static_cast<int>(pixel.x()));
}

TEST(CameraModel, DefaultIsNinetyDegreesAt640x360) {
  const CameraModel camera;
  EXPECT_EQ(camera.intrinsics().width, 640);
  EXPECT_EQ(camera.intrinsics().height, 360);
  EXPECT_DOUBLE_EQ(camera.intrinsics().fx, 320.0);
  EXPECT_DOUBLE_EQ(camera.mount().height_m, 1.5);
  // A point 10 m ahead and 10 m to the right sits on the right image border, at eye height.
  const geometry::Pose2D vehicle{0.0, 0.0, 0.0};
  const auto pixel = camera.projectToPixel(vehicle, {3.8 + 10.0, -10.0, 1.5});
  ASSERT_TRUE(pixel.has_value());
  EXPECT_NEAR(pixel->x(), 640.0, 1e-9);
  EXPECT_NEAR(pixel->y(), 180.0, 1e-9);
  EXPECT_FALSE(camera.projectToPixel(vehicle, {0.0, 0.0, 0.0}).has_value());  // behind
}

TEST(CameraModel, PixelToGroundInvertsTheProjection) {
  const CameraModel camera = CameraModel::withResolution(1280, 720);
  const geometry::Pose2D vehicle{5.0, 2.0, 0.4};
  const Vec2 ground = geometry::toWorld(camera.cameraGroundPose(vehicle), Vec2(17.0, 2.5));
  const auto pixel = camera.projectToPixel(vehicle, {ground.x(), ground.y(), 0.0});
  ASSERT_TRUE(pixel.has_value());
  const auto back = camera.pixelToGround(pixel->x(), pixel->y());
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(back->x(), 17.0, 1e-9);
  EXPECT_NEAR(back->y(), 2.5, 1e-9);
  EXPECT_FALSE(camera.pixelToGround(640.0, 300.0).has_value());  // sky
}

TEST(CameraRenderer, ObstaclePixelsAppearWhereTheProjectionSays) {
  const world::Obstacle car{world::ObstacleType::car, {30.0, -1.0, 0.0}, 4.5, 1.8, 1.5, 0.0, {}};
  const CameraRenderer renderer;
  const geometry::Pose2D vehicle{10.0, -1.75, 0.0};
  const cv::Mat image = renderer.render(fireTruck().road, {car}, 0.0, vehicle);
  ASSERT_EQ(image.type(), CV_8UC3);

  // The middle of the car's rear face, in the lower body: blue times the rear-face shade.
  const auto body = renderer.camera().projectToPixel(vehicle, {27.75, -1.0, 0.4});
  ASSERT_TRUE(body.has_value());
  const Rgb blue = SceneColors::body(world::ObstacleType::car);
  const cv::Vec3b seen = pixelAt(image, *body);
  EXPECT_NEAR(seen[0], blue.b * 0.85, 2);
  EXPECT_NEAR(seen[1], blue.g * 0.85, 2);
  EXPECT_NEAR(seen[2], blue.r * 0.85, 2);
  // A metre to its right the road surface shows through; a metre above it, the sky.
  const auto beside = renderer.camera().projectToPixel(vehicle, {27.75, -2.5, 0.0});
  const cv::Vec3b road = pixelAt(image, *beside);
  EXPECT_EQ(road,
            cv::Vec3b(SceneColors::kAsphalt.b, SceneColors::kAsphalt.g, SceneColors::kAsphalt.r));
  const auto above = renderer.camera().projectToPixel(vehicle, {27.75, -1.0, 2.5});
  EXPECT_GT(pixelAt(image, *above)[0], 200);  // sky blue
}

TEST(CameraRenderer, FireTruckInTheEgoLaneAt25mIsInTheLowerCentre) {
  const world::Scenario& scenario = fireTruck();
  const CameraRenderer renderer;
  const world::Lane& ego_lane = *scenario.road.findLane("ego");
  // Camera 25 m behind the truck's rear (x = 55); it sits 3.8 m ahead of the rear axle.
  const geometry::Pose2D vehicle = scenario.road.lanePoseAt(ego_lane, 55.0 - 25.0 - 3.8);
  const cv::Mat image = renderer.render(scenario.road, scenario.obstacles, 0.0, vehicle);

  int count = 0;
  int lowest_row = 0;
  double column_sum = 0.0;
  int min_column = image.cols;
  int max_column = 0;
  for (int row = 0; row < image.rows; ++row) {
    for (int column = 0; column < image.cols; ++column) {
      if (!isFireTruckRed(image.at<cv::Vec3b>(row, column))) continue;
      ++count;
      column_sum += column;
      lowest_row = std::max(lowest_row, row);
      min_column = std::min(min_column, column);
      max_column = std::max(max_column, column);
    }
  }
  ASSERT_GT(count, 500);
  const int width = image.cols;
  const int height = image.rows;
  EXPECT_GT(min_column, width / 3);
  EXPECT_LT(max_column, 2 * width / 3);
  EXPECT_NEAR(column_sum / count, width / 2.0, 2.0);
  // The body's lowest red row (above the 0.21 m bumper band) lies below the horizon.
  EXPECT_GT(lowest_row, height / 2);
  EXPECT_LT(lowest_row, 3 * height / 4);
  const auto bumper_top = renderer.camera().projectToPixel(vehicle, {55.0, -1.75, 0.21});
  EXPECT_NEAR(lowest_row, bumper_top->y(), 1.5);
}

TEST(CameraRenderer, BaseRowOfTheTruckGivesItsDistance) {
  const world::Scenario& scenario = fireTruck();
  const CameraRenderer renderer;
  const geometry::Pose2D vehicle =
      scenario.road.lanePoseAt(*scenario.road.findLane("ego"), 55.0 - 10.0 - 3.8);
  const cv::Mat image = renderer.render(scenario.road, scenario.obstacles, 0.0, vehicle);
  // Walk up the centre column from the bottom: the first non-asphalt pixel is the truck's
  // ground contact (its shadow, 0.15 m behind the truck), whose row maps back to the
  // distance within a pixel row (0.2 m at 10 m).
  const cv::Vec3b asphalt(SceneColors::kAsphalt.b, SceneColors::kAsphalt.g,
                          SceneColors::kAsphalt.r);
  const int column = image.cols / 2;
  int row = image.rows - 1;
  while (row > 0 && image.at<cv::Vec3b>(row, column) == asphalt) --row;
  const auto ground = renderer.camera().pixelToGround(column + 0.5, row + 0.5);
  ASSERT_TRUE(ground.has_value());
  EXPECT_NEAR(ground->x(), 9.85, 0.2);
}

TEST(CameraRenderer, RendersAtFullHdAndEveryObstacleTypeShowsItsColour) {
  const CameraRenderer renderer(CameraModel::withResolution(1920, 1080));
  const geometry::Pose2D vehicle{0.0, -1.75, 0.0};
  for (world::ObstacleType type : world::allObstacleTypes()) {
    const world::Obstacle obstacle{type, {20.0, -1.75, 0.0}, 2.0, 1.0, 1.0, 0.0, {}};
    const cv::Mat image = renderer.render(fireTruck().road, {obstacle}, 0.0, vehicle);
    ASSERT_EQ(image.cols, 1920);
    ASSERT_EQ(image.rows, 1080);
    // Low on the rear face (above any bumper band, below windows and heads), centred.
    const bool is_person =
        type == world::ObstacleType::cyclist || type == world::ObstacleType::pedestrian;
    const double z = is_person ? 0.6 : 0.3;
    const auto pixel = renderer.camera().projectToPixel(vehicle, {19.0, -1.75, z});
    const Rgb colour = SceneColors::body(type);
    const cv::Vec3b seen = pixelAt(image, *pixel);
    const double shade = seen[2] > 0 ? static_cast<double>(seen[2]) / colour.r : 0.0;
    EXPECT_NEAR(shade, 0.85, 0.05) << world::toString(type);
  }
}

}  // namespace
}  // namespace p2p::sim
