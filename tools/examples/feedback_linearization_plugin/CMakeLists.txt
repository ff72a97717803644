# An example controller plugin, built out of tree against an installed wmrsim:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<wmrsim prefix> && cmake --build build
# tools/dev/plugin_example does exactly that and checks scenarios/plugins/feedback_linearization.yaml.
cmake_minimum_required(VERSION 3.22)
project(feedback_linearization_plugin LANGUAGES CXX)

find_package(wmrsim REQUIRED)
add_library(feedback_linearization MODULE feedback_linearization.cc)
target_link_libraries(feedback_linearization PRIVATE wmrsim::controller_plugin)
target_compile_options(feedback_linearization PRIVATE -Wall -Wextra -Wpedantic -Wconversion)
