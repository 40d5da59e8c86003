ompl_dqn_library(learning
  src/Checkpoint.cpp
  src/DqnAgent.cpp
  src/EpisodeSource.cpp
  src/Evaluation.cpp
  src/ExactCost.cpp
  src/Experiment.cpp
  src/ExperimentReport.cpp
  src/ExperimentSchedule.cpp
  src/GridMdp.cpp
  src/Hindsight.cpp
  src/MapMixture.cpp
  src/Mlp.cpp
  src/ModelFile.cpp
  src/NStepReturns.cpp
  src/ObservationEncoder.cpp
  src/Policy.cpp
  src/Replay.cpp
  src/Rollout.cpp
  src/Screening.cpp
  src/Trainer.cpp
  src/TrainerConfig.cpp
  src/TrainingLog.cpp
  src/TrainingOptions.cpp
  src/WindowSearch.cpp)
# Eigen is public (the network's matrices are in the headers); no OMPL here. Users of the installed package
# compile with the same architecture flags, so that Eigen's vectorisation and alignment agree.
target_link_libraries(ompl_dqn_learning PUBLIC ompl_dqn::maps Eigen3::Eigen PRIVATE Boost::boost)
target_compile_options(ompl_dqn_learning INTERFACE $<INSTALL_INTERFACE:${OMPL_DQN_ARCH_FLAGS}>)
