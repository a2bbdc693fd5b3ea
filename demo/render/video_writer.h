// Writes rendered frames as a video through the ffmpeg program (H.264 MP4, yuv420p; or GIF), or
// as numbered PNG frames when ffmpeg is not installed or PNG output is asked for.
#pragma once

#include <string>

#include "render/frame.h"

namespace avalon {

/// How VideoWriter stores frames.
enum class VideoFormat {
  kMp4,        ///< H.264 in MP4, yuv420p, through ffmpeg
  kGif,        ///< animated GIF with an optimised palette, through ffmpeg
  kPngFrames,  ///< <dir>/frame_00000.png, ... (no ffmpeg needed)
};

/// True if an executable named ffmpeg is on PATH.
bool FfmpegAvailable();

class VideoWriter {
 public:
  /// Opens path for frames of width × height at fps frames per second. The format follows the
  /// extension (.mp4, .gif; anything else, or a missing ffmpeg, gives PNG frames in the directory
  /// path with its extension replaced by "_frames"). Throws std::runtime_error naming the path if
  /// the output cannot be created or ffmpeg cannot be started.
  VideoWriter(const std::string& path, int width, int height, double fps,
              bool force_png_frames = false);
  /// Without Close(): stops ffmpeg and removes the partial video (an unfinished run leaves no
  /// video that looks complete).
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Appends a frame of the opened size. Throws std::runtime_error if the size differs or
  /// ffmpeg stopped accepting data (its exit status is in the message).
  void Write(const Frame& frame);
  /// Finishes the file, waits for ffmpeg and, if it succeeded, renames the video from its
  /// partial name (output/safe_output.h) to output(). Throws std::runtime_error (an OutputError
  /// for the rename) if ffmpeg failed, and leaves nothing under output().
  void Close();

  VideoFormat format() const { return format_; }
  /// The file or directory being written (an MP4 or GIF appears under this name at Close()).
  const std::string& output() const { return output_; }
  int frames_written() const { return frames_; }

 private:
  VideoFormat format_;
  std::string output_;
  std::string partial_;  ///< what ffmpeg writes until Close() renames it to output_
  int width_;
  int height_;
  int frames_ = 0;
  int fd_ = -1;
  int pid_ = -1;
};

}  // namespace avalon
