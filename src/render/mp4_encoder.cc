#include "render/mp4_encoder.h"

#include <filesystem>
#include <mutex>

#include "render/ffmpeg_api.h"

namespace ahcsim {

namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  Ffmpeg().av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct Mp4Encoder::Impl {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;

  ~Impl() {
    Ffmpeg().sws_freeContext(sws);
    Ffmpeg().av_packet_free(&packet);
    Ffmpeg().av_frame_free(&frame);
    Ffmpeg().avcodec_free_context(&codec);
    if (format) {
      if (format->pb) Ffmpeg().avio_closep(&format->pb);
      Ffmpeg().avformat_free_context(format);
    }
  }
};

Mp4Encoder::Mp4Encoder(std::string path, const Mp4Config& config)
    : path_(std::move(path)), partial_path_(path_ + ".partial"), config_(config) {
  const auto fail = [this](const std::string& what) { return RenderError(path_ + ": " + what); };
  if (config_.width_px < 16 || config_.height_px < 16 || config_.width_px % 2 ||
      config_.height_px % 2)
    throw fail("video size must be even and at least 16×16 pixels");
  if (config_.fps < 1) throw fail("video frame rate must be positive");
  // libx264 reports its settings at info level on stderr; keep ahcsim's stderr to its own lines.
  static std::once_flag quiet;
  std::call_once(quiet, [] { Ffmpeg().av_log_set_level(AV_LOG_ERROR); });

  impl_ = std::make_unique<Impl>();
  Impl& s = *impl_;
  int rc =
      Ffmpeg().avformat_alloc_output_context2(&s.format, nullptr, "mp4", partial_path_.c_str());
  if (rc < 0 || !s.format) throw fail("no MP4 muxer: " + AvError(rc));
  const AVCodec* h264 = Ffmpeg().avcodec_find_encoder_by_name("libx264");
  if (!h264) h264 = Ffmpeg().avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!h264) throw fail("FFmpeg has no H.264 encoder (libx264)");
  s.stream = Ffmpeg().avformat_new_stream(s.format, nullptr);
  s.codec = Ffmpeg().avcodec_alloc_context3(h264);
  if (!s.stream || !s.codec) throw fail("out of memory");
  AVCodecContext* c = s.codec;
  c->width = config_.width_px;
  c->height = config_.height_px;
  c->time_base = AVRational{1, config_.fps};
  c->framerate = AVRational{config_.fps, 1};
  c->pix_fmt = AV_PIX_FMT_YUV420P;
  c->gop_size = 2 * config_.fps;  // a key frame every 2 s: seeking stays quick
  c->color_range = AVCOL_RANGE_MPEG;
  c->colorspace = AVCOL_SPC_BT709;
  c->color_primaries = AVCOL_PRI_BT709;
  c->color_trc = AVCOL_TRC_BT709;
  if (s.format->oformat->flags & AVFMT_GLOBALHEADER) c->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  Ffmpeg().av_opt_set(c->priv_data, "preset", config_.preset.c_str(), 0);
  Ffmpeg().av_opt_set_int(c->priv_data, "crf", config_.crf, 0);
  if ((rc = Ffmpeg().avcodec_open2(c, h264, nullptr)) < 0)
    throw fail("cannot open the H.264 encoder: " + AvError(rc));
  if ((rc = Ffmpeg().avcodec_parameters_from_context(s.stream->codecpar, c)) < 0)
    throw fail("codec parameters: " + AvError(rc));
  s.stream->time_base = c->time_base;
  s.stream->avg_frame_rate = c->framerate;

  s.frame = Ffmpeg().av_frame_alloc();
  s.packet = Ffmpeg().av_packet_alloc();
  if (!s.frame || !s.packet) throw fail("out of memory");
  s.frame->format = c->pix_fmt;
  s.frame->width = c->width;
  s.frame->height = c->height;
  if ((rc = Ffmpeg().av_frame_get_buffer(s.frame, 0)) < 0)
    throw fail("frame buffer: " + AvError(rc));
  s.sws = Ffmpeg().sws_getContext(c->width, c->height, AV_PIX_FMT_RGB24, c->width, c->height,
                                  AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (!s.sws) throw fail("no RGB to yuv420p converter");
  // RGB (full range) => BT.709 limited-range YUV, matching the tags set above.
  const int* bt709 = Ffmpeg().sws_getCoefficients(SWS_CS_ITU709);
  Ffmpeg().sws_setColorspaceDetails(s.sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);

  if ((rc = Ffmpeg().avio_open(&s.format->pb, partial_path_.c_str(), AVIO_FLAG_WRITE)) < 0)
    throw fail("cannot open " + partial_path_ + " for writing: " + AvError(rc));
  AVDictionary* options = nullptr;
  Ffmpeg().av_dict_set(&options, "movflags", "+faststart", 0);
  rc = Ffmpeg().avformat_write_header(s.format, &options);
  Ffmpeg().av_dict_free(&options);
  if (rc < 0) throw fail("cannot write the MP4 header: " + AvError(rc));
}

Mp4Encoder::~Mp4Encoder() {
  if (committed_) return;
  impl_.reset();
  std::error_code ignored;
  std::filesystem::remove(partial_path_, ignored);
}

void Mp4Encoder::AddFrame(const RgbImage& rgb) {
  if (committed_) throw RenderError(path_ + ": frame added after Commit");
  if (rgb.width_px != config_.width_px || rgb.height_px != config_.height_px)
    throw RenderError(path_ + ": frame is " + std::to_string(rgb.width_px) + "×" +
                      std::to_string(rgb.height_px) + ", the video " +
                      std::to_string(config_.width_px) + "×" + std::to_string(config_.height_px));
  Impl& s = *impl_;
  int rc = Ffmpeg().av_frame_make_writable(s.frame);
  if (rc < 0) throw RenderError(path_ + ": frame buffer: " + AvError(rc));
  const std::uint8_t* src[1] = {rgb.rgb.data()};
  const int stride[1] = {3 * rgb.width_px};
  Ffmpeg().sws_scale(s.sws, src, stride, 0, rgb.height_px, s.frame->data, s.frame->linesize);
  s.frame->pts = frames_;
  if ((rc = Ffmpeg().avcodec_send_frame(s.codec, s.frame)) < 0)
    throw RenderError(path_ + ": H.264 encoder: " + AvError(rc));
  ++frames_;
  Drain();
}

void Mp4Encoder::Drain() {
  Impl& s = *impl_;
  for (;;) {
    const int rc = Ffmpeg().avcodec_receive_packet(s.codec, s.packet);
    if (rc == AVERROR(EAGAIN) || rc == AVERROR_EOF) return;
    if (rc < 0) throw RenderError(path_ + ": H.264 encoder: " + AvError(rc));
    Ffmpeg().av_packet_rescale_ts(s.packet, s.codec->time_base, s.stream->time_base);
    s.packet->stream_index = s.stream->index;
    const int wr = Ffmpeg().av_interleaved_write_frame(s.format, s.packet);
    if (wr < 0) throw RenderError(path_ + ": cannot write video: " + AvError(wr));
  }
}

void Mp4Encoder::Commit() {
  if (committed_) throw RenderError(path_ + ": already committed");
  Impl& s = *impl_;
  int rc = Ffmpeg().avcodec_send_frame(s.codec, nullptr);  // enter draining mode
  if (rc < 0) throw RenderError(path_ + ": H.264 encoder: " + AvError(rc));
  Drain();
  if ((rc = Ffmpeg().av_write_trailer(s.format)) < 0)
    throw RenderError(path_ + ": cannot finish the MP4: " + AvError(rc));
  Ffmpeg().avio_closep(&s.format->pb);
  impl_.reset();
  std::error_code ec;
  std::filesystem::rename(partial_path_, path_, ec);
  if (ec) throw RenderError(path_ + ": cannot rename " + partial_path_ + ": " + ec.message());
  committed_ = true;
}

}  // namespace ahcsim
