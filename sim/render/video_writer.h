// MP4 video from RGB frames (FFmpeg's libavformat/libavcodec/libswscale), e.g. the images of an
// OffscreenRenderer.
#pragma once

#include <cstdint>
#include <string>

// FFmpeg's types, kept out of this header.
struct AVCodecContext;
struct AVFormatContext;
struct AVFrame;
struct AVPacket;
struct AVRational;
struct AVStream;
struct SwsContext;

namespace forcesim::render {

// Encodes frames into an MP4 file as yuv420p: H.264 with FFmpeg's "libx264" encoder when it is
// available, else any other H.264 encoder, else MPEG-4 Part 2. Not copyable.
class VideoWriter {
 public:
  // Opens `path` for writing (replacing it) and writes the MP4 header. width, height [pixels]
  // must be positive and even (yuv420p halves the chroma planes; they are not rounded);
  // fps [frames/s] must be positive and finite. Throws SimError naming the path when the size
  // or fps is invalid, no encoder is found, or the file cannot be opened or written.
  VideoWriter(const std::string& path, int width, int height, double fps);
  // Calls Close() when still open; never throws (a failure is printed on stderr).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame: width * height * 3 RGB bytes, rows top-down, shown for 1 / fps s.
  // Throws SimError naming the path when encoding or writing fails or after Close().
  void AddFrame(const uint8_t* rgb_top_down);

  // Flushes the encoder, writes the MP4 trailer and closes the file; later calls do nothing.
  // Throws SimError naming the path when flushing or writing fails (the file is closed anyway).
  void Close();

  int frames_written() const { return frames_written_; }
  // FFmpeg's name of the encoder in use, e.g. "libx264" or "mpeg4".
  const std::string& encoder_name() const { return encoder_name_; }

 private:
  void OpenEncoder(AVRational frame_rate, double fps);  // sets codec_ and encoder_name_
  void Encode(const AVFrame* frame);                    // nullptr flushes
  void Free();
  [[noreturn]] void Fail(const std::string& what, int av_error) const;

  std::string path_;
  int width_;
  int height_;
  std::string encoder_name_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
  bool file_open_ = false;
  bool closed_ = false;
  int frames_written_ = 0;
};

}  // namespace forcesim::render