#include "render/ffmpeg_api.h"

#include <dlfcn.h>

#include <string>

#include "render/image.h"

namespace ahcsim {

namespace {

struct LoadedFfmpeg {
  FfmpegApi api{};
  std::string error;
};

// The sonames of the headers we compiled against (Debian 12: libavcodec.so.59, ...).
void* Open(const std::string& name, int major, std::string* error) {
  const std::string soname = "lib" + name + ".so." + std::to_string(major);
  void* lib = dlopen(soname.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib && error->empty()) {
    const char* why = dlerror();
    *error = "FFmpeg: cannot load " + soname + ": " + (why ? why : "");
  }
  return lib;
}

template <typename F>
void Resolve(void* lib, const char* symbol, F* out, std::string* error) {
  if (!lib) return;
  *out = reinterpret_cast<F>(dlsym(lib, symbol));
  if (!*out && error->empty()) *error = std::string("FFmpeg: no symbol ") + symbol;
}

LoadedFfmpeg Load() {
  LoadedFfmpeg f;
  std::string* e = &f.error;
  FfmpegApi& a = f.api;
  // Never closed: encoders may live until the process ends.
  void* util = Open("avutil", LIBAVUTIL_VERSION_MAJOR, e);
  void* codec = Open("avcodec", LIBAVCODEC_VERSION_MAJOR, e);
  void* format = Open("avformat", LIBAVFORMAT_VERSION_MAJOR, e);
  void* scale = Open("swscale", LIBSWSCALE_VERSION_MAJOR, e);
#define AHCSIM_RESOLVE(lib, name) Resolve(lib, #name, &a.name, e)
  AHCSIM_RESOLVE(util, av_strerror);
  AHCSIM_RESOLVE(util, av_log_set_level);
  AHCSIM_RESOLVE(util, av_opt_set);
  AHCSIM_RESOLVE(util, av_opt_set_int);
  AHCSIM_RESOLVE(util, av_frame_alloc);
  AHCSIM_RESOLVE(util, av_frame_free);
  AHCSIM_RESOLVE(util, av_frame_get_buffer);
  AHCSIM_RESOLVE(util, av_frame_make_writable);
  AHCSIM_RESOLVE(util, av_dict_set);
  AHCSIM_RESOLVE(util, av_dict_free);
  AHCSIM_RESOLVE(codec, avcodec_find_encoder_by_name);
  AHCSIM_RESOLVE(codec, avcodec_find_encoder);
  AHCSIM_RESOLVE(codec, avcodec_alloc_context3);
  AHCSIM_RESOLVE(codec, avcodec_free_context);
  AHCSIM_RESOLVE(codec, avcodec_open2);
  AHCSIM_RESOLVE(codec, avcodec_parameters_from_context);
  AHCSIM_RESOLVE(codec, avcodec_send_frame);
  AHCSIM_RESOLVE(codec, avcodec_receive_packet);
  AHCSIM_RESOLVE(codec, av_packet_alloc);
  AHCSIM_RESOLVE(codec, av_packet_free);
  AHCSIM_RESOLVE(codec, av_packet_rescale_ts);
  AHCSIM_RESOLVE(format, avformat_alloc_output_context2);
  AHCSIM_RESOLVE(format, avformat_new_stream);
  AHCSIM_RESOLVE(format, avformat_free_context);
  AHCSIM_RESOLVE(format, avformat_write_header);
  AHCSIM_RESOLVE(format, av_interleaved_write_frame);
  AHCSIM_RESOLVE(format, av_write_trailer);
  AHCSIM_RESOLVE(format, avio_open);
  AHCSIM_RESOLVE(format, avio_closep);
  AHCSIM_RESOLVE(scale, sws_getContext);
  AHCSIM_RESOLVE(scale, sws_freeContext);
  AHCSIM_RESOLVE(scale, sws_getCoefficients);
  AHCSIM_RESOLVE(scale, sws_setColorspaceDetails);
  AHCSIM_RESOLVE(scale, sws_scale);
#undef AHCSIM_RESOLVE
  return f;
}

}  // namespace

const FfmpegApi& Ffmpeg() {
  static const LoadedFfmpeg loaded = Load();  // thread-safe one-time initialisation
  if (!loaded.error.empty()) throw RenderError(loaded.error);
  return loaded.api;
}

}  // namespace ahcsim
