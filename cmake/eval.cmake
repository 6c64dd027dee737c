# eval: the scenario suite evaluator p2p_eval: scene generation, worker processes running
# p2p_run_scenario, results, summaries (pass rates, Table I, driving scores) and plots.
add_library(p2p_eval STATIC
  src/eval/diff.cpp
  src/eval/lane_and_angle_scenes.cpp
  src/eval/road_layout_scenes.cpp
  src/eval/road_user_scenes.cpp
  src/eval/bend_and_stagger_scenes.cpp
  src/eval/scene_builder.cpp
  src/eval/library_summary.cpp
  src/eval/scene_generator.cpp
  src/eval/scores.cpp
  src/eval/summary.cpp
  src/eval/plots.cpp
  src/eval/report_html.cpp
  src/eval/suite.cpp)
target_link_libraries(p2p_eval PUBLIC p2p_runner PRIVATE opencv_imgcodecs opencv_imgproc PkgConfig::TINYXML2)

add_executable(p2p_eval_main src/tools/eval_main.cpp)
set_target_properties(p2p_eval_main PROPERTIES OUTPUT_NAME p2p_eval)
target_link_libraries(p2p_eval_main p2p_eval)
add_dependencies(p2p_eval_main p2p_run_scenario)
install(TARGETS p2p_eval_main RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

p2p_add_gtest(test_eval SOURCES test/eval/test_scores.cpp test/eval/test_scene_generator.cpp
  test/eval/test_suite.cpp test/eval/test_diff.cpp test/eval/test_report_html.cpp LIBS p2p_eval
  opencv_imgproc gtest_main)
if(TARGET test_eval)
  add_dependencies(test_eval p2p_run_scenario p2p_eval_main)
  target_compile_definitions(test_eval PRIVATE P2P_RUN_SCENARIO="$<TARGET_FILE:p2p_run_scenario>"
                             P2P_EVAL="$<TARGET_FILE:p2p_eval_main>")
endif()

# The CI subset of the scenario suite in both modes, through p2p_eval, as one xunit file that
# catkin_test_results counts: a scenario whose outcome differs from its `expect` fails it.
# The log then shows what changed against the committed results (test/eval/ci_subset_results,
# written by `p2p_eval test/eval/ci_subset.txt --out test/eval/ci_subset_results`), so that a
# change of behaviour shows in review.
# catkin's run_tests.py takes the command as one string, as for its gtests.
if(CATKIN_ENABLE_TESTING)
  set(P2P_EVAL_CI_XUNIT ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/eval-ci_subset.xml)
  catkin_run_tests_target(eval ci_subset eval-ci_subset.xml
    COMMAND "$<TARGET_FILE:p2p_eval_main> ${CMAKE_CURRENT_SOURCE_DIR}/test/eval/ci_subset.txt --jobs 2 --out ${CMAKE_BINARY_DIR}/eval_ci_subset --junit ${P2P_EVAL_CI_XUNIT} --compare ${CMAKE_CURRENT_SOURCE_DIR}/test/eval/ci_subset_results"
    DEPENDENCIES p2p_eval_main p2p_run_scenario)

  # The screen audit: the whole suite's agentic runs, each patch also verified without the
  # screen; a verification that decides otherwise there, or chooses another setting, fails its
  # run (docs/verification.md).
  set(P2P_EVAL_AUDIT_XUNIT ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/eval-screen_audit.xml)
  catkin_run_tests_target(eval screen_audit eval-screen_audit.xml
    COMMAND "$<TARGET_FILE:p2p_eval_main> ${CMAKE_CURRENT_SOURCE_DIR}/config/scenarios --modes agentic --audit-screen --jobs 2 --out ${CMAKE_BINARY_DIR}/eval_screen_audit --junit ${P2P_EVAL_AUDIT_XUNIT}"
    DEPENDENCIES p2p_eval_main p2p_run_scenario)
endif()
