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
  src/GridSymmetry.cpp
  src/Hindsight.cpp
  src/MapMixture.cpp
  src/Mlp.cpp
  src/ModelFile.cpp
  src/NStepReturns.cpp
  src/ObservationEncoder.cpp
  src/Policy.cpp
  src/QuantizedNetwork.cpp
  src/Replay.cpp
  src/Rollout.cpp
  src/Screening.cpp
  src/Trainer.cpp
  src/TrainerConfig.cpp
  src/TrainingLog.cpp
  src/TrainingOptions.cpp
  src/WindowSearch.cpp)
# Eigen is public for the learner's own headers (Mlp.h, DqnAgent.h: the network's matrices); no OMPL here. The
# planner's headers (plugin/, learning/Policy.h) hold no Eigen type, so the exported targets carry no
# architecture flag: a program that includes only those builds with any flags. One that includes Mlp.h must
# compile with Eigen's alignment as the library was built (OMPL_DQN_NATIVE: -march=native); Mlp.h makes a
# mismatch a link error naming the alignment instead of a crash.
target_link_libraries(ompl_dqn_learning PUBLIC ompl_dqn::maps Eigen3::Eigen PRIVATE Boost::boost)
# The int8 forward pass's kernels (portable and AVX2) do the same IEEE operations in the same order: no fused
# multiply-add contraction, so that their outputs agree bit for bit on every build.
set_source_files_properties(src/QuantizedNetwork.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
