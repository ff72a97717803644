# sim/: one folder per library, one test per source with behaviour.
add_subdirectory(bullet)
add_subdirectory(execution)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(scenario)
