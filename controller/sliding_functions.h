#pragma once

#include <algorithm>
#include <cmath>

namespace wmr {

/// The paper's sigmoid reaching term (eq. 17): sig(s) = (1 - e^-s)/(1 + e^-s) = tanh(s/2).
inline double sigmoid_switch(double s) { return std::tanh(0.5 * s); }

/// The paper's shaping function f(z) = (1 - e^-2z)/(1 + e^-2z) = tanh(z) (eq. 16).
inline double shaping(double z) { return std::tanh(z); }

/// f'(z) = 1 - tanh(z)^2.
inline double shaping_derivative(double z) {
  const double t = std::tanh(z);
  return 1.0 - t * t;
}

/// sgn(s) for boundary_layer <= 0, else the saturation sat(s / boundary_layer).
inline double switching(double s, double boundary_layer) {
  if (boundary_layer > 0.0) return std::clamp(s / boundary_layer, -1.0, 1.0);
  return static_cast<double>((s > 0.0) - (s < 0.0));
}

}  // namespace wmr
