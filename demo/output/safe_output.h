// Outputs that never lie: a file is written under a temporary name beside its final one and
// renamed over it only when every byte is written, so the final name holds a complete file or
// nothing (a rename within one folder is atomic on POSIX file systems). Every failure is an
// OutputError naming the path and the system's reason, for a front end to report with exit
// status 2.
//
//   avalon::OutputFile telemetry("avalon-output/telemetry.csv");
//   runner.SetTelemetry(&telemetry.stream());
//   runner.Run();
//   telemetry.Commit();  // throws OutputError on a full disk; nothing appears under the name
//
// A program that writes the file itself (ffmpeg, a plotting script) writes to PartialPath(path)
// and the caller commits with CommitPartial(); see render/video_writer.cc.
#pragma once

#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <vector>

namespace avalon {

/// A failed output: the message is "<path>: <what failed> (<the system's reason>)".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where an output is written until complete: ".<stem>.partial<extension>" in the same folder
/// (hidden from a listing, and with the extension kept for programs that choose a format by it).
std::filesystem::path PartialPath(const std::filesystem::path& final_path);

/// True if the path names an existing device, pipe or socket (/dev/stdout, /dev/full, a FIFO): a
/// stream, written in place, since a rename would replace the stream itself.
bool IsStreamPath(const std::filesystem::path& path);

/// Renames `partial` over `final_path`. Throws OutputError naming both and the reason.
void CommitPartial(const std::filesystem::path& partial, const std::filesystem::path& final_path);

/// Removes a partial output, if there is one (never throws).
void RemovePartial(const std::filesystem::path& partial) noexcept;

/// One output file: written under PartialPath() until Commit() renames it (a stream path is
/// written in place). Destroyed without Commit(), it removes what it wrote.
class OutputFile {
 public:
  /// Creates the partial file. Throws OutputError if it cannot (a missing or unwritable folder).
  explicit OutputFile(std::filesystem::path final_path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return stream_; }
  /// The final name.
  const std::filesystem::path& path() const { return final_path_; }

  /// Flushes and closes, checking that every write reached the file, then renames it to path().
  /// Throws OutputError (for a full disk: "No space left on device") and removes the partial.
  void Commit();

 private:
  // Writes to a file descriptor and keeps the first error of a write, for the message (an
  // ofstream forgets why it failed).
  class Buffer : public std::streambuf {
   public:
    int fd = -1;
    int error = 0;  ///< errno of the first failed write, 0 if none
    Buffer();
    bool Drain();

   protected:
    int_type overflow(int_type c) override;
    int sync() override;

   private:
    std::vector<char> data_;
  };

  std::filesystem::path final_path_;
  std::filesystem::path partial_path_;  ///< == final_path_ for a stream
  Buffer buffer_;
  std::ostream stream_{&buffer_};
  bool committed_ = false;
};

}  // namespace avalon
