#include "plot_runner.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace coopt {
namespace fs = std::filesystem;

namespace {

// $env if set, else the installed copy next to the program, else the source tree's.
std::string findScript(const char* env_name, const std::string& file, const std::string& source) {
  if (const char* env = std::getenv(env_name); env && *env) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = self.parent_path() / ".." / "share" / "coopt" / file;
    if (fs::exists(installed, ec)) return installed.lexically_normal().string();
  }
  return source;
}

int runScript(const std::string& script, const std::vector<std::string>& script_args) {
  const std::string python = COOPT_PYTHON;
  if (!fs::exists(script)) {
    std::cerr << "coopt: the plotting module " << script << " is missing\n";
    return 1;
  }
  std::vector<std::string> args = {python, script};
  args.insert(args.end(), script_args.begin(), script_args.end());
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    std::cerr << "coopt: cannot run " << python << " (install python3-matplotlib)\n";
    return 1;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status)) return 1;
  const int code = WEXITSTATUS(status);
  return code == 0 || code == 2 ? code : 1;
}

}  // namespace

std::string plotScript() { return findScript("COOPT_PLOT_SCRIPT", "coopt_plot.py", COOPT_SOURCE_PLOT_SCRIPT); }

std::string studyPlotScript() {
  return findScript("COOPT_STUDY_PLOT_SCRIPT", "coopt_study_plot.py", COOPT_SOURCE_STUDY_PLOT_SCRIPT);
}

int runPlot(const std::string& directory) { return runScript(plotScript(), {directory}); }

int runStudyPlot(const std::string& kind, const std::string& directory) {
  return runScript(studyPlotScript(), {kind, directory});
}

int runMultistartPlot(const std::string& directory) {
  return runScript(findScript("COOPT_MULTISTART_PLOT_SCRIPT", "multistart_plot.py", COOPT_SOURCE_MULTISTART_PLOT_SCRIPT),
                   {directory});
}

}  // namespace coopt
