#pragma once

#include <string>
#include <vector>

namespace wmr {

/// One path of a plan-view plot: points (x[i], y[i]) [m] in world axes.
struct PathSeries {
  std::string label;  // plain text, escaped when drawn
  std::string color;  // a CSS colour, e.g. "#1f77b4"
  bool dashed{false};
  std::vector<double> x, y;
};

/// An inline <svg> drawing the paths in plan view with equal scales on both axes (a
/// circle stays round), y up, inside a frame labelled with the x and y ranges [m], and
/// a legend. It scales to its container's width (viewBox, no fixed size). With
/// `thumbnail` it is a bare small picture: no labels, no legend, class "thumb".
/// Empty series are skipped; with no point at all the picture is an empty frame.
std::string path_svg(const std::vector<PathSeries>& series, bool thumbnail = false);

}  // namespace wmr
