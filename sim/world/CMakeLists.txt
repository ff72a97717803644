# The world the robot drives in: its physics settings, friction patches, terrain and
# obstacles (physics_config, terrain_config) and the terrain's height and normal
# (terrain_surface). Plain math.
add_library(wmr_world terrain_surface.cc)
add_library(wmr::world ALIAS wmr_world)
target_include_directories(wmr_world PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_world PUBLIC cxx_std_20)
target_link_libraries(wmr_world PRIVATE wmrsim_warnings)
