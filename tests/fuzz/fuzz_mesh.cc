// libFuzzer target for the OFF scanner and the mesh loader: the input is an OFF file. It is
// scanned line by line (plugin/src/geometry/off_scan.cc), then loaded through assimp, validated
// and repaired (LoadMesh). The only acceptable outcomes are a mesh that keeps LoadMesh's promise
// (closed, outward, finite, of a sane size) or a ConfigError naming the file; anything else (a
// crash, a sanitizer report, another exception, a hang) is a fault. docs/reliability.md.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "avalon/error.h"
#include "avalon/geometry/triangle_mesh.h"
#include "geometry/off_scan.h"

namespace {

// One file per process (libFuzzer's -fork and -jobs run several), in the temporary folder.
const std::string& ScratchPath() {
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir && *dir ? dir : "/tmp") + "/avalon_fuzz_mesh_" +
           std::to_string(::getpid()) + ".off";
  }();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ScratchPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) std::abort();
  }
  try {
    const avalon::internal::OffScan scan = avalon::internal::ScanOffFile(path);
    if (scan.vertex_count < 0 || scan.face_count < 0 ||
        int(scan.triangle_line.size()) != scan.triangle_count) {
      std::abort();
    }
  } catch (const avalon::ConfigError&) {
  }
  try {
    const avalon::LoadedMesh loaded = avalon::LoadMesh({path});
    const avalon::TriangleMesh& mesh = loaded.mesh;
    if (mesh.triangles.empty()) std::abort();
    for (const avalon::Vector3& v : mesh.vertices) {
      if (!v.allFinite()) std::abort();
    }
    for (const auto& t : mesh.triangles) {
      for (int i : t) {
        if (i < 0 || i >= int(mesh.vertices.size())) std::abort();
      }
    }
  } catch (const avalon::ConfigError&) {
  }
  return 0;
}
