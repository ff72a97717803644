# The Plant interface and the paper's kinematic plant.
add_library(wmr_plant kinematic_plant.cc)
add_library(wmr::plant ALIAS wmr_plant)
target_include_directories(wmr_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr_plant PUBLIC wmr::controller PRIVATE wmrsim_warnings)
