# Behavior-tree engine (ROS-free): library, demo, tests, benchmarks.
file(GLOB P2P_BT_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/controls/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/decorators/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bt/leaves/*.cpp)
add_library(p2p_bt ${P2P_BT_SOURCES})
target_link_libraries(p2p_bt PRIVATE PkgConfig::TINYXML2)

add_executable(p2p_bt_demo src/tools/bt_demo_main.cpp)
target_link_libraries(p2p_bt_demo p2p_bt)
target_compile_definitions(p2p_bt_demo PRIVATE P2P_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
install(TARGETS p2p_bt_demo RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The reader of the .btlog files (BehaviorTree.CPP's FileLogger2 format).
add_executable(p2p_btlog src/tools/btlog_main.cpp)
target_link_libraries(p2p_btlog p2p_bt)
install(TARGETS p2p_btlog RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

file(GLOB P2P_BT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/bt/*.cpp)
p2p_add_gtest(test_bt SOURCES ${P2P_BT_TEST_SOURCES} LIBS p2p_bt gtest_main)

p2p_add_benchmark(bench_bt SOURCES bench/bt/bench_bt.cpp LIBS p2p_bt)

# The BehaviorTree.CPP conformance harness: the test leaves and the trace format of the
# shared conformance pack, behind `p2p_bt_trace CASE.xml` and the test_bt_conformance suite.
add_library(p2p_bt_conformance STATIC src/bt/conformance/trace_harness.cpp)
target_link_libraries(p2p_bt_conformance PUBLIC p2p_bt PRIVATE PkgConfig::TINYXML2)

add_executable(p2p_bt_trace src/tools/bt_trace_main.cpp)
target_link_libraries(p2p_bt_trace p2p_bt_conformance)
install(TARGETS p2p_bt_trace RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# The reference pack is shared beside the checkout (shared/ next to the real source directory,
# or /work/shared); test/bt/conformance/pack is a copy of it, so that a clone alone runs the
# test. A missing pack skips the test, and fails it when CI is set.
get_filename_component(P2P_REAL_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
set(P2P_BT_CONFORMANCE_DEFAULT "")
foreach(candidate "${P2P_REAL_SOURCE_DIR}/../shared/conformance/bt" "/work/shared/conformance/bt"
                  "${P2P_REAL_SOURCE_DIR}/test/bt/conformance/pack")
  get_filename_component(candidate "${candidate}" ABSOLUTE)
  if(P2P_BT_CONFORMANCE_DEFAULT STREQUAL "" AND EXISTS "${candidate}/INDEX.tsv")
    set(P2P_BT_CONFORMANCE_DEFAULT "${candidate}")
  endif()
endforeach()
set(P2P_BT_CONFORMANCE_DIR "${P2P_BT_CONFORMANCE_DEFAULT}" CACHE PATH
  "The BehaviorTree.CPP conformance pack (INDEX.tsv, cases/, expected/)")
p2p_add_gtest(test_bt_conformance SOURCES test/bt/conformance/test_bt_conformance.cpp
  LIBS p2p_bt_conformance gtest_main)
if(TARGET test_bt_conformance)
  target_compile_definitions(test_bt_conformance PRIVATE
    P2P_BT_CONFORMANCE_DIR="${P2P_BT_CONFORMANCE_DIR}")
endif()
