// Decoding a video file back with FFmpeg, for tests of what the video path wrote.
#pragma once

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/render/offscreen_renderer.h"

namespace forcesim::test_support {

struct Pixel {
  double x, y;   // [pixels], x right, y down from the top-left corner
  double depth;  // [m] along the camera's axis
};

// [pixels] per unit of tan(angle) off the camera axis; MuJoCo's fovy is vertical.
inline double FocalLength(const mjModel* m, int height) {
  return 0.5 * height / std::tan(0.5 * m->vis.global.fovy * M_PI / 180);
}

// Where MuJoCo's free camera puts a world point in a width x height image: the camera looks along
// (cos el cos az, cos el sin az, sin el) from lookat - distance * forward, fovy vertical.
inline Pixel Project(const mjModel* m, const render::CameraSettings& camera, int width, int height,
                     const Eigen::Vector3d& p) {
  const double az = camera.azimuth * M_PI / 180, el = camera.elevation * M_PI / 180;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Eigen::Vector3d up(-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el));
  const Eigen::Vector3d right = forward.cross(up);
  const Eigen::Vector3d q = p - (camera.lookat - camera.distance * forward);
  const double depth = q.dot(forward), focal = FocalLength(m, height);
  return {0.5 * width + focal * q.dot(right) / depth, 0.5 * height - focal * q.dot(up) / depth, depth};
}

// What FFmpeg finds in a video file: streams, the video stream's size, rate and duration, the
// packets demuxed and frames decoded, and one frame as RGB (top-down).
struct DecodedVideo {
  int streams = 0, video_streams = 0, width = 0, height = 0, packets = 0, frames = 0;
  double frame_rate = 0, duration = 0;  // [frames/s], [s]
  std::vector<uint8_t> frame;           // the frame numbered keep_frame (from 0), empty if there is none
};

inline DecodedVideo ReadVideo(const std::string& path, int keep_frame = 0) {
  DecodedVideo video;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, path.c_str(), nullptr, nullptr) < 0) return video;
  if (avformat_find_stream_info(format, nullptr) < 0) {
    avformat_close_input(&format);
    return video;
  }
  video.streams = static_cast<int>(format->nb_streams);
  int index = -1;
  for (unsigned s = 0; s < format->nb_streams; ++s) {
    if (format->streams[s]->codecpar->codec_type != AVMEDIA_TYPE_VIDEO) continue;
    ++video.video_streams;
    index = static_cast<int>(s);
  }
  if (index < 0) {
    avformat_close_input(&format);
    return video;
  }
  AVStream* stream = format->streams[index];
  video.width = stream->codecpar->width;
  video.height = stream->codecpar->height;
  video.frame_rate = av_q2d(stream->avg_frame_rate);
  video.duration = stream->duration * av_q2d(stream->time_base);

  const AVCodec* decoder = avcodec_find_decoder(stream->codecpar->codec_id);
  AVCodecContext* codec = avcodec_alloc_context3(decoder);
  avcodec_parameters_to_context(codec, stream->codecpar);
  const bool can_decode = decoder && avcodec_open2(codec, decoder, nullptr) >= 0;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(codec, frame) >= 0) {
      if (video.frames++ == keep_frame) {
        video.frame.assign(static_cast<size_t>(frame->width) * frame->height * 3, 0);
        SwsContext* sws =
            sws_getContext(frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
                           frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
        uint8_t* dst[1] = {video.frame.data()};
        const int dst_stride[1] = {3 * frame->width};
        sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, dst_stride);
        sws_freeContext(sws);
      }
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) {
      ++video.packets;
      if (can_decode && avcodec_send_packet(codec, packet) >= 0) receive();
    }
    av_packet_unref(packet);
  }
  if (can_decode && avcodec_send_packet(codec, nullptr) >= 0) receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&codec);
  avformat_close_input(&format);
  return video;
}

}  // namespace forcesim::test_support
