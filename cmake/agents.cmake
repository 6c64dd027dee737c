# agents: chat-completions client, Descriptor/Planner/Generator, validation + repair pipeline.
find_package(CURL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

add_library(p2p_agents STATIC
  src/agents/agents.cpp
  src/agents/answer_check.cpp
  src/agents/catalog_text.cpp
  src/agents/chat_client.cpp
  src/agents/config.cpp
  src/agents/error.cpp
  src/agents/image.cpp
  src/agents/pipeline.cpp
  src/agents/prompts.cpp
  src/agents/report.cpp
  src/agents/subtree.cpp
  src/agents/tokens.cpp)
target_include_directories(p2p_agents SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(p2p_agents
  PUBLIC nlohmann_json::nlohmann_json opencv_core
  PRIVATE p2p_world CURL::libcurl opencv_imgproc opencv_imgcodecs PkgConfig::TINYXML2
          Threads::Threads)

p2p_add_gtest(test_agents_client
  SOURCES test/agents/test_chat_client.cpp test/agents/fake_server.cpp
  LIBS p2p_agents PkgConfig::CPP_HTTPLIB gtest_main)
p2p_add_gtest(test_agents_units
  SOURCES test/agents/test_agents_units.cpp
  LIBS p2p_agents gtest_main)

# The validator adapter over the behavior-tree engine.
add_library(p2p_agents_bt STATIC src/agents/bt_validator.cpp)
target_link_libraries(p2p_agents_bt PUBLIC p2p_agents p2p_bt)

p2p_add_gtest(test_agents_pipeline
  SOURCES test/agents/test_pipeline.cpp test/agents/fake_server.cpp
  LIBS p2p_agents_bt PkgConfig::CPP_HTTPLIB gtest_main)

# `p2p_agents` validates against the navigation leaves; the executable target has its own
# name because the library is p2p_agents.
add_executable(p2p_agents_command src/tools/agents_main.cpp)
set_target_properties(p2p_agents_command PROPERTIES OUTPUT_NAME p2p_agents)
target_link_libraries(p2p_agents_command p2p_agents_bt p2p_nav p2p_package opencv_imgcodecs)
install(TARGETS p2p_agents_command RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
