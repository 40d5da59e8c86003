# A downstream project, as a user would write it: find the installed package, link ompl_dqn::plugin.
cmake_minimum_required(VERSION 3.16)
project(ompl_dqn_downstream CXX)
find_package(ompl_dqn REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE ompl_dqn::plugin)
# The example programs of demos/examples, built exactly as a user's project would build them.
foreach(example plan_with_dqn benchmark_dqn)
  add_executable(${example} ${EXAMPLES_DIR}/${example}.cpp)
  target_link_libraries(${example} PRIVATE ompl_dqn::plugin)
endforeach()
