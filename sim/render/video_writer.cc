#include "sim/render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "sim/robot_layout.h"

namespace forcesim::render {
namespace {

std::string AvErrorString(int av_error) {
  char text[AV_ERROR_MAX_STRING_SIZE] = "";
  av_strerror(av_error, text, sizeof(text));
  return text;
}

// Encoders in order of preference; an encoder that refuses the settings is skipped.
std::vector<const AVCodec*> CandidateEncoders() {
  std::vector<const AVCodec*> encoders;
  for (const AVCodec* codec : {avcodec_find_encoder_by_name("libx264"), avcodec_find_encoder(AV_CODEC_ID_H264),
                               avcodec_find_encoder(AV_CODEC_ID_MPEG4)}) {
    if (codec && std::find(encoders.begin(), encoders.end(), codec) == encoders.end()) encoders.push_back(codec);
  }
  return encoders;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps)
    : path_(path), width_(width), height_(height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0)
    throw sim::SimError(path + ": video: size " + size + " must be positive and even (yuv420p)");
  if (!std::isfinite(fps) || fps <= 0)
    throw sim::SimError(path + ": video: fps " + std::to_string(fps) + " must be > 0");

  try {
    int ret = avformat_alloc_output_context2(&format_, nullptr, "mp4", path.c_str());
    if (ret < 0 || !format_) Fail("cannot create an MP4 muxer", ret);
    if (!(format_->oformat->flags & AVFMT_NOFILE)) {
      ret = avio_open(&format_->pb, path.c_str(), AVIO_FLAG_WRITE);
      if (ret < 0) Fail("cannot open the file for writing", ret);
      file_open_ = true;
    }

    const AVRational frame_rate = av_d2q(fps, 1001000);
    OpenEncoder(frame_rate, fps);
    stream_ = avformat_new_stream(format_, nullptr);
    if (!stream_) Fail("cannot add a video stream", 0);
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = frame_rate;
    ret = avcodec_parameters_from_context(stream_->codecpar, codec_);
    if (ret < 0) Fail("cannot copy the encoder parameters", ret);

    ret = avformat_write_header(format_, nullptr);
    if (ret < 0) Fail("cannot write the MP4 header", ret);

    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (!frame_ || !packet_) Fail("cannot allocate a frame or packet", 0);
    frame_->format = AV_PIX_FMT_YUV420P;
    frame_->width = width;
    frame_->height = height;
    ret = av_frame_get_buffer(frame_, 0);
    if (ret < 0) Fail("cannot allocate a " + size + " frame", ret);
    sws_ = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                          nullptr, nullptr);
    if (!sws_) Fail("cannot create the RGB -> yuv420p converter", 0);
  } catch (...) {
    Free();
    closed_ = true;
    throw;
  }
}

// The first candidate encoder that accepts yuv420p at this size and rate.
void VideoWriter::OpenEncoder(AVRational frame_rate, double fps) {
  const int width = width_, height = height_;
  int ret = 0;
  std::string refused;
  for (const AVCodec* codec : CandidateEncoders()) {
    codec_ = avcodec_alloc_context3(codec);
    if (!codec_) Fail("cannot allocate an encoder context", 0);
    codec_->width = width;
    codec_->height = height;
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;
    codec_->framerate = frame_rate;
    codec_->time_base = av_inv_q(frame_rate);
    codec_->gop_size = std::max(1, static_cast<int>(std::lround(2 * fps)));  // a key frame every 2 s
    // libswscale converts RGB with the BT.601 matrix into the limited range.
    codec_->colorspace = AVCOL_SPC_SMPTE170M;
    codec_->color_range = AVCOL_RANGE_MPEG;
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (std::string(codec->name) == "libx264") {
      // Constant quality; 0 bit rate keeps x264 from switching to average-bit-rate mode.
      codec_->bit_rate = 0;
      av_opt_set(codec_->priv_data, "preset", "veryfast", 0);
      av_opt_set(codec_->priv_data, "crf", "20", 0);
    } else {
      codec_->bit_rate = static_cast<int64_t>(0.25 * width * height * fps);  // [bit/s], ~0.25 bit per pixel
    }
    ret = avcodec_open2(codec_, codec, nullptr);
    if (ret >= 0) {
      encoder_name_ = codec->name;
      break;
    }
    refused += std::string(refused.empty() ? "" : ", ") + codec->name + " (" + AvErrorString(ret) + ")";
    avcodec_free_context(&codec_);
  }
  if (!codec_) {
    Fail("no usable encoder among libx264, H.264 and MPEG-4 Part 2" +
             (refused.empty() ? std::string(": none is built into libavcodec") : "; refused: " + refused),
         0);
  }
}

VideoWriter::~VideoWriter() {
  try {
    Close();
  } catch (const std::exception& e) {
    std::cerr << "VideoWriter: " << e.what() << '\n';
  }
}

void VideoWriter::AddFrame(const uint8_t* rgb_top_down) {
  if (closed_) throw sim::SimError(path_ + ": video: AddFrame after Close");
  if (!rgb_top_down) throw sim::SimError(path_ + ": video: AddFrame without pixels");
  // The encoder may still hold the previous frame's buffer.
  int ret = av_frame_make_writable(frame_);
  if (ret < 0) Fail("cannot make the frame writable", ret);
  const uint8_t* source[1] = {rgb_top_down};
  const int source_stride[1] = {3 * width_};
  sws_scale(sws_, source, source_stride, 0, height_, frame_->data, frame_->linesize);
  frame_->pts = frames_written_;
  Encode(frame_);
  ++frames_written_;
}

void VideoWriter::Encode(const AVFrame* frame) {
  int ret = avcodec_send_frame(codec_, frame);
  if (ret < 0) Fail("cannot encode frame " + std::to_string(frames_written_), ret);
  while (true) {
    ret = avcodec_receive_packet(codec_, packet_);
    if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF) return;
    if (ret < 0) Fail("cannot encode frame " + std::to_string(frames_written_), ret);
    if (packet_->duration == 0) packet_->duration = 1;  // one frame, in codec time base
    av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    // Takes over the packet's data and resets it.
    ret = av_interleaved_write_frame(format_, packet_);
    if (ret < 0) Fail("cannot write a packet", ret);
  }
}

void VideoWriter::Close() {
  if (closed_) return;
  closed_ = true;
  try {
    Encode(nullptr);
    int ret = av_write_trailer(format_);
    if (ret < 0) Fail("cannot write the MP4 trailer", ret);
    if (file_open_) {
      file_open_ = false;
      ret = avio_closep(&format_->pb);
      if (ret < 0) Fail("cannot close the file", ret);
    }
  } catch (...) {
    Free();
    throw;
  }
  Free();
}

void VideoWriter::Free() {
  if (file_open_ && format_) avio_closep(&format_->pb);
  file_open_ = false;
  avformat_free_context(format_);
  format_ = nullptr;
  stream_ = nullptr;
  avcodec_free_context(&codec_);
  av_frame_free(&frame_);
  av_packet_free(&packet_);
  sws_freeContext(sws_);
  sws_ = nullptr;
}

void VideoWriter::Fail(const std::string& what, int av_error) const {
  throw sim::SimError(path_ + ": video: " + what + (av_error < 0 ? ": " + AvErrorString(av_error) : std::string()));
}

}  // namespace forcesim::render