#pragma once
// Shared set-up of the render tests: the paper robot on a short kinematic circle.

#include <cstdlib>
#include <filesystem>

#include "render/rgb_image.h"
#include "render/scene_renderer.h"
#include "sim/scenario/scenario_loader.h"

namespace wmr::testing {

inline Scenario short_circle_scenario(double duration, CameraMode camera, int width, int height) {
  ScenarioLoadOptions options;
  options.mode_override = PlantMode::kKinematic;
  Scenario scenario = load_scenario(
      std::filesystem::path(WMRSIM_SOURCE_DIR) / "scenarios" / "paper_circle.yaml", options);
  scenario.duration = duration;
  scenario.expect.clear();  // the thresholds are for the full run
  scenario.render.camera = camera;
  scenario.render.width = width;
  scenario.render.height = height;
  scenario.render.fps = 30.0;
  return scenario;
}

/// |a - b| per channel at most `tolerance`.
inline bool near_colour(const std::uint8_t* pixel, Rgb8 colour, int tolerance) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(pixel[k] - colour[static_cast<std::size_t>(k)]) > tolerance) return false;
  }
  return true;
}

inline int count_pixels(const RgbImage& image, Rgb8 colour, int tolerance) {
  int count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += near_colour(image.at(x, y), colour, tolerance);
  }
  return count;
}

}  // namespace wmr::testing
