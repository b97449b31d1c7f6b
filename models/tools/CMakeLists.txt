# The MJCF generator: a URDF (+ generate.yaml) -> models/<robot>_mjcf/*.xml
add_library(forcesim_models_tools urdf_to_mjcf.cc link_poses.cc sole_box.cc standing_pose.cc)
add_library(forcesim::models_tools ALIAS forcesim_models_tools)
target_include_directories(forcesim_models_tools PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forcesim_models_tools PUBLIC forcesim::estimator PRIVATE forcesim::robot forcesim::mujoco
  tinyxml2::tinyxml2 yaml-cpp)

add_executable(forcesim_urdf_to_mjcf urdf_to_mjcf_main.cc)
target_link_libraries(forcesim_urdf_to_mjcf PRIVATE forcesim::models_tools CLI11::CLI11)

# `cmake --build build --target regenerate_mjcf` rewrites the committed MJCF files.
# Every robot: the thesis iCub, iCubGenova02, ergoCub SN001.
add_custom_target(regenerate_mjcf
  COMMAND forcesim_urdf_to_mjcf ${FORCESIM_MODELS_DIR}/icub_mjcf/generate.yaml
  COMMAND forcesim_urdf_to_mjcf ${FORCESIM_MODELS_DIR}/icub_genova02_mjcf/generate.yaml
  COMMAND forcesim_urdf_to_mjcf ${FORCESIM_MODELS_DIR}/ergocub_sn001_mjcf/generate.yaml
  DEPENDS forcesim_urdf_to_mjcf
  COMMENT "Regenerating models/*_mjcf from their URDFs")

# Renders models/icub_mjcf/icub.png: forcesim_render_picture models/icub_mjcf/scene.xml icub.png
add_executable(forcesim_render_picture render_picture_main.cc)
target_link_libraries(forcesim_render_picture PRIVATE forcesim::render CLI11::CLI11)
