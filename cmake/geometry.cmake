# geometry: poses, angles, polylines, oriented boxes (Eigen only).
add_library(p2p_geometry STATIC
  src/geometry/polyline.cpp
  src/geometry/oriented_box.cpp)
target_link_libraries(p2p_geometry PUBLIC Eigen3::Eigen)

p2p_add_gtest(test_geometry SOURCES test/geometry/test_geometry.cpp LIBS p2p_geometry gtest_main)
