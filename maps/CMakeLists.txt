ompl_dqn_library(maps
  src/AtomicFile.cpp
  src/CellFrame.cpp
  src/FileInput.cpp
  src/Errors.cpp
  src/GridLimits.cpp
  src/GridSearch.cpp
  src/GridSegment.cpp
  src/Image.cpp
  src/MapFamilies.cpp
  src/MapFile.cpp
  src/MovingAI.cpp
  src/OccupancyGrid.cpp
  src/OctoMapProjection.cpp
  src/OmplGridText.cpp
  src/Random.cpp
  src/RandomWorld.cpp
  src/Render.cpp
  src/RosMap.cpp)
# OctoMap, yaml-cpp and cairo are implementation details: none of their types is in a public header.
target_include_directories(ompl_dqn_maps SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(ompl_dqn_maps PRIVATE ${OCTOMAP_LIBRARIES} yaml-cpp PkgConfig::CAIRO)
