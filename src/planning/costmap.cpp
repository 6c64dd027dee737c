#include "prompts_to_pavement/planning/costmap.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "prompts_to_pavement/planning/distance_transform.hpp"

namespace p2p::planning {
namespace {

// Clearance reported where no lethal cell exists at all.
constexpr float kUnboundedClearance_m = 1.0e3f;
constexpr double kFree = -std::numeric_limits<double>::infinity();
constexpr double kKnown = std::numeric_limits<double>::infinity();

/// Narrows the steps [first, last] of a walk at `origin + i * step` (grid units) to those
/// within [0, size) on this axis, widened by one step each side.
void clipWalk(double origin, double step, int size, int& first, int& last) {
  if (step == 0.0) {
    if (!(origin >= 0.0 && origin < size)) last = first - 1;
    return;
  }
  const double enter = (0.0 - origin) / step;
  const double leave = (size - origin) / step;
  // Clamped to [first - 1, last + 1] before the conversion; first > last: nothing to walk.
  const double lo = std::floor(std::min(enter, leave)) - 1.0;
  const double hi = std::ceil(std::max(enter, leave)) + 1.0;
  const int narrowed_first = static_cast<int>(std::clamp<double>(lo, first, last + 1.0));
  const int narrowed_last = static_cast<int>(std::clamp<double>(hi, first - 1.0, last));
  first = narrowed_first;
  last = narrowed_last;
}

}  // namespace

Costmap::Costmap(GridGeometry geometry, std::vector<CellClass> cell_classes, Footprint footprint,
                 CostmapSettings settings)
    : geometry_(geometry),
      classes_(std::move(cell_classes)),
      obstacles_(classes_.size(), kFree),
      decaying_(classes_.size(), 0),
      footprint_(footprint),
      settings_(settings),
      cover_(coverWithCircles(footprint, settings.footprint_circles)) {
  if (geometry_.width <= 0 || geometry_.height <= 0 || geometry_.resolution <= 0.0) {
    throw std::invalid_argument("Costmap: grid must have positive width, height and resolution");
  }
  if (static_cast<int>(classes_.size()) != geometry_.cellCount()) {
    throw std::invalid_argument(
        "Costmap: " + std::to_string(classes_.size()) +
        " cell classes given, expected width*height = " + std::to_string(geometry_.cellCount()));
  }
  refreshStaticClearance();
}

void Costmap::CellBox::add(int ix, int iy) {
  if (empty()) {
    *this = {ix, ix, iy, iy};
    return;
  }
  x_min = std::min(x_min, ix);
  x_max = std::max(x_max, ix);
  y_min = std::min(y_min, iy);
  y_max = std::max(y_max, iy);
}

void Costmap::CellBox::merge(const CellBox& other) {
  if (other.empty()) return;
  add(other.x_min, other.y_min);
  add(other.x_max, other.y_max);
}

Costmap::CellBox Costmap::CellBox::grownBy(int cells, const GridGeometry& grid) const {
  if (empty()) return *this;
  return {std::max(0, x_min - cells), std::min(grid.width - 1, x_max + cells),
          std::max(0, y_min - cells), std::min(grid.height - 1, y_max + cells)};
}

void Costmap::setLanePolicy(LanePolicy policy) {
  if (policy == policy_) return;
  policy_ = policy;
  refreshStaticClearance();
}

void Costmap::setObstacle(int index, double marked, CellBox& changed) {
  obstacles_[index] = marked;
  if (std::isfinite(marked) && !decaying_[index]) {
    decaying_[index] = 1;
    decaying_cells_.push_back(index);
  }
  const std::uint8_t lethal = isCellLethal(index);
  if (lethal == lethal_[index]) return;
  lethal_[index] = lethal;
  changed.add(index % geometry_.width, index / geometry_.width);
}

void Costmap::updateObstacles(const Eigen::Vector2d& sensor_origin,
                              const std::vector<Eigen::Vector2d>& points, double max_range_m,
                              double stamp_s) {
  applyBeams(traceBeams(sensor_origin, points, max_range_m), stamp_s);
}

std::vector<int> Costmap::traceBeams(const Eigen::Vector2d& sensor_origin,
                                     const std::vector<Eigen::Vector2d>& points,
                                     double max_range_m) const {
  const double res = geometry_.resolution;
  // The walk runs in grid units, so that each step costs a multiply-add and no division.
  const double origin_x = (sensor_origin.x() - geometry_.origin_x) / res;
  const double origin_y = (sensor_origin.y() - geometry_.origin_y) / res;
  std::vector<int> traced;
  for (const Eigen::Vector2d& point : points) {
    const Eigen::Vector2d ray = point - sensor_origin;
    const double range = ray.norm();
    const bool is_hit = range < max_range_m - 0.5 * res;
    // Walk the ray in half-cell steps, stopping one cell short of the hit so that grazing
    // beams do not erase the surface they hit.
    const double clear_until = is_hit ? range - res : range;
    const int steps = static_cast<int>(clear_until / (0.5 * res));
    const double per_step = steps > 0 ? clear_until / (steps * range * res) : 0.0;
    const double step_x = per_step * ray.x();
    const double step_y = per_step * ray.y();
    // Only the steps within the grid can mark a cell: the walk starts and ends at them, one
    // step wide of where the bounds are crossed so rounding cannot drop a step inside.
    int first = 0;
    int last = steps;
    clipWalk(origin_x, step_x, geometry_.width, first, last);
    clipWalk(origin_y, step_y, geometry_.height, first, last);
    // A step's grid coordinates are monotonic in its index, so the steps within the grid
    // are one run: trimmed to it, the walk needs no bounds test.
    const auto inside = [&](int i) {
      const double gx = origin_x + i * step_x;
      const double gy = origin_y + i * step_y;
      return gx >= 0.0 && gy >= 0.0 && gx < geometry_.width && gy < geometry_.height;
    };
    while (first <= last && !inside(first)) ++first;
    while (last >= first && !inside(last)) --last;
    if (first <= last) {
      const std::size_t begin = traced.size();
      traced.resize(begin + static_cast<std::size_t>(last - first + 1));
      int* out = traced.data() + begin;
      std::size_t count = 0;
      int previous = -1;
      for (int i = first; i <= last; ++i) {
        const int index = geometry_.index(static_cast<int>(origin_x + i * step_x),
                                          static_cast<int>(origin_y + i * step_y));
        // Half-cell steps meet most cells twice in a row: a repeat is overwritten.
        out[count] = 2 * index;
        count += index != previous;
        previous = index;
      }
      traced.resize(begin + count);
    }
    if (is_hit) {
      const int index = cellIndex(point.x(), point.y());
      if (index >= 0) traced.push_back(2 * index + 1);
    }
  }
  return traced;
}

void Costmap::applyBeams(const std::vector<int>& traced, double stamp_s) {
  CellBox changed;
  for (const int entry : traced) {
    const int index = entry / 2;
    if (obstacles_[index] == kKnown) continue;
    if (entry % 2 == 1) {
      setObstacle(index, stamp_s, changed);
    } else if (obstacles_[index] != kFree) {
      setObstacle(index, kFree, changed);
    }
  }
  if (settings_.obstacle_decay_s > 0.0) {
    const double forget_before = stamp_s - settings_.obstacle_decay_s;
    // Only cells marked at some time can decay; the list drops those no longer marked so.
    std::size_t kept = 0;
    for (const int index : decaying_cells_) {
      if (std::isfinite(obstacles_[index]) && obstacles_[index] < forget_before) {
        setObstacle(index, kFree, changed);
      }
      if (std::isfinite(obstacles_[index])) {
        decaying_cells_[kept++] = index;
      } else {
        decaying_[index] = 0;
      }
    }
    decaying_cells_.resize(kept);
  }
  deferClearance(changed);
}

void Costmap::markObstacles(const std::vector<Eigen::Vector2d>& points) {
  CellBox changed;
  for (const Eigen::Vector2d& point : points) {
    const int index = cellIndex(point.x(), point.y());
    if (index >= 0) setObstacle(index, kKnown, changed);
  }
  deferClearance(changed);
}

void Costmap::markBoxes(const std::vector<geometry::OrientedBox>& boxes) {
  const double res = geometry_.resolution;
  CellBox changed;
  for (const geometry::OrientedBox& box : boxes) {
    const double reach = box.boundingRadius();
    const int x_min = std::max(0, geometry_.cellX(box.center.x() - reach));
    const int x_max = std::min(geometry_.width - 1, geometry_.cellX(box.center.x() + reach));
    const int y_min = std::max(0, geometry_.cellY(box.center.y() - reach));
    const int y_max = std::min(geometry_.height - 1, geometry_.cellY(box.center.y() + reach));
    for (int iy = y_min; iy <= y_max; ++iy) {
      for (int ix = x_min; ix <= x_max; ++ix) {
        const geometry::OrientedBox cell{
            {geometry_.centerX(ix), geometry_.centerY(iy)}, 0.0, res, res};
        if (geometry::overlaps(box, cell)) setObstacle(geometry_.index(ix, iy), kKnown, changed);
      }
    }
  }
  deferClearance(changed);
}

void Costmap::clearObstacles() {
  CellBox changed;
  for (int index = 0; index < geometry_.cellCount(); ++index) {
    if (obstacles_[index] != kFree) setObstacle(index, kFree, changed);
  }
  deferClearance(changed);
}

CellClass Costmap::cellClass(double x, double y) const {
  const int index = cellIndex(x, y);
  return index < 0 ? CellClass::off_road : classes_[index];
}

bool Costmap::isDrivable(double x, double y) const {
  return isClassDrivable(cellClass(x, y));
}

bool Costmap::isObstacle(double x, double y) const {
  const int index = cellIndex(x, y);
  return index >= 0 && obstacles_[index] != kFree;
}

bool Costmap::isLethal(double x, double y) const {
  return !isDrivable(x, y) || isObstacle(x, y);
}

float Costmap::clearance(double x, double y) const {
  settleClearance();
  const int index = cellIndex(x, y);
  return index < 0 ? 0.0f : clearance_[index];
}

std::uint8_t Costmap::cost(double x, double y) const {
  if (isLethal(x, y)) return kLethalCost;
  const double beyond_cover = clearance(x, y) - cover_.radius_m;
  if (beyond_cover <= 0.0) return kInscribedCost;
  return static_cast<std::uint8_t>(
      std::lround((kInscribedCost - 1) * std::exp(-beyond_cover / settings_.inflation_decay_m)));
}

double Costmap::footprintMargin(const geometry::Pose2D& pose, double extra_front_m) const {
  settleClearance();
  return marginOver(clearance_, pose, extra_front_m);
}

double Costmap::staticFootprintMargin(const geometry::Pose2D& pose) const {
  return marginOver(static_clearance_, pose, 0.0);
}

bool Costmap::isConnected(const geometry::Pose2D& from, const geometry::Pose2D& to) const {
  settleClearance();
  const double offset = cover_.offsets_m.front();
  const int start =
      cellIndex(from.x + offset * std::cos(from.yaw), from.y + offset * std::sin(from.yaw));
  const int target = cellIndex(to.x + offset * std::cos(to.yaw), to.y + offset * std::sin(to.yaw));
  const float radius = static_cast<float>(cover_.radius_m);
  const auto fits = [&](int index) { return clearance_[index] > radius; };
  if (start < 0 || target < 0 || !fits(start) || !fits(target)) return false;
  // Breadth-first flood from the start cell until the target cell is reached.
  std::vector<bool> reached(clearance_.size(), false);
  std::vector<int> frontier{start};
  reached[start] = true;
  for (std::size_t next = 0; next < frontier.size(); ++next) {
    const int index = frontier[next];
    if (index == target) return true;
    const int ix = index % geometry_.width;
    const int iy = index / geometry_.width;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (!geometry_.contains(ix + dx, iy + dy)) continue;
        const int neighbour = geometry_.index(ix + dx, iy + dy);
        if (reached[neighbour] || !fits(neighbour)) continue;
        reached[neighbour] = true;
        frontier.push_back(neighbour);
      }
    }
  }
  return false;
}

double Costmap::marginOver(const std::vector<float>& field, const geometry::Pose2D& pose,
                           double extra_front_m) const {
  // The cover of the car itself, plus circles of the same radius over the lengthened front:
  // the lateral reach stays that of the car.
  const int circles = static_cast<int>(cover_.offsets_m.size());
  const double segment = footprint_.length_m / circles;
  const int extra_circles =
      extra_front_m > 0.0 ? static_cast<int>(std::ceil(extra_front_m / segment)) : 0;
  const double extra_spacing = extra_circles > 0 ? extra_front_m / extra_circles : 0.0;
  const double front = footprint_.length_m - footprint_.rear_overhang_m;
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  double nearest = std::numeric_limits<double>::infinity();
  for (int i = 0; i < circles + extra_circles; ++i) {
    const double offset =
        i < circles ? cover_.offsets_m[i] : front + (i - circles + 0.5) * extra_spacing;
    const int index = cellIndex(pose.x + offset * c, pose.y + offset * s);
    nearest = std::min(nearest, index < 0 ? 0.0 : static_cast<double>(field[index]));
  }
  return nearest - cover_.radius_m;
}

void Costmap::deferClearance(const CellBox& changed) {
  if (changed.empty()) return;
  static std::atomic<std::uint64_t> next_revision{1};
  revision_ = next_revision++;
  pending_.merge(changed);
}

void Costmap::settleClearance() const {
  if (pending_.empty()) return;
  refreshClearance(pending_);
  pending_ = {};
}

void Costmap::refreshClearance(const CellBox& changed) const {
  if (changed.empty()) return;
  // Cells farther than the influence from every flip keep their clearance; the nearest
  // lethal cell of a cell that may change lies within the influence of it.
  const bool is_bounded = influence_cells_ >= 0;
  const CellBox region = is_bounded ? changed.grownBy(influence_cells_, geometry_) : wholeGrid();
  const CellBox window =
      is_bounded ? changed.grownBy(2 * influence_cells_, geometry_) : wholeGrid();
  const std::vector<float> values = clearanceOver(lethal_, window);
  const int window_width = window.x_max - window.x_min + 1;
  for (int iy = region.y_min; iy <= region.y_max; ++iy) {
    const float* from = values.data() + static_cast<std::size_t>(iy - window.y_min) * window_width +
                        (region.x_min - window.x_min);
    std::copy(from, from + (region.x_max - region.x_min + 1),
              clearance_.begin() + geometry_.index(region.x_min, iy));
  }
}

void Costmap::refreshStaticClearance() {
  std::vector<std::uint8_t> static_lethal(classes_.size());
  for (std::size_t i = 0; i < classes_.size(); ++i) {
    static_lethal[i] = !isClassDrivable(classes_[i]);
  }
  static_clearance_ = clearanceOver(static_lethal, wholeGrid());
  const float largest = *std::max_element(static_clearance_.begin(), static_clearance_.end());
  // Clearance is the centre distance less the discretisation error, in metres; one more cell
  // for the rounding.
  influence_cells_ =
      largest >= kUnboundedClearance_m
          ? -1
          : static_cast<int>(std::ceil(largest / geometry_.resolution + std::sqrt(2.0))) + 1;
  lethal_.resize(classes_.size());
  for (int index = 0; index < geometry_.cellCount(); ++index) lethal_[index] = isCellLethal(index);
  clearance_.resize(classes_.size());
  deferClearance(wholeGrid());
}

std::vector<float> Costmap::clearanceOver(const std::vector<std::uint8_t>& lethal,
                                          const CellBox& window) const {
  const int width = window.x_max - window.x_min + 1;
  const int height = window.y_max - window.y_min + 1;
  std::vector<bool> is_source(static_cast<std::size_t>(width) * height);
  for (int iy = 0; iy < height; ++iy) {
    const std::uint8_t* row = lethal.data() + geometry_.index(window.x_min, window.y_min + iy);
    for (int ix = 0; ix < width; ++ix) is_source[iy * width + ix] = row[ix] != 0;
  }
  std::vector<float> field = distanceTransform(is_source, width, height, kUnboundedClearance_m);
  const float cell = static_cast<float>(geometry_.resolution);
  const float discretisation = static_cast<float>(std::sqrt(2.0)) * cell;
  for (float& value : field) {
    value = value >= kUnboundedClearance_m ? kUnboundedClearance_m
                                           : std::max(0.0f, value * cell - discretisation);
  }
  return field;
}

const std::vector<float>& Costmap::clearanceField() const {
  settleClearance();
  return clearance_;
}

int Costmap::cellIndex(double x, double y) const {
  const int ix = geometry_.cellX(x);
  const int iy = geometry_.cellY(y);
  return geometry_.contains(ix, iy) ? geometry_.index(ix, iy) : -1;
}

bool Costmap::isCellLethal(int index) const {
  return obstacles_[index] != kFree || !isClassDrivable(classes_[index]);
}

bool Costmap::isClassDrivable(CellClass cell_class) const {
  switch (cell_class) {
    case CellClass::own_lane:
      return true;
    case CellClass::oncoming_lane:
      return policy_ == LanePolicy::allow_oncoming;
    case CellClass::shoulder:
      return policy_ == LanePolicy::allow_shoulder;
    case CellClass::off_road:
      return false;
  }
  return false;
}

}  // namespace p2p::planning
