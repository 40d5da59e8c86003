# Installs the build tree into a temporary prefix, then configures, builds and runs the downstream project and
# the example programs against it (with a small model trained by the installed ompl_dqn).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed: ${rc}")
  endif()
endfunction()
file(REMOVE_RECURSE "${WORK_DIR}")
run("install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix")
# The exported targets ask nothing of a user's compiler flags: no architecture flag travels with them (the
# downstream project and the examples below build with none).
file(GLOB_RECURSE exported "${WORK_DIR}/prefix/*/ompl_dqnTargets*.cmake")
if(NOT exported)
  message(FATAL_ERROR "no ompl_dqnTargets*.cmake was installed under ${WORK_DIR}/prefix")
endif()
foreach(f ${exported})
  file(READ "${f}" text)
  if(text MATCHES "-march|-mtune|-mavx|-msse")
    message(FATAL_ERROR "${f} exports an architecture flag: ${CMAKE_MATCH_0}")
  endif()
endforeach()
run("configuring the downstream project" ${CMAKE_COMMAND} -E env --unset=CXXFLAGS
    ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" "-DEXAMPLES_DIR=${EXAMPLES_DIR}")
run("building the downstream project" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")
run("the downstream program" "${WORK_DIR}/build/downstream")
run("training a small model with the installed tool" "${WORK_DIR}/prefix/bin/ompl_dqn" train --episodes 30
    --pool 10 --eval-every 0 --warmup 50 --buffer 500 --batch 16 --hidden 16,16 --output "${WORK_DIR}/tiny.model")
file(WRITE "${WORK_DIR}/room.map" "type octile\nheight 6\nwidth 8\nmap\n........\n..@@@...\n....@...\n....@...\n..@.....\n........\n")
run("the SimpleSetup example" "${WORK_DIR}/build/plan_with_dqn" "${WORK_DIR}/tiny.model" "${WORK_DIR}/room.map" 0 0 7 5)
run("the Benchmark example" "${WORK_DIR}/build/benchmark_dqn" "${WORK_DIR}/tiny.model" "${WORK_DIR}/room.map" 0 0 7 5
    "${WORK_DIR}/example.log")
run("reading the example's log" ompl_benchmark_statistics "${WORK_DIR}/example.log" -d "${WORK_DIR}/example.db")
# The shipped default model is installed, and the installed tool finds it beside itself without --model.
set(installed_model "${WORK_DIR}/prefix/share/ompl_dqn/models/default.model")
if(NOT EXISTS "${installed_model}")
  message(FATAL_ERROR "the default model was not installed to ${installed_model}")
endif()
run("inspecting the installed default model" "${WORK_DIR}/prefix/bin/ompl_dqn" inspect "${installed_model}")
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=OMPL_DQN_MODEL "${WORK_DIR}/prefix/bin/ompl_dqn" plan
                        --random 40 --seed 3 --fallback search
                RESULT_VARIABLE rc OUTPUT_VARIABLE said)
if(NOT rc EQUAL 0 OR NOT said MATCHES "model: ${installed_model}\n")
  message(FATAL_ERROR "the installed ompl_dqn plan did not use the installed default model (exit ${rc}):\n${said}")
endif()
