# Off-screen rendering: OSMesa context, scene from URDF visuals, PNG frames and MP4 video.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
# stb_image (Debian libstb-dev), header-only: texture_image.cc compiles its decoder.
find_path(STB_IMAGE_INCLUDE_DIR stb/stb_image.h REQUIRED)

add_library(wmr_render
  camera.cc
  frame_recorder.cc
  frame_schedule.cc
  ground_trail.cc
  mesh_loader.cc
  osmesa_context.cc
  png_writer.cc
  robot_visuals.cc
  scene_renderer.cc
  text_painter.cc
  texture_image.cc
  triangle_mesh.cc
  video_encoder.cc
  view_scale.cc)
add_library(wmr::render ALIAS wmr_render)
target_include_directories(wmr_render PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_render PUBLIC cxx_std_20)
find_package(Threads REQUIRED)
target_link_libraries(wmr_render
  PUBLIC wmr::sim
  PRIVATE PkgConfig::OSMESA PkgConfig::ASSIMP PkgConfig::FREETYPE PkgConfig::FONTCONFIG
          PkgConfig::LIBPNG PkgConfig::FFMPEG Threads::Threads wmrsim_warnings)
