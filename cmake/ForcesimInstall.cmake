# forcesim_export(<target> <name>): the target's headers from the source tree in the build and
# from <prefix>/include/icub_forcesim once installed, and the target exported as
# icub_forcesim::<name> (install rules: the top-level CMakeLists.txt).
include(GNUInstallDirs)
set(FORCESIM_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/icub_forcesim)
set_property(GLOBAL PROPERTY FORCESIM_EXPORTED_TARGETS "")

function(forcesim_export target name)
  get_target_property(type ${target} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  target_include_directories(${target} ${scope}
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${FORCESIM_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY FORCESIM_EXPORTED_TARGETS ${target})
endfunction()
