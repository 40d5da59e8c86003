include(GoogleTest)
find_package(SQLite3 REQUIRED)

function(ompl_dqn_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ompl_dqn::plugin GTest::gtest_main ompl_dqn_warnings)
  target_compile_definitions(${name} PRIVATE OMPL_DQN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

ompl_dqn_test(test_maps
  maps/OccupancyGridTest.cpp
  maps/GridSearchTest.cpp
  maps/GridSegmentTest.cpp
  maps/RandomWorldTest.cpp
  maps/FormatsTest.cpp
  maps/OctoMapProjectionTest.cpp)
target_include_directories(test_maps SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(test_maps PRIVATE ${OCTOMAP_LIBRARIES} PkgConfig::CAIRO)

ompl_dqn_test(test_learning
  learning/GridMdpTest.cpp
  learning/ModelFileTest.cpp
  learning/NetworkTest.cpp
  learning/RolloutTest.cpp
  learning/ScreeningTest.cpp
  learning/TrainerTest.cpp
  learning/ValueIterationTest.cpp)
target_link_libraries(test_learning PRIVATE ompl_dqn::learning)

ompl_dqn_test(test_plugin
  plugin/GridSetupTest.cpp
  plugin/GridPlannersTest.cpp
  plugin/GridBenchmarkTest.cpp
  plugin/RolloutPlannersTest.cpp)
target_link_libraries(test_plugin PRIVATE SQLite::SQLite3)

if(OMPL_DQN_BUILD_DEMOS)
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/cli_test.sh $<TARGET_FILE:ompl_dqn>)
endif()

if(OMPL_DQN_BUILD_DEMOS)
  # A downstream project finds the installed package and links ompl_dqn::plugin.
  add_test(NAME cmake_export
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake_export
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_export_work -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/demos/examples
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export/run.cmake)
endif()
