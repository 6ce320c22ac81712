// Runs an Mp4Encoder on its own thread, so H.264 encoding overlaps with rendering the next frame
// (both are CPU-bound; on 2 cores the overlap gives ~1.3-1.5x). Frames are copied into a small
// ring of buffers; Push blocks while the ring is full, so memory stays bounded. An encoder error
// is rethrown by the next Push or by Commit.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "render/mp4_encoder.h"

namespace ahcsim {

class EncoderThread {
 public:
  EncoderThread(std::string path, const Mp4Config& config, int queue_frames = 3);
  ~EncoderThread();  // stops the thread; an uncommitted file is removed
  EncoderThread(const EncoderThread&) = delete;
  EncoderThread& operator=(const EncoderThread&) = delete;

  void Push(const RgbImage& frame);  // throws RenderError
  void Commit();                     // encodes what is queued, finishes the file; throws

 private:
  void Run();
  void Stop();
  void RethrowIfFailed();

  Mp4Encoder encoder_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<RgbImage> queue_;
  std::vector<RgbImage> spare_;
  std::size_t capacity_;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace ahcsim
