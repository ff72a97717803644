# Off-screen rendering: OSMesa context, scene from URDF visuals, PNG frames and MP4 video.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
# libdeflate compresses the frames (png_writer.cc); libpng reads PNGs back for tests and tools.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# stb_image (Debian libstb-dev), header-only: texture_image.cc compiles its decoder.
find_path(STB_IMAGE_INCLUDE_DIR stb/stb_image.h REQUIRED)
# meshoptimizer (Debian libmeshoptimizer-dev) simplifies heavy visual meshes at load
# (mesh_simplification.cc); only the render module links it.
find_package(meshoptimizer REQUIRED)

add_library(wmr_render
  camera.cc
  run_renderer.cc
  frame_schedule.cc
  ground_trail.cc
  mesh_loader.cc
  mesh_simplification.cc
  osmesa_context.cc
  png_writer.cc
  robot_visuals.cc
  scene_renderer.cc
  text_painter.cc
  texture_image.cc
  triangle_mesh.cc
  video_encoder.cc
  view_scale.cc
  world_shapes.cc)
add_library(wmr::render ALIAS wmr_render)
target_include_directories(wmr_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_render PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(wmr_render
  PUBLIC wmr::sim
  PRIVATE PkgConfig::OSMESA PkgConfig::ASSIMP PkgConfig::FREETYPE PkgConfig::FONTCONFIG
          PkgConfig::LIBPNG PkgConfig::LIBDEFLATE PkgConfig::FFMPEG meshoptimizer::meshoptimizer
          Threads::Threads wmrsim_warnings)

# The render module, wmrsim-render.so (render/frame_recording.h): everything above and
# the libraries it needs, loaded by `wmrsim` with dlopen only when a run asks for frames
# or video, from the folder of the wmrsim executable (build tree and bin/ alike). It
# shares wmrsim's own libraries with the executable (in a static build its copies stay
# private: --exclude-libs); render_module.cc's entry point is its only export.
add_library(wmrsim_render_module MODULE render_module.cc)
target_link_libraries(wmrsim_render_module PRIVATE wmr::render wmrsim_warnings)
target_link_options(wmrsim_render_module PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(wmrsim_render_module PROPERTIES
  PREFIX ""
  OUTPUT_NAME wmrsim-render
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tools)
install(TARGETS wmrsim_render_module LIBRARY DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
