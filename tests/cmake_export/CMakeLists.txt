# A downstream project, as a user would write it: find the installed package, link ompl_dqn::plugin.
cmake_minimum_required(VERSION 3.16)
project(ompl_dqn_downstream CXX)
find_package(ompl_dqn REQUIRED)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE ompl_dqn::plugin)
