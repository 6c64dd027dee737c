# package: where the headless tools find the package's files (config/, prompts/, trees/):
# its source folder, compiled in here alone, or the folder of their --package-root.
add_library(p2p_package STATIC src/package/package_root.cpp)
target_compile_definitions(p2p_package PRIVATE P2P_PACKAGE_ROOT="${CMAKE_CURRENT_SOURCE_DIR}")

p2p_add_gtest(test_package_root SOURCES test/package/test_package_root.cpp
  LIBS p2p_package gtest_main)
