// problem_settings.h: changing a problem without recompiling. `--set KEY=VALUE` and
// `--config FILE.json` name what to change; `coopt describe NAME` lists the keys:
//
//   knots=81  transcription=lgl4  formulation=augmented  time_steps=free  quadrature=collocation
//   bounds.<state|input|param>=LO:HI     e.g. bounds.alpha_m=0.010:0.050 (SI; inf allowed)
//   param.<param>=V                       fix a design parameter (bounds V:V)
//   initial.<state>=V  final.<state>=V    a boundary value (added if the state had none);
//                                         =free drops that state's condition
//   duration=LO:HI  step=LO:HI            bounds on t_f, and on each free step
//   ipopt.<option>=VALUE                  any Ipopt option, as --ipopt
//
// A config file holds the same keys as JSON: {"knots": 41, "bounds": {"alpha_m": [0.01,
// 0.05]}, "final": {"q_y": -3.0}, "ipopt": {"max_iter": 500}}; objects nest with ".", a
// two-number array is LO:HI. Settings apply in order (file, then each --set).
//
// Every value is checked before the solve, and each problem found is a std::invalid_argument
// naming it: an unknown key (with the closest keys), a malformed value, LO > HI, a
// boundary value outside its state's bounds, a file that is not JSON (line and column).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "coopt/ipopt_options.h"
#include "coopt/trajectory_problem.h"

namespace coopt {

using Setting = std::pair<std::string, std::string>;

/// "KEY=VALUE", split at the first '='.
Setting parseSetting(const std::string& text);

/// The settings of a JSON config file, in file order.
std::vector<Setting> readConfigFile(const std::string& path);

/// The same from the file's text; `source` names it in messages.
std::vector<Setting> parseConfig(const std::string& text, const std::string& source);

/// Applies the settings to the problem, its collocation options and the Ipopt options,
/// then checks the result as a whole.
void applySettings(const std::vector<Setting>& settings, TrajectoryProblem& problem,
                   CollocationOptions& collocation, IpoptOptions& ipopt);

/// Every key the problem accepts (ipopt.* stands for any Ipopt option).
std::vector<std::string> settingKeys(const TrajectoryProblem& problem);

}  // namespace coopt
