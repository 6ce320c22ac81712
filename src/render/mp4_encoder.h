// In-process MP4 encoding: RGB frames => sws_scale to yuv420p (BT.709, limited range) => H.264
// (libx264, preset superfast: encodes ~1.3x faster than veryfast, for ~2x the bytes) => MP4
// (libavformat, "faststart", so players can start before the file is loaded).
// Frame i has presentation time i/fps. The file is written to "<path>.partial" and renamed into
// place by Commit(); without Commit the destructor removes it.
#pragma once

#include <memory>
#include <string>

#include "render/image.h"

namespace ahcsim {

struct Mp4Config {
  int width_px = 1280;  // even (yuv420p)
  int height_px = 720;  // even
  int fps = 30;
  int crf = 23;                      // x264 constant rate factor: 0 lossless .. 51 worst
  std::string preset = "superfast";  // x264 speed preset
};

class Mp4Encoder {
 public:
  Mp4Encoder(std::string path, const Mp4Config& config);  // throws RenderError
  ~Mp4Encoder();
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  // Appends one frame of the configured size. Throws RenderError.
  void AddFrame(const RgbImage& frame);
  // Flushes the encoder, writes the MP4 index and renames the file into place.
  void Commit();
  const std::string& path() const { return path_; }

 private:
  struct Impl;
  void Drain();  // encoded packets => muxer

  std::string path_, partial_path_;
  Mp4Config config_;
  std::unique_ptr<Impl> impl_;
  long frames_ = 0;
  bool committed_ = false;
};

}  // namespace ahcsim
