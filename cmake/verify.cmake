# verify: shadow rollouts of a candidate patch in perturbed copies of the perceived world
# before it drives (p2p_verify), with the search of its numeric ports.
add_library(p2p_verify STATIC
  src/verify/perceived_world.cpp
  src/verify/world_copies.cpp
  src/verify/unseen_traffic.cpp
  src/verify/rollout.cpp
  src/verify/verdict.cpp
  src/verify/port_search.cpp
  src/verify/verification_report.cpp
  src/verify/text_format.cpp
  src/verify/verifier.cpp)
target_link_libraries(p2p_verify PUBLIC p2p_nav_in_process nlohmann_json::nlohmann_json PkgConfig::TINYXML2
                      Threads::Threads)

p2p_add_gtest(test_verify SOURCES test/verify/test_verify.cpp LIBS p2p_verify gtest_main)

p2p_add_benchmark(bench_verify SOURCES bench/verify/bench_verify.cpp LIBS p2p_verify)
