#pragma once

#include <stdexcept>

namespace wmr {

/// Rendering cannot start or continue: no GL context, a visual mesh that cannot be
/// loaded, no font, a video encoder that refuses its settings.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace wmr
