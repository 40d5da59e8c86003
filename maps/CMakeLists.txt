add_library(ompl_dqn_maps
  src/AtomicFile.cpp
  src/Errors.cpp
  src/GridSearch.cpp
  src/GridSegment.cpp
  src/Image.cpp
  src/MapFile.cpp
  src/MovingAI.cpp
  src/OccupancyGrid.cpp
  src/OctoMapProjection.cpp
  src/OmplGridText.cpp
  src/RandomWorld.cpp
  src/Render.cpp
  src/RosMap.cpp)
add_library(ompl_dqn::maps ALIAS ompl_dqn_maps)
set_target_properties(ompl_dqn_maps PROPERTIES EXPORT_NAME maps OUTPUT_NAME ompl_dqn_maps)
target_include_directories(ompl_dqn_maps PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(ompl_dqn_maps PUBLIC cxx_std_17)
# OctoMap, yaml-cpp and cairo are implementation details: none of their types is in a public header.
target_include_directories(ompl_dqn_maps SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(ompl_dqn_maps PRIVATE ${OCTOMAP_LIBRARIES} yaml-cpp PkgConfig::CAIRO
                                            $<BUILD_INTERFACE:ompl_dqn_warnings>)

install(TARGETS ompl_dqn_maps EXPORT ompl_dqnTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
