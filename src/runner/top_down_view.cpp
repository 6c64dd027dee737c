#include "prompts_to_pavement/runner/top_down_view.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "prompts_to_pavement/sim/renderer.hpp"

namespace p2p::runner {
namespace {

cv::Scalar bgr(const sim::Rgb& rgb) {
  return cv::Scalar(rgb.b, rgb.g, rgb.r);
}

/// World metres to image pixels, north-up.
class Canvas {
 public:
  Canvas(double min_x, double min_y, double max_x, double max_y, double px_per_m)
      : min_x_(min_x), max_y_(max_y), scale_(px_per_m) {
    image = cv::Mat(static_cast<int>(std::ceil((max_y - min_y) * scale_)),
                    static_cast<int>(std::ceil((max_x - min_x) * scale_)), CV_8UC3,
                    bgr(sim::SceneColors::kGrass));
  }
  cv::Point toPixel(const geometry::Vec2& p) const {
    return {static_cast<int>(std::lround((p.x() - min_x_) * scale_)),
            static_cast<int>(std::lround((max_y_ - p.y()) * scale_))};
  }
  int pixels(double metres) const { return std::max(1, static_cast<int>(metres * scale_)); }

  /// The band between two offsets of the centerline, filled.
  void fillBand(const geometry::Polyline& centerline, double right_m, double left_m,
                const cv::Scalar& color) {
    const geometry::Polyline left = centerline.offset(left_m);
    const geometry::Polyline right = centerline.offset(right_m);
    std::vector<cv::Point> polygon;
    for (const auto& p : left.points()) polygon.push_back(toPixel(p));
    for (auto it = right.points().rbegin(); it != right.points().rend(); ++it) {
      polygon.push_back(toPixel(*it));
    }
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{polygon}, color, cv::LINE_AA);
  }

  void line(const geometry::Polyline& line, const cv::Scalar& color, double dash_m = 0.0) {
    const auto& points = line.points();
    if (dash_m <= 0.0) {
      std::vector<cv::Point> pixels;
      for (const auto& p : points) pixels.push_back(toPixel(p));
      cv::polylines(image, pixels, false, color, 1, cv::LINE_AA);
      return;
    }
    for (double s = 0.0; s < line.length(); s += 2.0 * dash_m) {
      cv::line(image, toPixel(line.pointAt(s)), toPixel(line.pointAt(s + dash_m)), color, 1,
               cv::LINE_AA);
    }
  }

  cv::Mat image;

 private:
  double min_x_;
  double max_y_;
  double scale_;
};

void drawRoad(Canvas& canvas, const world::Road& road) {
  const auto& centerline = road.centerline();
  canvas.fillBand(centerline, road.edgeRight(), road.edgeLeft(), bgr(sim::SceneColors::kShoulder));
  canvas.fillBand(centerline, road.carriagewayRight(), road.carriagewayLeft(),
                  bgr(sim::SceneColors::kAsphalt));
  const cv::Scalar white = bgr(sim::SceneColors::kMarkingWhite);
  canvas.line(centerline.offset(road.carriagewayLeft()), white);
  canvas.line(centerline.offset(road.carriagewayRight()), white);
  // Between neighbouring lanes: yellow solid where the directions differ, white dashes else.
  std::vector<world::Lane> lanes = road.lanes();
  std::sort(lanes.begin(), lanes.end(),
            [](const world::Lane& a, const world::Lane& b) { return a.offset < b.offset; });
  for (std::size_t i = 0; i + 1 < lanes.size(); ++i) {
    const auto boundary = centerline.offset(0.5 * (lanes[i].leftEdge() + lanes[i + 1].rightEdge()));
    if (lanes[i].direction != lanes[i + 1].direction) {
      canvas.line(boundary, bgr(sim::SceneColors::kMarkingYellow));
    } else {
      canvas.line(boundary, white, 3.0);
    }
  }
}

void drawBox(Canvas& canvas, const geometry::OrientedBox& box, const cv::Scalar& fill,
             const cv::Scalar& outline) {
  std::vector<cv::Point> corners;
  for (const auto& corner : box.corners()) corners.push_back(canvas.toPixel(corner));
  cv::fillConvexPoly(canvas.image, corners, fill, cv::LINE_AA);
  cv::polylines(canvas.image, corners, true, outline, 1, cv::LINE_AA);
}

void label(Canvas& canvas, const geometry::Vec2& at, const std::string& text,
           const cv::Scalar& color) {
  cv::putText(canvas.image, text, canvas.toPixel(at) + cv::Point(4, -4), cv::FONT_HERSHEY_SIMPLEX,
              0.4, color, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat renderTopDown(const world::Scenario& scenario, const TopDownMarks& marks) {
  const world::Road& road = scenario.road;
  const double margin_m = 4.0;
  double min_x = 1e9, min_y = 1e9, max_x = -1e9, max_y = -1e9;
  for (const auto* edge : {&road.leftEdgeLine(), &road.rightEdgeLine()}) {
    for (const auto& p : edge->points()) {
      min_x = std::min(min_x, p.x());
      max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y());
      max_y = std::max(max_y, p.y());
    }
  }
  // About 2,000 px along the road's longer side keeps lane markings legible.
  const double extent_m = std::max(max_x - min_x, max_y - min_y) + 2.0 * margin_m;
  const double px_per_m = std::clamp(2000.0 / extent_m, 2.0, 12.0);
  Canvas canvas(min_x - margin_m, min_y - margin_m, max_x + margin_m, max_y + margin_m, px_per_m);
  drawRoad(canvas, road);

  const cv::Scalar black(20, 20, 20);
  const cv::Scalar white(255, 255, 255);
  for (const auto& obstacle : scenario.obstacles) {
    const auto box = obstacle.footprintAt(marks.obstacle_time_s);
    drawBox(canvas, box, bgr(sim::SceneColors::body(obstacle.type)), black);
    label(canvas, box.center, world::toString(obstacle.type), white);
  }

  const cv::Scalar before_swap(255, 140, 30);  // blue (BGR)
  const cv::Scalar after_swap(60, 220, 60);    // green
  for (std::size_t i = 1; i < marks.trajectory.size(); ++i) {
    const auto& a = marks.trajectory[i - 1];
    const auto& b = marks.trajectory[i];
    const bool swapped = marks.swap_time_s && b.time_s >= *marks.swap_time_s;
    cv::line(canvas.image, canvas.toPixel({a.pose.x, a.pose.y}),
             canvas.toPixel({b.pose.x, b.pose.y}), swapped ? after_swap : before_swap, 2,
             cv::LINE_AA);
  }

  const geometry::Vec2 start(scenario.ego.x, scenario.ego.y);
  const geometry::Vec2 goal(scenario.goal.x, scenario.goal.y);
  cv::circle(canvas.image, canvas.toPixel(start), canvas.pixels(0.8), white, -1, cv::LINE_AA);
  label(canvas, start, "start", white);
  cv::drawMarker(canvas.image, canvas.toPixel(goal), white, cv::MARKER_TILTED_CROSS,
                 canvas.pixels(2.0), 2, cv::LINE_AA);
  label(canvas, goal, "goal", white);
  if (marks.failure_pose) {
    const geometry::Vec2 at(marks.failure_pose->x, marks.failure_pose->y);
    cv::circle(canvas.image, canvas.toPixel(at), canvas.pixels(1.2), cv::Scalar(0, 0, 255), 2,
               cv::LINE_AA);
    label(canvas, at + geometry::Vec2(0.0, 2.5),
          marks.swap_time_s ? "baseline FAILURE -> swap" : "baseline FAILURE",
          cv::Scalar(0, 0, 255));
  }
  return canvas.image;
}

}  // namespace p2p::runner
