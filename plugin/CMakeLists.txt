ompl_dqn_library(plugin
  src/DQNPlanner.cpp
  src/GridBenchmark.cpp
  src/GridGreedy.cpp
  src/GridWindow.cpp
  src/GridMotionValidator.cpp
  src/GridPlanners.cpp
  src/GridSearchPlanner.cpp
  src/GridSetup.cpp
  src/GridStateValidityChecker.cpp
  src/PlannerFactory.cpp
  src/RolloutPlanner.cpp
  src/RunProgram.cpp
  src/SamplingSeed.cpp
  src/SolveTimer.cpp)
target_link_libraries(ompl_dqn_plugin PUBLIC ompl_dqn::learning ompl::ompl)
