#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "prompts_to_pavement/geometry/oriented_box.hpp"
#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/planning/footprint.hpp"
#include "prompts_to_pavement/planning/grid_geometry.hpp"
#include "prompts_to_pavement/planning/lane_policy.hpp"

namespace p2p::planning {

/// What the road map says a cell is; the lane policy decides which classes are drivable.
enum class CellClass : std::uint8_t { off_road, shoulder, own_lane, oncoming_lane };

struct CostmapSettings {
  int footprint_circles = 4;       ///< circles of the footprint cover (see CircleCover)
  double inflation_decay_m = 1.0;  ///< scale of the exponential cost fall-off past the cover
  /// Obstacle cells not seen again for this long are forgotten (0: kept until a beam clears
  /// them). Cells in a blockage's shadow are never crossed by a beam, so without decay a
  /// car that drove through the shadow stays there.
  double obstacle_decay_s = 0.0;
};

/// Nav2-style cost values for display and for the path-validity checks of the tree.
inline constexpr std::uint8_t kLethalCost = 254;
inline constexpr std::uint8_t kInscribedCost = 253;

/// Layered costmap: a static layer from the road map (cell classes filtered by the lane
/// policy), an obstacle layer marked by LiDAR hits and cleared by the beams that pass through,
/// and a clearance field (metres to the nearest lethal cell) that inflates both by the car's
/// footprint through its circle cover. The first query after mutations refreshes the
/// clearance field where it can have changed (around the cells whose lethality flipped), so
/// the const queries are always consistent; as they may write that field, concurrent
/// readers need the owner's lock (both stacks guard a costmap as a whole).
class Costmap {
 public:
  Costmap(GridGeometry geometry, std::vector<CellClass> cell_classes, Footprint footprint,
          CostmapSettings settings = {});

  const GridGeometry& geometry() const { return geometry_; }
  const Footprint& footprint() const { return footprint_; }
  const CircleCover& footprintCover() const { return cover_; }
  LanePolicy lanePolicy() const { return policy_; }

  void setLanePolicy(LanePolicy policy);

  /// Clears every cell a beam crosses from `sensor_origin` to each point and marks the point's
  /// cell, unless the point lies at `max_range_m` (a beam that hit nothing). With
  /// obstacle_decay_s set, cells last marked before stamp_s - obstacle_decay_s are forgotten.
  void updateObstacles(const Eigen::Vector2d& sensor_origin,
                       const std::vector<Eigen::Vector2d>& points, double max_range_m,
                       double stamp_s = 0.0);
  /// The cells that updateObstacles clears and marks, in its order: each entry is
  /// 2 * cell index, plus 1 for a mark. It depends on the grid geometry alone, so one trace
  /// serves every costmap of the same grid.
  std::vector<int> traceBeams(const Eigen::Vector2d& sensor_origin,
                              const std::vector<Eigen::Vector2d>& points, double max_range_m) const;
  /// updateObstacles with the beams traced beforehand (by a costmap of the same grid).
  void applyBeams(const std::vector<int>& traced, double stamp_s = 0.0);
  /// Marks world points as obstacles without clearing or decay (known static obstacles).
  void markObstacles(const std::vector<Eigen::Vector2d>& points);
  /// Marks every cell that any of the boxes overlaps (known obstacles, ground truth in tests).
  void markBoxes(const std::vector<geometry::OrientedBox>& boxes);
  /// Empties the obstacle layer; the static layer stays (ClearEntireCostmap).
  void clearObstacles();

  CellClass cellClass(double x, double y) const;
  /// Drivable under the current lane policy, ignoring obstacles. Outside the grid: false.
  bool isDrivable(double x, double y) const;
  bool isObstacle(double x, double y) const;
  bool isLethal(double x, double y) const;
  /// Metres from the point to the nearest lethal cell; 0 inside a lethal cell or off the grid.
  float clearance(double x, double y) const;
  /// 0…254 cost (254 lethal, 253 inside the footprint's inflation, exponential decay beyond).
  std::uint8_t cost(double x, double y) const;

  /// Smallest clearance of the footprint cover minus its radius: negative means the footprint
  /// (lengthened at the front by `extra_front_m`) may touch a lethal cell.
  double footprintMargin(const geometry::Pose2D& pose, double extra_front_m = 0.0) const;
  bool isFootprintFree(const geometry::Pose2D& pose, double extra_front_m = 0.0) const {
    return footprintMargin(pose, extra_front_m) > 0.0;
  }
  /// The same against the static layer alone: negative means the pose is too close to a
  /// surface the lane policy forbids, whatever the obstacles.
  double staticFootprintMargin(const geometry::Pose2D& pose) const;
  /// False when no motion of free footprints leads from `from` to `to`: the centre of the
  /// cover's first circle cannot get from one pose's cell to the other's through 8-connected
  /// cells where the circle fits. A motion whose checked states lie less than a cell apart
  /// visits such a chain of cells, so a planner that finds none need not search; true does
  /// not promise a path.
  bool isConnected(const geometry::Pose2D& from, const geometry::Pose2D& to) const;

  /// Row-major clearance values in metres for vectorised lookups (MPPI critics). Each value is
  /// a lower bound for any point of its cell: the centre-to-centre distance to the nearest
  /// lethal cell minus the worst-case discretisation error (sqrt(2) cells).
  const std::vector<float>& clearanceField() const;

  /// Names what the queries above answer from: it changes whenever a cell's lethality or the
  /// lane policy changes and is unique across the process, so two costmaps (or one at two
  /// times) with equal revisions answer every query alike (a copy keeps its original's).
  /// A scan that re-marks and re-clears the same cells leaves it as it was.
  std::uint64_t revision() const { return revision_; }

 private:
  /// An inclusive rectangle of cells; empty while x_min > x_max.
  struct CellBox {
    int x_min = 0, x_max = -1, y_min = 0, y_max = -1;
    bool empty() const { return x_min > x_max; }
    void add(int ix, int iy);
    void merge(const CellBox& other);
    CellBox grownBy(int cells, const GridGeometry& grid) const;
  };

  CellBox wholeGrid() const { return {0, geometry_.width - 1, 0, geometry_.height - 1}; }
  /// Sets an obstacle cell and widens `changed` when its lethality flips.
  void setObstacle(int index, double marked, CellBox& changed);
  /// Notes that lethality flipped inside `changed`; the clearance there is recomputed when
  /// it is next read (a scan that no query follows costs no distance transform).
  void deferClearance(const CellBox& changed);
  /// Recomputes the clearance over the cells noted since the last read.
  void settleClearance() const;
  /// Recomputes the clearance of every cell that a lethality flip inside `changed` can reach.
  void refreshClearance(const CellBox& changed) const;
  void refreshStaticClearance();
  /// Clearance in metres over `window` from the lethal cells inside it.
  std::vector<float> clearanceOver(const std::vector<std::uint8_t>& lethal,
                                   const CellBox& window) const;
  double marginOver(const std::vector<float>& field, const geometry::Pose2D& pose,
                    double extra_front_m) const;
  int cellIndex(double x, double y) const;  // -1 off the grid
  bool isClassDrivable(CellClass cell_class) const;
  bool isCellLethal(int index) const;

  GridGeometry geometry_;
  std::vector<CellClass> classes_;
  // Time each obstacle cell was last marked; -inf: free, +inf: known, never decays.
  std::vector<double> obstacles_;
  // The cells that may hold a mark time (listed once each, flagged in decaying_), so that
  // the decay visits them rather than the whole grid.
  std::vector<std::uint8_t> decaying_;
  std::vector<int> decaying_cells_;
  std::vector<std::uint8_t> lethal_;
  std::uint64_t revision_ = 0;
  // Brought up to date by the const queries (settleClearance).
  mutable std::vector<float> clearance_;
  mutable CellBox pending_;
  std::vector<float> static_clearance_;
  // Obstacles only add lethal cells, so no cell is farther from one than from the nearest
  // static lethal cell: a flip changes the clearance no farther away than this many cells
  // (-1: unbounded, every change refreshes the whole grid).
  int influence_cells_ = -1;
  Footprint footprint_;
  CostmapSettings settings_;
  CircleCover cover_;
  LanePolicy policy_ = LanePolicy::keep_lane;
};

}  // namespace p2p::planning
