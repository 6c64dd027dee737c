# planning: costmap with lane policy and footprint inflation, SE2 path planner (lane lattice
# first, OMPL Reeds-Shepp as fallback).
find_package(ompl REQUIRED)

add_library(p2p_planning
  src/planning/costmap.cpp
  src/planning/distance_transform.cpp
  src/planning/footprint.cpp
  src/planning/lane_lattice.cpp
  src/planning/lane_fit.cpp
  src/planning/lane_policy.cpp
  src/planning/ompl_search.cpp
  src/planning/path.cpp
  src/planning/planner.cpp
  src/planning/road_costmap.cpp
)
target_include_directories(p2p_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(p2p_planning PUBLIC p2p_world Eigen3::Eigen PRIVATE ${OMPL_LIBRARIES})

p2p_add_gtest(test_planning_costmap
  SOURCES test/planning/test_costmap.cpp
  LIBS p2p_planning gtest_main)

p2p_add_gtest(test_planning_planner
  SOURCES test/planning/test_planner.cpp
  LIBS p2p_planning gtest_main)

p2p_add_benchmark(bench_planner
  SOURCES bench/planning/bench_planner.cpp
  LIBS p2p_planning)
