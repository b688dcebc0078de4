// multistart.h: the starts of `coopt solve NAME --multistart N --seed S`: start i is the
// same solve from the random guess of a seed drawn from (S, i) (coopt/random_guess.h), in
// its own process and its own folder DIR/starts/NNN.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "job_list.h"
#include "solve_args.h"

namespace coopt {

/// The iteration cap of each start unless the user gives --max-iter: a start that has not
/// converged by then rarely does, and a hopeless one would otherwise run to 3000.
constexpr int kMultistartMaxIter = 500;

/// Start i's seed: the same for the same (seed, i) everywhere (std::seed_seq), and
/// unrelated for neighbouring i.
std::uint64_t startSeed(std::uint64_t seed, int start);

/// DIR/starts/NNN, NNN the start's index from 000.
std::string startDirectory(const std::string& out, int start);

/// One job per start: coopt solve <solveArguments(args)> --random-guess SEED_i --label
/// study=multistart --label start=i --label seed=SEED_i --out DIR/starts/NNN, with DIR,
/// --plugin and --config made absolute so each line runs from anywhere.
std::vector<Job> multistartJobs(const SolveArgs& args, int starts, std::uint64_t seed);

}  // namespace coopt
