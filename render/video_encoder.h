#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>

#include "render/rgb_image.h"

namespace wmr {

/// Encodes frames into an MP4 that browsers play: H.264 (libx264, preset veryfast,
/// CRF 20), yuv420p, constant frame rate `fps`, the index at the front (faststart).
/// Written under "<folder>/.<name>.tmp" and renamed into place by finish(); an
/// unfinished encoder removes its temporary, so a killed run leaves no video.
/// yuv420p needs even sizes: an odd width or height drops the last column or row.
class VideoEncoder {
 public:
  /// REQUIRES: width, height >= 2, fps > 0. Throws RenderError when no H.264 encoder
  /// accepts the settings and OutputError when the file cannot be created.
  VideoEncoder(std::filesystem::path final_path, int width, int height, double fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Appends one frame. REQUIRES: the size given at construction.
  void add_frame(const RgbImage& image);

  /// Flushes the encoder, writes the index and renames the file into place.
  void finish();

  std::int64_t frames() const { return frames_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::int64_t frames_{0};
};

}  // namespace wmr
