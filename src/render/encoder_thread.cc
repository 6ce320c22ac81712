#include "render/encoder_thread.h"

namespace ahcsim {

EncoderThread::EncoderThread(std::string path, const Mp4Config& config, int queue_frames)
    : encoder_(std::move(path), config),
      capacity_(static_cast<std::size_t>(std::max(1, queue_frames))),
      worker_(&EncoderThread::Run, this) {}

EncoderThread::~EncoderThread() {
  {
    std::lock_guard lock(mutex_);
    queue_.clear();  // not committed: the file is discarded, so skip the queued frames
  }
  Stop();
}

void EncoderThread::Stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void EncoderThread::RethrowIfFailed() {
  if (error_) std::rethrow_exception(error_);
}

void EncoderThread::Push(const RgbImage& frame) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < capacity_ || error_; });
  RethrowIfFailed();
  RgbImage slot;
  if (!spare_.empty()) {
    slot = std::move(spare_.back());
    spare_.pop_back();
  }
  slot.width_px = frame.width_px;
  slot.height_px = frame.height_px;
  slot.rgb.assign(frame.rgb.begin(), frame.rgb.end());
  queue_.push_back(std::move(slot));
  lock.unlock();
  changed_.notify_all();
}

void EncoderThread::Run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping and drained
    RgbImage frame = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    std::exception_ptr failed;
    try {
      encoder_.AddFrame(frame);
    } catch (...) {
      failed = std::current_exception();
    }
    lock.lock();
    spare_.push_back(std::move(frame));
    if (failed) {
      error_ = failed;
      queue_.clear();
    }
    changed_.notify_all();
  }
}

void EncoderThread::Commit() {
  Stop();
  RethrowIfFailed();
  encoder_.Commit();
}

}  // namespace ahcsim
