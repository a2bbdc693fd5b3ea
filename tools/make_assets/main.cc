// avalon-make-assets: writes the asset meshes and features.toml, checks that the committed files
// are up to date, and checks that committed meshes are closed and outward facing.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "asset_mesh.h"
#include "assets.h"

namespace avalon {
namespace {

constexpr double kCompareTolerance = 2e-6;  // Two last-digit steps of the 6-decimal OFF text [m].

bool ReadFile(const std::filesystem::path& path, std::string* text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  text->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

bool ParseNumber(const std::string& token, double* value) {
  char* end = nullptr;
  *value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

// Compares two texts token by token; numbers may differ by kCompareTolerance (a platform's libm
// may round a last digit differently). Returns an empty string if they match, else where not.
std::string CompareTexts(const std::string& want, const std::string& got) {
  std::istringstream want_lines(want), got_lines(got);
  std::string want_line, got_line;
  for (int line = 1;; ++line) {
    const bool has_want = static_cast<bool>(std::getline(want_lines, want_line));
    const bool has_got = static_cast<bool>(std::getline(got_lines, got_line));
    if (!has_want && !has_got) return "";
    if (has_want != has_got) return "line " + std::to_string(line) + ": the lengths differ";
    if (want_line == got_line) continue;
    std::istringstream a(want_line), b(got_line);
    std::string ta, tb;
    while (true) {
      const bool more_a = static_cast<bool>(a >> ta);
      const bool more_b = static_cast<bool>(b >> tb);
      if (!more_a && !more_b) break;
      double va = 0, vb = 0;
      if (more_a != more_b || (ta != tb && !(ParseNumber(ta, &va) && ParseNumber(tb, &vb) &&
                                             std::abs(va - vb) <= kCompareTolerance))) {
        return "line " + std::to_string(line) + ": expected '" + want_line + "', found '" +
               got_line + "'";
      }
    }
  }
}

int Write(const std::filesystem::path& dir) {
  const std::vector<GeneratedFile> files = GenerateAssets();
  std::filesystem::create_directories(dir);
  for (const auto& f : files) {
    std::ofstream out(dir / f.name, std::ios::binary);
    out << f.text;
    if (!out) {
      std::fprintf(stderr, "error: cannot write %s\n", (dir / f.name).c_str());
      return 1;
    }
    std::printf("wrote %s\n", (dir / f.name).c_str());
  }
  return 0;
}

int Check(const std::filesystem::path& dir) {
  int stale = 0;
  for (const auto& f : GenerateAssets()) {
    std::string committed;
    const std::filesystem::path path = dir / f.name;
    std::string difference;
    if (!ReadFile(path, &committed)) {
      difference = "missing";
    } else {
      difference = CompareTexts(f.text, committed);
    }
    if (!difference.empty()) {
      ++stale;
      std::fprintf(stderr, "%s: out of date (%s)\n", path.c_str(), difference.c_str());
    }
  }
  if (stale > 0) {
    std::fprintf(stderr,
                 "%d asset file(s) differ from what tools/make_assets generates; rerun "
                 "avalon-make-assets %s and commit the result\n",
                 stale, dir.c_str());
    return 1;
  }
  std::printf("all asset files in %s are up to date\n", dir.c_str());
  return 0;
}

int Verify(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> paths;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".off") paths.push_back(entry.path());
  }
  if (ec || paths.empty()) {
    std::fprintf(stderr, "%s: no .off files to verify\n", dir.c_str());
    return 1;
  }
  std::sort(paths.begin(), paths.end());
  int bad = 0;
  for (const auto& path : paths) {
    std::string text, error;
    AssetMesh mesh;
    if (!ReadFile(path, &text)) {
      std::fprintf(stderr, "%s: cannot read\n", path.c_str());
      ++bad;
      continue;
    }
    if (!ParseOffText(text, &mesh, &error)) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), error.c_str());
      ++bad;
      continue;
    }
    const std::vector<std::string> problems = CheckClosedMesh(mesh);
    for (const auto& p : problems) std::fprintf(stderr, "%s: %s\n", path.c_str(), p.c_str());
    if (!problems.empty()) ++bad;
    std::printf("%s: %zu vertices, %zu triangles, volume %.3f m^3, %s\n", path.c_str(),
                mesh.vertices.size(), mesh.triangles.size(), SignedVolume(mesh),
                problems.empty() ? "closed and outward" : "FAILS");
  }
  return bad == 0 ? 0 : 1;
}

// The checks must be able to fail: each broken mesh must draw the expected complaint.
int SelfTest() {
  auto tetrahedron = [] {
    AssetMesh m;
    m.AddVertex({0, 0, 0});
    m.AddVertex({1, 0, 0});
    m.AddVertex({0, 1, 0});
    m.AddVertex({0, 0, 1});
    m.AddTriangle(0, 2, 1);
    m.AddTriangle(0, 1, 3);
    m.AddTriangle(1, 2, 3);
    m.AddTriangle(0, 3, 2);
    return m;
  };
  struct Case {
    const char* name;
    AssetMesh mesh;
    const char* expected;  // Substring of a problem; empty: no problem expected.
  };
  std::vector<Case> cases;
  cases.push_back({"closed tetrahedron", tetrahedron(), ""});
  {
    AssetMesh m = tetrahedron();
    m.triangles.pop_back();
    cases.push_back({"open tetrahedron", m, "open"});
  }
  {
    AssetMesh m = tetrahedron();
    std::swap(m.triangles[1][1], m.triangles[1][2]);
    cases.push_back({"one face flipped", m, "same direction"});
  }
  {
    AssetMesh m = tetrahedron();
    m.FlipFrom(0);
    cases.push_back({"inside-out tetrahedron", m, "inside-out"});
  }
  {
    AssetMesh m = tetrahedron();
    m.vertices[3].z() = std::numeric_limits<double>::quiet_NaN();
    cases.push_back({"NaN vertex", m, "not finite"});
  }
  cases.push_back({"empty mesh", AssetMesh(), "empty"});
  {
    AssetMesh m = tetrahedron();
    m.vertices[3] = Eigen::Vector3d(0.5, 0.5, 0.0);  // Flat: every face degenerate or tiny.
    cases.push_back({"flattened tetrahedron", m, "degenerate"});
  }
  {
    AssetMesh m = tetrahedron();
    m.vertices[3] = m.vertices[0] + Eigen::Vector3d(0, 0, 1e-5);
    cases.push_back({"coincident vertices", m, "coincide"});
  }
  {
    AssetMesh m = tetrahedron();
    m.AddVertex({5, 5, 5});
    cases.push_back({"stray vertex", m, "used by no triangle"});
  }
  int failures = 0;
  for (const Case& c : cases) {
    const std::vector<std::string> problems = CheckClosedMesh(c.mesh);
    bool ok = false;
    if (std::string(c.expected).empty()) {
      ok = problems.empty();
    } else {
      for (const auto& p : problems) ok = ok || p.find(c.expected) != std::string::npos;
    }
    std::printf("%s: %s -> %s\n", ok ? "ok  " : "FAIL", c.name,
                problems.empty() ? "no problem" : problems.front().c_str());
    if (!ok) ++failures;
  }
  // The OFF reader: truncated and malformed text give an error naming the line.
  struct TextCase {
    const char* name;
    const char* text;
    const char* expected;
  };
  const TextCase text_cases[] = {
      {"truncated file", "OFF\n4 4 0\n0 0 0\n1 0 0\n", "truncated"},
      {"wrong header", "PLY\n", "expected 'OFF'"},
      {"empty file", "", "empty"},
      {"index out of range", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "out of range"},
  };
  for (const TextCase& c : text_cases) {
    AssetMesh m;
    std::string error;
    const bool parsed = ParseOffText(c.text, &m, &error);
    const bool ok = !parsed && error.find(c.expected) != std::string::npos &&
                    error.find("line") != std::string::npos;
    std::printf("%s: %s -> %s\n", ok ? "ok  " : "FAIL", c.name, error.c_str());
    if (!ok) ++failures;
  }
  return failures == 0 ? 0 : 1;
}

int Usage() {
  std::fprintf(stderr,
               "usage: avalon-make-assets OUTPUT_DIR      write the meshes and features.toml\n"
               "       avalon-make-assets --check DIR     fail if DIR's files are out of date\n"
               "       avalon-make-assets --verify DIR    fail if a .off in DIR is not closed\n"
               "       avalon-make-assets --self-test     show that the checks catch bad meshes\n");
  return 2;
}

}  // namespace
}  // namespace avalon

int main(int argc, char** argv) {
  try {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() == 1 && args[0] == "--self-test") return avalon::SelfTest();
    if (args.size() == 2 && args[0] == "--check") return avalon::Check(args[1]);
    if (args.size() == 2 && args[0] == "--verify") return avalon::Verify(args[1]);
    if (args.size() == 1 && !args[0].empty() && args[0][0] != '-') return avalon::Write(args[0]);
    return avalon::Usage();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
