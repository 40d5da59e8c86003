# ompl_dqn_library(NAME SOURCES...): the library ompl_dqn_NAME, aliased and exported as ompl_dqn::NAME, with its
# public headers under NAME/include, installed with the package.
function(ompl_dqn_library name)
  set(target ompl_dqn_${name})
  add_library(${target} ${ARGN})
  add_library(ompl_dqn::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:ompl_dqn_warnings>)
  install(TARGETS ${target} EXPORT ompl_dqnTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
