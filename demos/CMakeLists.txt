add_executable(ompl_dqn
  ompl_dqn/main.cpp
  ompl_dqn/Cli.cpp
  ompl_dqn/BenchmarkCommand.cpp
  ompl_dqn/ConvertCommand.cpp
  ompl_dqn/TrainCommand.cpp
  ompl_dqn/PlanCommand.cpp
  ompl_dqn/ReproduceCommand.cpp
  ompl_dqn/InspectCommand.cpp
  ompl_dqn/OutputFiles.cpp
  ompl_dqn/Figures.cpp)
target_link_libraries(ompl_dqn PRIVATE ompl_dqn::plugin ompl_dqn::learning Boost::program_options PkgConfig::CAIRO ompl_dqn_warnings)
install(TARGETS ompl_dqn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Short programs that show drop-in use; tests/cmake_export builds them against the installed package too.
foreach(example plan_with_dqn benchmark_dqn)
  add_executable(${example} examples/${example}.cpp)
  target_link_libraries(${example} PRIVATE ompl_dqn::plugin)
endforeach()
