# sim/: everything between a scenario file and its outputs, one library per folder,
# each with the narrowest dependencies (README.md beside this file).
add_subdirectory(io)
add_subdirectory(plant)
add_subdirectory(run)
add_subdirectory(outputs)
add_subdirectory(robot)
add_subdirectory(drive)
add_subdirectory(world)
add_subdirectory(bullet)
add_subdirectory(scenario)
add_subdirectory(execution)

# Everything above, for the command line and the tests that drive whole runs.
add_library(wmr_sim INTERFACE)
add_library(wmr::sim ALIAS wmr_sim)
target_link_libraries(wmr_sim INTERFACE wmr::execution)
