#include "multistart.h"

#include <cstdio>
#include <filesystem>
#include <random>

namespace coopt {
namespace {

namespace fs = std::filesystem;

std::string absolute(const std::string& path) { return fs::absolute(path).lexically_normal().string(); }

}  // namespace

std::uint64_t startSeed(std::uint64_t seed, int start) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(start)};
  std::uint32_t words[2];
  sequence.generate(words, words + 2);
  // 53 bits at most, so that any JSON reader holds the seed label exactly as a number.
  return ((static_cast<std::uint64_t>(words[0]) << 32) | words[1]) >> 11;
}

std::string startDirectory(const std::string& out, int start) {
  char name[16];
  std::snprintf(name, sizeof name, "%03d", start);
  return (fs::path(out) / "starts" / name).string();
}

std::vector<Job> multistartJobs(const SolveArgs& args, int starts, std::uint64_t seed) {
  SolveArgs portable = args;
  for (std::string& p : portable.plugins) p = absolute(p);
  if (!portable.config.empty()) portable.config = absolute(portable.config);
  const std::string out = absolute(args.out);
  std::vector<Job> jobs;
  for (int i = 0; i < starts; ++i) {
    const std::string seed_i = std::to_string(startSeed(seed, i)), dir = startDirectory(out, i);
    std::vector<std::string> a{"solve"};
    for (const std::string& s : solveArguments(portable)) a.push_back(s);
    const std::vector<std::string> start_args{"--random-guess", seed_i, "--label", "study=multistart",
                                              "--label", "start=" + std::to_string(i), "--label", "seed=" + seed_i,
                                              "--out", dir};
    a.insert(a.end(), start_args.begin(), start_args.end());
    jobs.push_back({a, dir});
  }
  return jobs;
}

}  // namespace coopt
