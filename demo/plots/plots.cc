#include "plots.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace avalon {

std::string PlotScriptPath() {
  const char* from_env = std::getenv("AVALON_PLOT_SCRIPT");
  if (from_env != nullptr && *from_env != '\0') return from_env;
  if (std::filesystem::exists(AVALON_PLOT_SCRIPT_SOURCE)) return AVALON_PLOT_SCRIPT_SOURCE;
  return AVALON_PLOT_SCRIPT_INSTALLED;
}

std::vector<std::string> WritePlots(const std::string& telemetry_csv, const std::string& summary,
                                    const std::string& out_dir, const std::string& title) {
  const std::string script = PlotScriptPath();
  // Debian's interpreter, where python3-matplotlib is installed, before another python3 on PATH
  // (a pyenv or venv one would not see it); $AVALON_PYTHON overrides both.
  std::string python = "python3";
  const char* from_env = std::getenv("AVALON_PYTHON");
  if (from_env != nullptr && *from_env != '\0') {
    python = from_env;
  } else if (access("/usr/bin/python3", X_OK) == 0) {
    python = "/usr/bin/python3";
  }
  std::vector<std::string> args = {python,      script,  telemetry_csv, out_dir,
                                   "--summary", summary, "--title",     title};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The script prints the paths it wrote; keep them off stdout, which carries the summary.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    throw std::runtime_error("plots: cannot run " + python +
                             " (install python3-matplotlib: scripts/install-deps)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("plots: " + script + " failed (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                             ") on " + telemetry_csv);
  }
  std::vector<std::string> written;
  for (const char* name : {"motion.png", "actuators.png", "mating.png"}) {
    const std::string path = (std::filesystem::path(out_dir) / name).string();
    if (!std::filesystem::exists(path)) {
      throw std::runtime_error("plots: " + script + " did not write " + path);
    }
    written.push_back(path);
  }
  return written;
}

}  // namespace avalon
