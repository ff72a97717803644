# Benchmarks: programs that print figures, never timed tests.
add_executable(physics_benchmark physics_benchmark.cc)
target_link_libraries(physics_benchmark PRIVATE wmr::sim wmrsim_warnings)
target_compile_definitions(physics_benchmark PRIVATE WMRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Off-screen rendering speed and its cost on a 60 s run (render/README.md).
add_executable(render_benchmark render_benchmark.cc)
target_link_libraries(render_benchmark PRIVATE wmr::render wmrsim_warnings)
target_compile_definitions(render_benchmark PRIVATE WMRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
