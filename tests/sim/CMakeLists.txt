# sim/: one folder per library, one test per source with behaviour.
add_subdirectory(bullet)
add_subdirectory(drive)
add_subdirectory(execution)
add_subdirectory(io)
add_subdirectory(robot)
add_subdirectory(run)
add_subdirectory(scenario)
add_subdirectory(world)
