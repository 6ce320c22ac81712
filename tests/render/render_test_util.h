// Shared helpers for the render tests: run the ahcsim binary, read files, decode PNG and MP4.
#pragma once

#include <lodepng.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/cli_util.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

namespace ahcsim::render_test {

namespace fs = std::filesystem;
using cli_test::Ahcsim;
using cli_test::CliResult;
using cli_test::Slurp;

inline fs::path FreshDir(const std::string& name) {
  return cli_test::FreshDir("render", name);
}

// Variance of the 8-bit samples (a blank image has 0).
inline double Variance(const std::uint8_t* p, std::size_t n) {
  double sum = 0, sq = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += p[i];
    sq += static_cast<double>(p[i]) * p[i];
  }
  const double mean = sum / static_cast<double>(n);
  return sq / static_cast<double>(n) - mean * mean;
}

struct Png {
  unsigned width = 0, height = 0;
  std::vector<unsigned char> rgb;
  unsigned error = 1;
};

inline Png DecodePng(const fs::path& path) {
  Png png;
  png.error = lodepng::decode(png.rgb, png.width, png.height, path.string(), LCT_RGB, 8);
  return png;
}

// An MP4 read back through libavformat/libavcodec: stream properties and every decoded frame's
// luma plane.
struct DecodedVideo {
  bool opened = false;
  AVCodecID codec = AV_CODEC_ID_NONE;
  int width = 0, height = 0;
  AVPixelFormat pixel_format = AV_PIX_FMT_NONE;
  double duration_s = 0;                        // container duration
  double fps = 0;                               // stream average frame rate
  std::vector<std::vector<std::uint8_t>> luma;  // one width·height plane per frame
};

inline DecodedVideo DecodeMp4(const fs::path& path) {
  DecodedVideo v;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return v;
  if (avformat_find_stream_info(format, nullptr) < 0) {
    avformat_close_input(&format);
    return v;
  }
  const int s = av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) {
    avformat_close_input(&format);
    return v;
  }
  const AVStream* stream = format->streams[s];
  v.opened = true;
  v.codec = stream->codecpar->codec_id;
  v.width = stream->codecpar->width;
  v.height = stream->codecpar->height;
  v.pixel_format = static_cast<AVPixelFormat>(stream->codecpar->format);
  v.duration_s = static_cast<double>(format->duration) / AV_TIME_BASE;
  v.fps = av_q2d(stream->avg_frame_rate);
  const AVCodec* decoder = avcodec_find_decoder(v.codec);
  AVCodecContext* ctx = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(ctx, stream->codecpar);
  avcodec_open2(ctx, decoder, nullptr);
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  const auto receive = [&] {
    while (avcodec_receive_frame(ctx, frame) == 0) {
      std::vector<std::uint8_t> y(static_cast<std::size_t>(frame->width * frame->height));
      for (int r = 0; r < frame->height; ++r)
        std::copy(frame->data[0] + r * frame->linesize[0],
                  frame->data[0] + r * frame->linesize[0] + frame->width,
                  y.begin() + r * frame->width);
      v.luma.push_back(std::move(y));
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == s && avcodec_send_packet(ctx, packet) >= 0) receive();
    av_packet_unref(packet);
  }
  avcodec_send_packet(ctx, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&ctx);
  avformat_close_input(&format);
  return v;
}

}  // namespace ahcsim::render_test
