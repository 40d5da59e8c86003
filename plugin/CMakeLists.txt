ompl_dqn_library(plugin
  src/GridBenchmark.cpp
  src/GridMotionValidator.cpp
  src/GridPlanners.cpp
  src/GridSearchPlanner.cpp
  src/GridSetup.cpp
  src/GridStateValidityChecker.cpp
  src/PlannerFactory.cpp)
target_link_libraries(ompl_dqn_plugin PUBLIC ompl_dqn::maps ompl::ompl)
