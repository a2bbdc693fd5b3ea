#include "output/safe_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>

namespace avalon {
namespace {

std::string Reason(int error) { return error != 0 ? std::strerror(error) : "unknown error"; }

}  // namespace

std::filesystem::path PartialPath(const std::filesystem::path& final_path) {
  std::filesystem::path partial = final_path;
  partial.replace_filename("." + final_path.stem().string() + ".partial" +
                           final_path.extension().string());
  return partial;
}

bool IsStreamPath(const std::filesystem::path& path) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0) return false;
  return S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) || S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode);
}

void CommitPartial(const std::filesystem::path& partial, const std::filesystem::path& final_path) {
  if (partial == final_path) return;
  if (std::rename(partial.c_str(), final_path.c_str()) != 0) {
    const int error = errno;
    RemovePartial(partial);
    throw OutputError(final_path.string() + ": cannot rename the finished " + partial.string() +
                      " to it (" + Reason(error) + ")");
  }
}

void RemovePartial(const std::filesystem::path& partial) noexcept {
  std::error_code ignored;
  std::filesystem::remove_all(partial, ignored);
}

OutputFile::Buffer::Buffer() : data_(1 << 16) { setp(data_.data(), data_.data() + data_.size()); }

bool OutputFile::Buffer::Drain() {
  const char* p = pbase();
  std::size_t left = std::size_t(pptr() - pbase());
  while (left > 0 && error == 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = n < 0 ? errno : EIO;
      break;
    }
    p += n;
    left -= std::size_t(n);
  }
  setp(data_.data(), data_.data() + data_.size());
  return error == 0;
}

OutputFile::Buffer::int_type OutputFile::Buffer::overflow(int_type c) {
  if (!Drain()) return traits_type::eof();
  if (!traits_type::eq_int_type(c, traits_type::eof())) {
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
  }
  return traits_type::not_eof(c);
}

int OutputFile::Buffer::sync() { return Drain() ? 0 : -1; }

OutputFile::OutputFile(std::filesystem::path final_path) : final_path_(std::move(final_path)) {
  const bool stream = IsStreamPath(final_path_);
  partial_path_ = stream ? final_path_ : PartialPath(final_path_);
  buffer_.fd =
      ::open(partial_path_.c_str(), O_WRONLY | O_CLOEXEC | (stream ? 0 : O_CREAT | O_TRUNC), 0644);
  if (buffer_.fd < 0) {
    throw OutputError(final_path_.string() + ": cannot create the file (" + Reason(errno) + ")");
  }
}

OutputFile::~OutputFile() {
  if (committed_) return;
  ::close(buffer_.fd);
  if (partial_path_ != final_path_) RemovePartial(partial_path_);
}

void OutputFile::Commit() {
  if (committed_) return;
  committed_ = true;
  stream_.flush();
  // The data on the disk, not only in the kernel, before the name says the file is complete.
  if (buffer_.error == 0 && partial_path_ != final_path_ && ::fsync(buffer_.fd) != 0) {
    buffer_.error = errno;
  }
  if (::close(buffer_.fd) != 0 && buffer_.error == 0) buffer_.error = errno;
  buffer_.fd = -1;
  if (buffer_.error != 0 || !stream_) {
    if (partial_path_ != final_path_) RemovePartial(partial_path_);
    throw OutputError(final_path_.string() + ": writing failed (" + Reason(buffer_.error) + ")");
  }
  CommitPartial(partial_path_, final_path_);
}

}  // namespace avalon
