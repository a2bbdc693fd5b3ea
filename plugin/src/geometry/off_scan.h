// A line-by-line check of an OFF file before assimp reads it. Assimp's OFF importer turns "nan"
// into 0, clamps bad indices and aborts the process (an ai_assert) on a truncated file, so every
// such defect is caught here first, with its line.
#pragma once

#include <string>
#include <vector>

namespace avalon::internal {

/// What the scan learnt: enough to cross-check assimp's result and to map a triangle to its line.
struct OffScan {
  int vertex_count = 0;
  int face_count = 0;
  int vertices_used = 0;           ///< distinct vertices that some face uses
  int triangle_count = 0;          ///< Σ (corners - 2): triangles after fan triangulation
  std::vector<int> triangle_line;  ///< line of the face each fan triangle comes from
};

/// True if the file looks like OFF (extension .off, any case).
bool IsOffPath(const std::string& path);

/// Scans an OFF file. Throws ConfigError(path, line, field, message) for an unreadable or empty
/// file, a missing header or counts, a non-finite or missing coordinate, a face with fewer than
/// three corners or an index out of range, and a file that ends early.
OffScan ScanOffFile(const std::string& path);

}  // namespace avalon::internal
