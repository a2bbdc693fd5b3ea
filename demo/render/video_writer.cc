#include "render/video_writer.h"

#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "output/safe_output.h"
#include "render/image_io.h"

extern char** environ;

namespace avalon {
namespace {

bool EndsWith(const std::string& s, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::tolower(static_cast<unsigned char>(s[s.size() - n + i])) != suffix[i]) return false;
  }
  return true;
}

std::string FramesDirectory(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  const std::string stem = (dot != std::string::npos && (slash == std::string::npos || dot > slash))
                               ? path.substr(0, dot)
                               : path;
  return stem + "_frames";
}

std::string ExitMessage(int status) {
  if (WIFEXITED(status)) return "ffmpeg exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
  return "ffmpeg ended abnormally";
}

}  // namespace

bool FfmpegAvailable() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string dirs = path;
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = dirs.find(':', start);
    const std::string dir =
        dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

VideoWriter::VideoWriter(const std::string& path, int width, int height, double fps,
                         bool force_png_frames)
    : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || !(fps > 0) || fps > 1000) {
    throw std::runtime_error(path + ": video size and frame rate must be positive");
  }
  const bool mp4 = EndsWith(path, ".mp4");
  const bool gif = EndsWith(path, ".gif");
  if (force_png_frames || (!mp4 && !gif) || !FfmpegAvailable()) {
    format_ = VideoFormat::kPngFrames;
    output_ = (!mp4 && !gif) ? path : FramesDirectory(path);
    if (mkdir(output_.c_str(), 0755) != 0 && errno != EEXIST) {
      throw std::runtime_error(output_ +
                               ": cannot create frame directory: " + std::strerror(errno));
    }
    return;
  }
  format_ = mp4 ? VideoFormat::kMp4 : VideoFormat::kGif;
  output_ = path;
  partial_ = PartialPath(path).string();
  // ffmpeg cannot say why it could not open its output: a folder that takes no file is found here.
  if (FILE* probe = std::fopen(partial_.c_str(), "wb")) {
    std::fclose(probe);
    RemovePartial(partial_);
  } else {
    throw OutputError(path + ": cannot create the video (" + std::strerror(errno) + ")");
  }
  // A socket rather than a pipe: send() with MSG_NOSIGNAL reports a dead ffmpeg as EPIPE instead
  // of raising SIGPIPE in the whole program.
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, fds) != 0) {
    throw std::runtime_error(path + ": cannot create a socket to ffmpeg: " + std::strerror(errno));
  }
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  // -xerror: a failed write (a full disk) is an exit status, not only a message.
  std::vector<std::string> args = {"ffmpeg",  "-hide_banner", "-loglevel", "error",    "-nostdin",
                                   "-xerror", "-y",           "-f",        "rawvideo", "-pix_fmt",
                                   "rgba",    "-s",           size,        "-r",       rate,
                                   "-i",      "pipe:0"};
  if (mp4) {
    // yuv420p needs even dimensions; the pad adds at most one row or column.
    args.insert(args.end(),
                {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-preset", "veryfast",
                 "-crf", "20", "-pix_fmt", "yuv420p", "-movflags", "+faststart", partial_});
  } else {
    args.insert(args.end(),
                {"-vf", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse", partial_});
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    throw std::runtime_error(path + ": cannot start ffmpeg: " + std::strerror(rc));
  }
  shutdown(fds[0], SHUT_RD);
  fd_ = fds[0];
  pid_ = pid;
}

VideoWriter::~VideoWriter() {
  if (fd_ >= 0) close(fd_);
  if (pid_ > 0) {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  if (!partial_.empty()) RemovePartial(partial_);
}

void VideoWriter::Write(const Frame& frame) {
  if (frame.width != width_ || frame.height != height_ ||
      frame.rgba.size() != std::size_t(width_) * std::size_t(height_) * 4) {
    throw std::runtime_error(output_ + ": frame size differs from the video's");
  }
  if (format_ == VideoFormat::kPngFrames) {
    char name[32];
    std::snprintf(name, sizeof(name), "/frame_%05d.png", frames_);
    WritePng(output_ + name, frame);
    ++frames_;
    return;
  }
  if (fd_ < 0) throw std::runtime_error(output_ + ": video is closed");
  const std::uint8_t* data = frame.rgba.data();
  std::size_t left = frame.rgba.size();
  while (left > 0) {
    const ssize_t n = send(fd_, data, left, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = std::strerror(errno);
      close(fd_);
      fd_ = -1;
      int status = 0;
      waitpid(pid_, &status, 0);
      pid_ = -1;
      RemovePartial(partial_);
      partial_.clear();
      throw std::runtime_error(output_ + ": ffmpeg stopped reading frames (" + reason + "; " +
                               ExitMessage(status) + ")");
    }
    data += n;
    left -= std::size_t(n);
  }
  ++frames_;
}

void VideoWriter::Close() {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  if (pid_ > 0) {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      RemovePartial(partial_);
      partial_.clear();
      throw std::runtime_error(output_ + ": " + ExitMessage(status));
    }
  }
  if (!partial_.empty()) {
    const std::string partial = partial_;
    partial_.clear();
    CommitPartial(partial, output_);
  }
}

}  // namespace avalon
