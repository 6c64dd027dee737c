# library: the library of verified patches (p2p_library): a SQLite file of patches that
# passed verification and reached their goal, looked up by scene signature before the agents.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)

add_library(p2p_library STATIC
  src/library/scene_signature.cpp
  src/library/patch_library.cpp)
target_link_libraries(p2p_library PUBLIC p2p_verify nlohmann_json::nlohmann_json PkgConfig::SQLITE3)

p2p_add_gtest(test_library SOURCES test/library/test_library.cpp LIBS p2p_library gtest_main)

p2p_add_benchmark(bench_library SOURCES bench/library/bench_library.cpp LIBS p2p_repair p2p_agents_bt)

# Headless runs with a library: the runner is declared after this module, and CMake resolves
# the target by name.
p2p_add_gtest(test_library_runs SOURCES test/library/test_library_runs.cpp test/agents/fake_server.cpp
  LIBS p2p_runner PkgConfig::CPP_HTTPLIB gtest_main)

add_executable(p2p_patches src/tools/patches_main.cpp)
target_link_libraries(p2p_patches p2p_library)
install(TARGETS p2p_patches RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

p2p_add_gtest(test_patches_command SOURCES test/tools/test_patches_command.cpp
  LIBS p2p_library gtest_main)
if(TARGET test_patches_command)
  add_dependencies(test_patches_command p2p_patches)
  target_compile_definitions(test_patches_command PRIVATE P2P_PATCHES="$<TARGET_FILE:p2p_patches>")
endif()
