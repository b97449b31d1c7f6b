# Controllers: see only measurements, estimates, references and their own nominal parameters;
# return actuator commands. Every control law is one file here that registers itself (see
# control_law.h), so the folder's files are the library and it is linked whole: a law that no
# other code names must still register. The motor boards' pieces are board/.
add_subdirectory(board)
file(GLOB FORCESIM_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(forcesim_controllers STATIC ${FORCESIM_CONTROLLER_SOURCES})
forcesim_export(forcesim_controllers control_laws)
target_link_libraries(forcesim_controllers PUBLIC Eigen3::Eigen forcesim::sensors forcesim::board forcesim::estimator)
add_library(forcesim_controllers_whole INTERFACE)
target_link_libraries(forcesim_controllers_whole INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,forcesim_controllers>")
add_library(forcesim::controllers ALIAS forcesim_controllers_whole)
set_target_properties(forcesim_controllers_whole PROPERTIES EXPORT_NAME controllers)
set_property(GLOBAL APPEND PROPERTY FORCESIM_EXPORTED_TARGETS forcesim_controllers_whole)
