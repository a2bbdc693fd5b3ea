#include "geometry/off_scan.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string_view>

#include "avalon/error.h"

namespace avalon::internal {
namespace {

// Counts beyond this are treated as a corrupt header rather than allocated.
constexpr long kMaxOffElements = 50'000'000;

// Reads the file's meaningful lines: comments (# to end of line) and blank lines skipped, each
// line split into tokens and remembered with its 1-based number.
class OffLines {
 public:
  explicit OffLines(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw ConfigError(path, 0, "", "cannot open mesh file");
  }

  // Next non-empty line; false at end of file.
  bool Next(std::vector<std::string>* tokens) {
    std::string text;
    while (std::getline(in_, text)) {
      ++line_;
      // OFF is text. A NUL or other control byte ends a line for assimp's reader but not for
      // this scan, so the two would read different meshes (found by fuzz_mesh: assimp then
      // aborted the process in its triangulation).
      for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if ((byte < 0x20 && c != '\t' && c != '\r' && c != '\v' && c != '\f') || byte == 0x7F) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "0x%02X", unsigned(byte));
          Fail("text", std::string("control byte ") + hex + " in a text OFF file (binary data?)");
        }
      }
      const auto hash = text.find('#');
      if (hash != std::string::npos) text.resize(hash);
      tokens->clear();
      std::istringstream words(text);
      std::string word;
      while (words >> word) tokens->push_back(word);
      if (!tokens->empty()) return true;
    }
    ++line_;  // errors at end of file point just past the last line
    return false;
  }

  int line() const { return line_; }
  const std::string& path() const { return path_; }

  [[noreturn]] void Fail(const std::string& field, const std::string& message) const {
    throw ConfigError(path_, line_, field, message);
  }

 private:
  std::string path_;
  std::ifstream in_;
  int line_ = 0;
};

bool ParseLong(const std::string& token, long* value) {
  errno = 0;
  char* end = nullptr;
  *value = std::strtol(token.c_str(), &end, 10);
  return errno == 0 && end != token.c_str() && *end == '\0';
}

bool ParseFiniteDouble(const std::string& token, double* value) {
  errno = 0;
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return errno == 0 && end != token.c_str() && *end == '\0' && std::isfinite(*value);
}

}  // namespace

bool IsOffPath(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".off";
}

OffScan ScanOffFile(const std::string& path) {
  OffLines lines(path);
  std::vector<std::string> tokens;
  if (!lines.Next(&tokens)) throw ConfigError(path, 0, "", "mesh file is empty");

  // Header "OFF", optionally followed by the counts on the same line.
  if (tokens[0] != "OFF") {
    lines.Fail("header", "expected 'OFF', found '" + tokens[0] +
                             "' (only plain OFF is read: no COFF/NOFF/binary variants)");
  }
  tokens.erase(tokens.begin());
  if (tokens.empty() && !lines.Next(&tokens)) {
    lines.Fail("counts", "file ends before the vertex and face counts");
  }
  long vertices = 0, faces = 0, edges = 0;
  if (tokens.size() < 2 || !ParseLong(tokens[0], &vertices) || !ParseLong(tokens[1], &faces) ||
      (tokens.size() > 2 && !ParseLong(tokens[2], &edges))) {
    lines.Fail("counts", "expected 'vertex_count face_count [edge_count]'");
  }
  if (vertices <= 0)
    lines.Fail("counts", "mesh has no vertices (vertex count " + std::to_string(vertices) + ")");
  if (faces <= 0)
    lines.Fail("counts", "mesh has no faces (face count " + std::to_string(faces) + ")");
  if (vertices > kMaxOffElements || faces > kMaxOffElements) {
    lines.Fail("counts", "counts " + std::to_string(vertices) + " / " + std::to_string(faces) +
                             " exceed the limit of " + std::to_string(kMaxOffElements));
  }

  OffScan scan;
  scan.vertex_count = int(vertices);
  scan.face_count = int(faces);

  for (long i = 0; i < vertices; ++i) {
    if (!lines.Next(&tokens)) {
      lines.Fail("vertices", "file ends after " + std::to_string(i) + " of " +
                                 std::to_string(vertices) + " vertices (truncated?)");
    }
    if (tokens.size() < 3) {
      lines.Fail("vertices", "vertex " + std::to_string(i) + " has " +
                                 std::to_string(tokens.size()) + " coordinates, expected 3");
    }
    for (int k = 0; k < 3; ++k) {
      double value = 0;
      if (!ParseFiniteDouble(tokens[k], &value)) {
        lines.Fail("vertices", "vertex " + std::to_string(i) + ": coordinate '" + tokens[k] +
                                   "' is not a finite number");
      }
    }
  }

  std::vector<bool> used(std::size_t(vertices), false);
  for (long f = 0; f < faces; ++f) {
    if (!lines.Next(&tokens)) {
      lines.Fail("faces", "file ends after " + std::to_string(f) + " of " + std::to_string(faces) +
                              " faces (truncated?)");
    }
    long corners = 0;
    if (!ParseLong(tokens[0], &corners) || corners < 3) {
      lines.Fail("faces", "face " + std::to_string(f) + ": corner count '" + tokens[0] +
                              "' is not an integer >= 3");
    }
    if (long(tokens.size()) < 1 + corners) {
      lines.Fail("faces", "face " + std::to_string(f) + " lists " +
                              std::to_string(tokens.size() - 1) + " of its " +
                              std::to_string(corners) + " vertex indices");
    }
    for (long k = 1; k <= corners; ++k) {
      long index = 0;
      if (!ParseLong(tokens[k], &index) || index < 0 || index >= vertices) {
        lines.Fail("faces", "face " + std::to_string(f) + ": vertex index '" + tokens[k] +
                                "' is not in [0, " + std::to_string(vertices) + ")");
      }
      if (!used[std::size_t(index)]) {
        used[std::size_t(index)] = true;
        ++scan.vertices_used;
      }
    }
    for (long t = 0; t < corners - 2; ++t) scan.triangle_line.push_back(lines.line());
  }
  scan.triangle_count = int(scan.triangle_line.size());
  return scan;
}

}  // namespace avalon::internal
