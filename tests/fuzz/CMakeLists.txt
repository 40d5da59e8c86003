# libFuzzer targets, one per reader (clang only; configure with OMPL_DQN_BUILD_FUZZERS=ON, see
# scripts/fuzz.sh). Each links the library it fuzzes with libFuzzer, ASan and UBSan.
foreach(target fuzz_octomap fuzz_ros_map fuzz_movingai fuzz_ompl_grid_text fuzz_pnm)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ompl_dqn::maps)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_executable(fuzz_model fuzz_model.cpp)
target_link_libraries(fuzz_model PRIVATE ompl_dqn::learning)
target_link_options(fuzz_model PRIVATE -fsanitize=fuzzer)
add_executable(fuzz_checkpoint fuzz_checkpoint.cpp)
target_link_libraries(fuzz_checkpoint PRIVATE ompl_dqn::learning Boost::boost)
target_link_options(fuzz_checkpoint PRIVATE -fsanitize=fuzzer)
