add_library(ompl_dqn_plugin
  src/GridBenchmark.cpp
  src/GridMotionValidator.cpp
  src/GridPlanners.cpp
  src/GridSearchPlanner.cpp
  src/GridSetup.cpp
  src/GridStateValidityChecker.cpp
  src/PlannerFactory.cpp)
add_library(ompl_dqn::plugin ALIAS ompl_dqn_plugin)
set_target_properties(ompl_dqn_plugin PROPERTIES EXPORT_NAME plugin OUTPUT_NAME ompl_dqn_plugin)
target_include_directories(ompl_dqn_plugin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ompl_dqn_plugin PUBLIC ompl_dqn::maps ompl::ompl PRIVATE $<BUILD_INTERFACE:ompl_dqn_warnings>)

install(TARGETS ompl_dqn_plugin EXPORT ompl_dqnTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
