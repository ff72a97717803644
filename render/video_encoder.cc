#include "render/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <string>
#include <system_error>

#include "render/render_error.h"
#include "sim/io/atomic_file.h"

namespace wmr {
namespace {

std::string av_error(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = "";
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct VideoEncoder::Impl {
  std::filesystem::path final_path;
  std::filesystem::path temp_path;
  AVFormatContext* format{nullptr};
  AVCodecContext* codec{nullptr};
  AVStream* stream{nullptr};
  AVFrame* frame{nullptr};
  AVPacket* packet{nullptr};
  SwsContext* scaler{nullptr};
  bool file_open{false};
  bool finished{false};

  ~Impl() {
    sws_freeContext(scaler);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (file_open) avio_closep(&format->pb);
      avformat_free_context(format);
    }
    if (!finished) {
      std::error_code ignored;
      std::filesystem::remove(temp_path, ignored);
    }
  }

  // Sends `input` (nullptr: flush) and writes every packet the encoder returns.
  void encode(const AVFrame* input) {
    int status = avcodec_send_frame(codec, input);
    if (status < 0) throw RenderError("video: cannot encode a frame (" + av_error(status) + ")");
    while ((status = avcodec_receive_packet(codec, packet)) >= 0) {
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      status = av_interleaved_write_frame(format, packet);
      if (status < 0) {
        throw OutputError(temp_path.string() + ": cannot write video (" + av_error(status) + ")");
      }
    }
    if (status != AVERROR(EAGAIN) && status != AVERROR_EOF) {
      throw RenderError("video: encoder failed (" + av_error(status) + ")");
    }
  }
};

VideoEncoder::VideoEncoder(std::filesystem::path final_path, int width, int height, double fps)
    : impl_(std::make_unique<Impl>()) {
  Impl& v = *impl_;
  v.final_path = std::move(final_path);
  std::string temp_name = ".";  // sim/io/atomic_file.h's naming: hidden, same folder
  temp_name += v.final_path.filename().string();
  temp_name += ".tmp";
  v.temp_path = v.final_path.parent_path() / temp_name;
  const int even_width = width & ~1, even_height = height & ~1;

  av_log_set_level(AV_LOG_ERROR);  // x264's banner and statistics are not run output
  const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
  if (encoder == nullptr) encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (encoder == nullptr) throw RenderError("video: this FFmpeg has no H.264 encoder");
  if (avformat_alloc_output_context2(&v.format, nullptr, "mp4", v.temp_path.string().c_str()) < 0) {
    throw RenderError("video: FFmpeg has no mp4 muxer");
  }
  v.stream = avformat_new_stream(v.format, nullptr);
  v.codec = avcodec_alloc_context3(encoder);
  if (v.stream == nullptr || v.codec == nullptr) throw RenderError("video: out of memory");
  v.codec->width = even_width;
  v.codec->height = even_height;
  v.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  const AVRational rate = av_d2q(fps, 1000000);
  v.codec->time_base = av_inv_q(rate);
  v.codec->framerate = rate;
  v.codec->gop_size = 2 * static_cast<int>(fps + 0.5);
  if ((v.format->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
    v.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  AVDictionary* codec_options = nullptr;
  av_dict_set(&codec_options, "preset", "veryfast", 0);
  av_dict_set(&codec_options, "crf", "20", 0);
  const int opened = avcodec_open2(v.codec, encoder, &codec_options);
  av_dict_free(&codec_options);
  if (opened < 0)
    throw RenderError("video: cannot open the H.264 encoder (" + av_error(opened) + ")");
  avcodec_parameters_from_context(v.stream->codecpar, v.codec);
  v.stream->time_base = v.codec->time_base;
  v.stream->avg_frame_rate = rate;

  const int io = avio_open(&v.format->pb, v.temp_path.string().c_str(), AVIO_FLAG_WRITE);
  if (io < 0) throw OutputError(v.temp_path.string() + ": cannot create (" + av_error(io) + ")");
  v.file_open = true;
  AVDictionary* muxer_options = nullptr;
  av_dict_set(&muxer_options, "movflags", "+faststart", 0);
  const int header = avformat_write_header(v.format, &muxer_options);
  av_dict_free(&muxer_options);
  if (header < 0) {
    throw OutputError(v.temp_path.string() + ": cannot write video (" + av_error(header) + ")");
  }

  v.frame = av_frame_alloc();
  v.packet = av_packet_alloc();
  if (v.frame == nullptr || v.packet == nullptr) throw RenderError("video: out of memory");
  v.frame->format = AV_PIX_FMT_YUV420P;
  v.frame->width = even_width;
  v.frame->height = even_height;
  if (av_frame_get_buffer(v.frame, 0) < 0) throw RenderError("video: out of memory");
  v.scaler = sws_getContext(even_width, even_height, AV_PIX_FMT_RGB24, even_width, even_height,
                            AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (v.scaler == nullptr) throw RenderError("video: no RGB to yuv420p conversion");
}

VideoEncoder::~VideoEncoder() = default;

void VideoEncoder::add_frame(const RgbImage& image) {
  Impl& v = *impl_;
  if (av_frame_make_writable(v.frame) < 0) throw RenderError("video: out of memory");
  const std::uint8_t* source[1] = {image.pixels.data()};
  const int stride[1] = {image.width * 3};
  sws_scale(v.scaler, source, stride, 0, v.codec->height, v.frame->data, v.frame->linesize);
  v.frame->pts = frames_;
  v.encode(v.frame);
  ++frames_;
}

void VideoEncoder::finish() {
  Impl& v = *impl_;
  v.encode(nullptr);
  const int trailer = av_write_trailer(v.format);
  if (trailer < 0) {
    throw OutputError(v.temp_path.string() + ": cannot write video (" + av_error(trailer) + ")");
  }
  avio_closep(&v.format->pb);
  v.file_open = false;
  std::error_code ec;
  std::filesystem::rename(v.temp_path, v.final_path, ec);
  if (ec) {
    throw OutputError(v.final_path.string() + ": cannot rename into place (" + ec.message() + ")");
  }
  v.finished = true;
}

}  // namespace wmr
