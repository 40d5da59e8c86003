include(GoogleTest)
find_package(SQLite3 REQUIRED)

# Under the sanitizers, fontconfig's process-lifetime caches (via cairo's text) are not leaks of ours.
set(OMPL_DQN_TEST_ENV "")
if(OMPL_DQN_SANITIZE)
  set(OMPL_DQN_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

function(ompl_dqn_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ompl_dqn::plugin GTest::gtest_main ompl_dqn_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${OMPL_DQN_TEST_ENV}")
endfunction()

ompl_dqn_test(test_maps
  maps/AtomicFileTest.cpp
  maps/OccupancyGridTest.cpp
  maps/GridSearchTest.cpp
  maps/GridSegmentTest.cpp
  maps/RandomWorldTest.cpp
  maps/FormatsTest.cpp
  maps/OctoMapProjectionTest.cpp
  maps/HostileInputTest.cpp
  maps/MapFamiliesTest.cpp
  maps/RenderTest.cpp)
target_include_directories(test_maps SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(test_maps PRIVATE ${OCTOMAP_LIBRARIES} PkgConfig::CAIRO)

ompl_dqn_test(test_learning
  learning/CanonicalFrameTest.cpp
  learning/ExactCostTest.cpp
  learning/ExperimentTest.cpp
  learning/GridMdpTest.cpp
  learning/KernelsTest.cpp
  learning/MapMixtureTest.cpp
  learning/ModelFileTest.cpp
  learning/NetworkTest.cpp
  learning/QuantizedNetworkTest.cpp
  learning/RolloutTest.cpp
  learning/ScreeningTest.cpp
  learning/TrainerTest.cpp
  learning/WindowPriorTest.cpp
  learning/WindowSearchTest.cpp
  learning/ValueIterationTest.cpp)
target_link_libraries(test_learning PRIVATE ompl_dqn::learning)
target_compile_definitions(test_learning PRIVATE OMPL_DQN_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/models/default.model")

ompl_dqn_test(test_plugin
  plugin/GridSetupTest.cpp
  plugin/GridPlannersTest.cpp
  plugin/GridWindowTest.cpp
  plugin/CanonicalPlannerTest.cpp
  plugin/GridBenchmarkTest.cpp
  plugin/RolloutPlannersTest.cpp
  plugin/RunProgramTest.cpp
  plugin/SamplingSeedTest.cpp
  plugin/ShippedModelTest.cpp
  plugin/SolveTimerTest.cpp)
target_link_libraries(test_plugin PRIVATE SQLite::SQLite3)

# Every OMPL planner by name. OMPL 1.5's LazyPRM and OrderedInfSampler (InformedRRT*/SORRT*) leak states;
# under the sanitizers this test unwinds malloc stacks fully (libompl has no frame pointers), so that
# tests/lsan.supp names those two OMPL functions, and nothing of ours, as the leaks to ignore.
add_executable(test_planner_factory plugin/PlannerFactoryTest.cpp)
target_link_libraries(test_planner_factory PRIVATE ompl_dqn::plugin GTest::gtest_main ompl_dqn_warnings)
set(planner_factory_env "${OMPL_DQN_TEST_ENV}")
if(OMPL_DQN_SANITIZE)
  # One variable: gtest_discover_tests does not pass a list of them through.
  set(planner_factory_env "${OMPL_DQN_TEST_ENV}:fast_unwind_on_malloc=0")
endif()
gtest_discover_tests(test_planner_factory DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "${planner_factory_env}")
target_compile_definitions(test_plugin PRIVATE OMPL_DQN_SOURCE_MODEL="${PROJECT_SOURCE_DIR}/models/default.model"
                                               OMPL_DQN_SOURCE_FAST_MODEL="${PROJECT_SOURCE_DIR}/models/fast.model")

# The fuzz targets' seed corpus and past findings, replayed without libFuzzer (tests/fuzz/ReplayMain.cpp).
foreach(target octomap ros_map movingai ompl_grid_text pnm model checkpoint)
  add_executable(fuzz_replay_${target} fuzz/fuzz_${target}.cpp fuzz/ReplayMain.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE ompl_dqn::learning ompl_dqn_warnings Boost::boost)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target})
  endif()
  add_test(NAME fuzz_replay_${target} COMMAND fuzz_replay_${target} ${inputs})
  set_tests_properties(fuzz_replay_${target} PROPERTIES ENVIRONMENT "${OMPL_DQN_TEST_ENV}" TIMEOUT 120)
endforeach()

if(OMPL_DQN_BUILD_DEMOS)
  ompl_dqn_test(test_figures demos/FiguresTest.cpp)
  target_link_libraries(test_figures PRIVATE ompl_dqn_figures)
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/cli_test.sh $<TARGET_FILE:ompl_dqn>)
  set_tests_properties(cli PROPERTIES ENVIRONMENT "${OMPL_DQN_TEST_ENV}")
  add_test(NAME benchmark_shards_merge_into_one_database
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/shard_merge_test.sh $<TARGET_FILE:ompl_dqn>)
  set_tests_properties(benchmark_shards_merge_into_one_database PROPERTIES ENVIRONMENT "${OMPL_DQN_TEST_ENV}")
  add_test(NAME interrupt COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/interrupt_test.sh $<TARGET_FILE:ompl_dqn>)
  add_test(NAME crafted_checkpoints_refused_on_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/checkpoint_test.sh $<TARGET_FILE:ompl_dqn>
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
  set_tests_properties(crafted_checkpoints_refused_on_resume PROPERTIES ENVIRONMENT "${OMPL_DQN_TEST_ENV}")
  set_tests_properties(interrupt PROPERTIES ENVIRONMENT "${OMPL_DQN_TEST_ENV}")
  # Under the sanitizers (10-20 x slower) the two reproduce tests train and test at a smaller scale: the same
  # runs, files and tables, fewer episodes and maps (REPRODUCE_TEST_SCALE=small in their scripts).
  set(reproduce_env "${OMPL_DQN_TEST_ENV}")
  if(OMPL_DQN_SANITIZE)
    list(APPEND reproduce_env "REPRODUCE_TEST_SCALE=small")
  endif()
  add_test(NAME reproduce_quick COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/reproduce_test.sh $<TARGET_FILE:ompl_dqn>)
  set_tests_properties(reproduce_quick PROPERTIES ENVIRONMENT "${reproduce_env}")
  add_test(NAME reproduce_general_setting_and_its_ablations
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/reproduce_general_test.sh $<TARGET_FILE:ompl_dqn>)
  set_tests_properties(reproduce_general_setting_and_its_ablations PROPERTIES ENVIRONMENT "${reproduce_env}")
endif()

if(OMPL_DQN_BUILD_DEMOS AND NOT OMPL_DQN_SANITIZE AND NOT OMPL_DQN_NATIVE)
  # valgrind runs the default build (an OMPL_DQN_NATIVE build may use instructions valgrind lacks, AVX-512);
  # skipped, exit 77, where valgrind is missing. Not under the sanitizers, which valgrind does not run.
  add_test(NAME callgrind_runs_on_the_default_build
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demos/callgrind_test.sh $<TARGET_FILE:ompl_dqn>)
  set_tests_properties(callgrind_runs_on_the_default_build PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

if(OMPL_DQN_BUILD_DEMOS AND NOT OMPL_DQN_SANITIZE)
  # A downstream project finds the installed package and links ompl_dqn::plugin.
  add_test(NAME cmake_export
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cmake_export
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_export_work -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/demos/examples
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export/run.cmake)
endif()

if(OMPL_DQN_BUILD_DEMOS AND NOT OMPL_DQN_SANITIZE)
  # scripts/slurm/ on a one-node Slurm cluster it brings up on localhost (as root; skipped, exit 77, where the
  # tools are missing or the daemons do not start). Not in the sanitized build: what it adds to the suite is
  # the scripts and the cluster, which the sanitizers do not instrument; the C++ it runs (reproduce shards and
  # their collecting run, benchmark shards merged) runs under them in reproduce_quick and cli.
  add_test(NAME slurm_scale_out
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:ompl_dqn>
                   ${PROJECT_SOURCE_DIR}/scripts/slurm)
  set_tests_properties(slurm_scale_out PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
