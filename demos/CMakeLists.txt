add_executable(ompl_dqn
  ompl_dqn/main.cpp
  ompl_dqn/Cli.cpp
  ompl_dqn/BenchmarkCommand.cpp
  ompl_dqn/ConvertCommand.cpp
  ompl_dqn/InfoCommand.cpp
  ompl_dqn/TrainCommand.cpp
  ompl_dqn/PlanCommand.cpp
  ompl_dqn/ReproduceCommand.cpp
  ompl_dqn/InspectCommand.cpp
  ompl_dqn/DefaultModel.cpp
  ompl_dqn/OutputFiles.cpp)
# The tool's charts, a library of their own so that tests/demos/FiguresTest.cpp checks their layout.
add_library(ompl_dqn_figures STATIC ompl_dqn/Figures.cpp)
target_include_directories(ompl_dqn_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ompl_dqn)
target_link_libraries(ompl_dqn_figures PUBLIC ompl_dqn::plugin PRIVATE PkgConfig::CAIRO ompl_dqn_warnings)
target_link_libraries(ompl_dqn PRIVATE ompl_dqn_figures ompl_dqn::plugin ompl_dqn::learning Boost::program_options PkgConfig::CAIRO ompl_dqn_warnings)
# Where DefaultModel.cpp looks for the shipped model (installed by the top-level CMakeLists.txt).
target_compile_definitions(ompl_dqn PRIVATE
  OMPL_DQN_INSTALL_DATADIR="${CMAKE_INSTALL_DATADIR}"
  OMPL_DQN_INSTALL_FULL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}"
  OMPL_DQN_BUILD_DIR="${PROJECT_BINARY_DIR}"
  OMPL_DQN_SOURCE_MODELS="${PROJECT_SOURCE_DIR}/models")
install(TARGETS ompl_dqn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Short programs that show drop-in use; tests/cmake_export builds them against the installed package too.
foreach(example plan_with_dqn benchmark_dqn)
  add_executable(${example} examples/${example}.cpp)
  target_link_libraries(${example} PRIVATE ompl_dqn::plugin)
endforeach()
