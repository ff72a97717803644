# The robot description: the URDF read and checked (urdf_document: xacro leftovers,
# Gazebo friction), its conventions and model (robot_model), meshes found and read
# (mesh_locator, mesh_file), a cache of loaded models, the payload and uncertainty the
# simulated robot carries, and xacro expanded in-process (xacro_expression evaluates
# ${...}, xacro_expander walks the document). No Bullet: the renderer uses it too.
add_library(wmr_robot
  mesh_file.cc
  mesh_locator.cc
  robot_model.cc
  robot_model_cache.cc
  urdf_document.cc
  xacro_expander.cc
  xacro_expression.cc)
add_library(wmr::robot ALIAS wmr_robot)
target_link_libraries(wmr_robot
  PUBLIC wmr::io PkgConfig::URDFDOM Eigen3::Eigen
  PRIVATE PkgConfig::TINYXML2 PkgConfig::ASSIMP yaml-cpp wmrsim_warnings)
