# The EOG estimator. Sees only what the robot's software sees: no MuJoCo header here.
# Header-only wrench vocabulary shared with sim/ (estimator/spatial.h).
add_library(forcesim_spatial INTERFACE)
add_library(forcesim::spatial ALIAS forcesim_spatial)
forcesim_export(forcesim_spatial spatial)
target_link_libraries(forcesim_spatial INTERFACE Eigen3::Eigen)

add_library(forcesim_estimator
  robot_description.cc
  eog_model.cc
  eog_data.cc
  input_checks.cc
  low_pass_front_end.cc
  joint_trigonometry.cc
  kinematic_pass.cc
  wrench_pass.cc
  contact_least_squares.cc
  ft_prediction.cc
  adaptive_window_differentiator.cc
  whole_body_estimator.cc
  joint_space_inertia.cc
  contact_detector.cc
  jacobian_transpose.cc
  ft_offset_calibration.cc
  estimation_loop.cc
)
add_library(forcesim::estimator ALIAS forcesim_estimator)
forcesim_export(forcesim_estimator estimator)
target_include_directories(forcesim_estimator PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(forcesim_estimator PUBLIC Eigen3::Eigen PRIVATE ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 PkgConfig::TINYXML)
# glibc's vector sin and cos for the joint transforms (estimator/joint_trigonometry.h): its
# <math.h> declares them only under -ffast-math, given to that one loop.
# FORCESIM_PORTABLE_MATH=ON turns this and the x86-64-v3 clones (estimator/tick_clones.h) off:
# scalar sin and cos, baseline code, so that estimates do not depend on the processor's
# instruction set in their last bits (a slower tick: see benchmarks/README.md).
option(FORCESIM_PORTABLE_MATH "Estimator without libmvec sin/cos and x86-64-v3 clones" OFF)
if(FORCESIM_PORTABLE_MATH)
  target_compile_definitions(forcesim_estimator PUBLIC FORCESIM_PORTABLE_MATH)
elseif(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_NAME STREQUAL "Linux" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set_source_files_properties(joint_trigonometry.cc PROPERTIES COMPILE_OPTIONS "-ffast-math")
endif()
