# Speed is measured here, never asserted in tests. Run: build/bench/ompl_dqn_bench
add_executable(ompl_dqn_bench GridSearchBench.cpp LearningBench.cpp ValidityBench.cpp OctoMapBench.cpp)
target_link_libraries(ompl_dqn_bench PRIVATE ompl_dqn::plugin ompl_dqn::learning benchmark::benchmark benchmark::benchmark_main
                                             ompl_dqn_warnings)
# The shipped model, for the planner's step (PlannerStep/shipped_model).
target_compile_definitions(ompl_dqn_bench PRIVATE OMPL_DQN_SHIPPED_MODEL="${PROJECT_SOURCE_DIR}/models/default.model"
                                                 OMPL_DQN_SHIPPED_FAST_MODEL="${PROJECT_SOURCE_DIR}/models/fast.model")

# The planners under stress (time limits, memory, solve/clear, threads): build/bench/ompl_dqn_stress
add_executable(ompl_dqn_stress PlannerStress.cpp)
target_link_libraries(ompl_dqn_stress PRIVATE ompl_dqn::plugin ompl_dqn::learning ompl_dqn_warnings)

# The complete mode (the rollout's fallback) against GridAStar: length ratios and expansions.
add_executable(ompl_dqn_fallback FallbackMeasure.cpp)
target_link_libraries(ompl_dqn_fallback PRIVATE ompl_dqn::learning ompl_dqn_warnings)

# The non-learned controls (GridGreedy, GridWindow) on paper worlds: success and length.
add_executable(ompl_dqn_controls ControlsMeasure.cpp)
target_link_libraries(ompl_dqn_controls PRIVATE ompl_dqn::learning ompl_dqn_warnings)

# A model against the controls on the learned planner's targets (paper protocol, generated families, octant
# balance, fallback length): build/bench/ompl_dqn_targets --model FILE [--maps N]
add_executable(ompl_dqn_targets TargetsMeasure.cpp)
target_link_libraries(ompl_dqn_targets PRIVATE ompl_dqn::learning ompl_dqn_warnings)
