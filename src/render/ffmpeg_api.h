// The FFmpeg functions the MP4 encoder calls, resolved from Debian's shared libraries with
// dlopen on the first video (as gl_context.cc opens OSMesa): linking FFmpeg mapped and relocated
// ~130 shared libraries at every start of every command, about 0.06 s of CPU and 17 MB resident
// (bench/README.md, "Plots drawn on the CPU"), for the few commands that encode a video.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace ahcsim {

struct FfmpegApi {
  decltype(&::av_strerror) av_strerror;
  decltype(&::av_log_set_level) av_log_set_level;
  decltype(&::av_opt_set) av_opt_set;
  decltype(&::av_opt_set_int) av_opt_set_int;
  decltype(&::av_frame_alloc) av_frame_alloc;
  decltype(&::av_frame_free) av_frame_free;
  decltype(&::av_frame_get_buffer) av_frame_get_buffer;
  decltype(&::av_frame_make_writable) av_frame_make_writable;
  decltype(&::av_dict_set) av_dict_set;
  decltype(&::av_dict_free) av_dict_free;
  decltype(&::avcodec_find_encoder_by_name) avcodec_find_encoder_by_name;
  decltype(&::avcodec_find_encoder) avcodec_find_encoder;
  decltype(&::avcodec_alloc_context3) avcodec_alloc_context3;
  decltype(&::avcodec_free_context) avcodec_free_context;
  decltype(&::avcodec_open2) avcodec_open2;
  decltype(&::avcodec_parameters_from_context) avcodec_parameters_from_context;
  decltype(&::avcodec_send_frame) avcodec_send_frame;
  decltype(&::avcodec_receive_packet) avcodec_receive_packet;
  decltype(&::av_packet_alloc) av_packet_alloc;
  decltype(&::av_packet_free) av_packet_free;
  decltype(&::av_packet_rescale_ts) av_packet_rescale_ts;
  decltype(&::avformat_alloc_output_context2) avformat_alloc_output_context2;
  decltype(&::avformat_new_stream) avformat_new_stream;
  decltype(&::avformat_free_context) avformat_free_context;
  decltype(&::avformat_write_header) avformat_write_header;
  decltype(&::av_interleaved_write_frame) av_interleaved_write_frame;
  decltype(&::av_write_trailer) av_write_trailer;
  decltype(&::avio_open) avio_open;
  decltype(&::avio_closep) avio_closep;
  decltype(&::sws_getContext) sws_getContext;
  decltype(&::sws_freeContext) sws_freeContext;
  decltype(&::sws_getCoefficients) sws_getCoefficients;
  decltype(&::sws_setColorspaceDetails) sws_setColorspaceDetails;
  decltype(&::sws_scale) sws_scale;
};

// Loads the libraries once (thread-safe); throws RenderError naming the library or symbol that
// is missing.
const FfmpegApi& Ffmpeg();

}  // namespace ahcsim
