add_library(ompl_dqn_learning
  src/DqnAgent.cpp
  src/GridMdp.cpp
  src/Mlp.cpp
  src/ModelFile.cpp
  src/NStepReturns.cpp
  src/ObservationEncoder.cpp
  src/Replay.cpp
  src/Screening.cpp
  src/Trainer.cpp)
add_library(ompl_dqn::learning ALIAS ompl_dqn_learning)
set_target_properties(ompl_dqn_learning PROPERTIES EXPORT_NAME learning OUTPUT_NAME ompl_dqn_learning)
target_include_directories(ompl_dqn_learning PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Eigen is public (the network's matrices are in the headers); no OMPL here.
target_link_libraries(ompl_dqn_learning PUBLIC ompl_dqn::maps Eigen3::Eigen PRIVATE Boost::boost
                                               $<BUILD_INTERFACE:ompl_dqn_warnings>)
target_compile_options(ompl_dqn_learning INTERFACE $<INSTALL_INTERFACE:${OMPL_DQN_ARCH_FLAGS}>)

install(TARGETS ompl_dqn_learning EXPORT ompl_dqnTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
