#include "coopt/io/job_list.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <chrono>
#include <thread>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace coopt::io {
namespace {

namespace fs = std::filesystem;

// Starts one job with its output in dir/log.txt; returns its pid, or -1.
pid_t spawnJob(const std::string& program, const Job& job) {
  std::error_code ec;
  fs::create_directories(job.dir, ec);
  if (ec) return -1;
  fs::remove(fs::path(job.dir) / "outcome.json", ec);  // a job that ends in bad input writes none
  const std::string log = (fs::path(job.dir) / "log.txt").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> args = job.args;
  args.insert(args.begin(), program);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Its own process group: a terminal's Ctrl-C goes to this program alone, which passes it
  // on once (a job that saw it twice would end at once, without its last iterate).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

}  // namespace

std::string currentProgram() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the running program (/proc/self/exe): " + ec.message());
  return self.string();
}

std::vector<int> runJobs(const std::string& program, const std::vector<Job>& jobs, int workers,
                         const std::function<void(size_t, int)>& on_done, const StopToken& stop) {
  if (workers < 1) throw std::invalid_argument("runJobs: needs at least one worker");
  std::vector<int> status(jobs.size(), -1);
  std::map<pid_t, size_t> running;
  size_t next = 0;
  const auto finished = [&](size_t job, int code) {
    status[job] = code;
    if (on_done) on_done(job, code);
  };
  bool passed_on = false;  // the stop, to the running jobs
  for (;;) {
    const bool stopping = stop.stopRequested();
    if ((stopping || next == jobs.size()) && running.empty()) break;
    if (stopping && !passed_on) {
      for (const auto& [pid, job] : running) kill(pid, SIGINT);
      passed_on = true;
    }
    while (!stopping && next < jobs.size() && static_cast<int>(running.size()) < workers) {
      const pid_t pid = spawnJob(program, jobs[next]);
      if (pid > 0)
        running[pid] = next;
      else
        finished(next, -1);
      ++next;
    }
    // Poll our own children by pid (never waitpid(-1), which would reap the host
    // program's other children); a job runs for seconds, so 20 ms of latency is nothing.
    bool any = false;
    for (auto it = running.begin(); it != running.end();) {
      int wstatus = 0;
      const pid_t done = waitpid(it->first, &wstatus, WNOHANG);
      if (done == 0) {
        ++it;
        continue;
      }
      finished(it->second, done > 0 && WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1);
      it = running.erase(it);
      any = true;
    }
    if (!any && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return status;
}

std::string shellQuote(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string("-_./=:,+@%").find(c) != std::string::npos;
  });
  if (plain) return word;
  std::string quoted = "'";
  for (const char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

void writeJobList(const std::string& program_path, const std::vector<Job>& jobs, const std::string& path) {
  const std::string program = shellQuote(program_path);
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write the job list " + path);
  for (const Job& job : jobs) {
    const std::string dir = shellQuote(job.dir), log = shellQuote((fs::path(job.dir) / "log.txt").string());
    const std::string outcome = shellQuote((fs::path(job.dir) / "outcome.json").string());
    out << "mkdir -p " << dir << " && rm -f " << outcome << " && exec " << program;
    for (const std::string& a : job.args) out << ' ' << shellQuote(a);
    out << " > " << log << " 2>&1\n";
  }
  if (!out) throw std::runtime_error("cannot write the job list " + path);
}

}  // namespace coopt::io
