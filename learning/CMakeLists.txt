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
  src/KernelDispatch.cpp
  src/Kernels.cpp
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
# planner's headers (plugin/, learning/Policy.h) hold no Eigen type, and the exported targets carry no
# architecture flag: a program that includes only those builds with any flags. One that includes Mlp.h must
# compile with Eigen's alignment as the library was built (the default build: no -m flag; OMPL_DQN_NATIVE:
# -march=native); Mlp.h makes a mismatch a link error naming the alignment instead of a crash.
target_link_libraries(ompl_dqn_learning PUBLIC ompl_dqn::maps Eigen3::Eigen PRIVATE Boost::boost)
if(OMPL_DQN_NATIVE)
  target_compile_definitions(ompl_dqn_learning PRIVATE OMPL_DQN_KERNELS_NAME="native")
else()
  target_compile_definitions(ompl_dqn_learning PRIVATE OMPL_DQN_KERNELS_NAME="portable")
endif()
# The default build runs on any x86-64; its hot kernels (src/Kernels.h: the network's products, the ReLU's
# gradient, Adam) come again for AVX2 + FMA and for AVX-512, each in a shared library of its own, chosen at run
# time. Each its own library, symbols hidden and only its table exported (a version script): Eigen's templates
# instantiated for AVX2 or AVX-512 there are never merged with the portable library's by the linker.
function(ompl_dqn_kernels isa)
  set(target ompl_dqn_kernels_${isa})
  add_library(${target} SHARED src/Kernels.cpp)
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                             EXPORT_NAME kernels_${isa})
  # Eigen does an unaligned map's first elements (up to its address mod the vector width) one by one and the
  # rest in vectors; both must round alike, or a result would depend on where the heap put the matrix and the
  # same seed would no longer give the same model. So: no contraction to FMA outside Eigen's own kernels (set
  # on the source below, for every build of it), no approximate vector square root (EIGEN_FAST_MATH=0), and
  # every product on Eigen's GEMM or GEMV kernels, never its coefficient-wise path for small sizes.
  string(TOUPPER ${isa} ISA)
  target_compile_definitions(${target} PRIVATE OMPL_DQN_KERNELS_EXPORT=${target} OMPL_DQN_KERNELS_NAME="${isa}"
                                               EIGEN_FAST_MATH=0 EIGEN_GEMM_TO_COEFFBASED_THRESHOLD=1)
  target_compile_options(${target} PRIVATE ${ARGN})
  set(map ${CMAKE_CURRENT_BINARY_DIR}/${target}.map)
  file(WRITE ${map} "/* ${target} exports its table and nothing else. */\n{\n  global: ${target};\n  local: *;\n};\n")
  target_link_options(${target} PRIVATE "LINKER:--version-script=${map}")
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS ${map})
  target_link_libraries(${target} PRIVATE Eigen3::Eigen $<BUILD_INTERFACE:ompl_dqn_warnings>)
  install(TARGETS ${target} EXPORT ompl_dqnTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  target_link_libraries(ompl_dqn_learning PRIVATE ${target})
  target_compile_definitions(ompl_dqn_learning PRIVATE OMPL_DQN_${ISA}_KERNELS)
endfunction()
# Every build of the kernels: no FMA contraction (a vector body and its scalar tail round alike) and no errno
# from sqrt, so that Adam's square root vectorizes exactly.
set_source_files_properties(src/Kernels.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-math-errno")
if(NOT OMPL_DQN_NATIVE AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  ompl_dqn_kernels(avx2 -mavx2 -mfma)
  ompl_dqn_kernels(avx512 -mavx2 -mfma -mavx512f -mavx512cd -mavx512bw -mavx512dq -mavx512vl)
endif()
# The int8 forward pass's kernels (portable and AVX2) do the same IEEE operations in the same order: no fused
# multiply-add contraction, so that their outputs agree bit for bit on every build.
set_source_files_properties(src/QuantizedNetwork.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
