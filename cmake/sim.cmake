# sim: kinematic bicycle model, 2D LiDAR raycast, front-camera renderer, Simulation (OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_library(p2p_sim STATIC
  src/sim/bicycle_model.cpp
  src/sim/lidar.cpp
  src/sim/localisation_error.cpp
  src/sim/camera.cpp
  src/sim/renderer.cpp
  src/sim/simulation.cpp
  src/sim/step_gate.cpp)
target_include_directories(p2p_sim SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(p2p_sim PUBLIC p2p_world opencv_core opencv_imgproc)

add_executable(p2p_render_frame src/tools/render_frame_main.cpp)
target_link_libraries(p2p_render_frame p2p_sim opencv_imgcodecs)

p2p_add_gtest(test_sim_model SOURCES test/sim/test_bicycle_model.cpp test/sim/test_lidar.cpp
  LIBS p2p_sim gtest_main)
p2p_add_gtest(test_sim_renderer SOURCES test/sim/test_renderer.cpp LIBS p2p_sim gtest_main)
p2p_add_gtest(test_sim_simulation SOURCES test/sim/test_simulation.cpp LIBS p2p_sim gtest_main)
p2p_add_gtest(test_sim_step_gate SOURCES test/sim/test_step_gate.cpp LIBS p2p_sim gtest_main)

p2p_add_benchmark(bench_sim SOURCES bench/sim/bench_sim.cpp LIBS p2p_sim)
