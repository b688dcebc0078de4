// The phases replayed in a chain: each later phase starts where the earlier one's replay
// ended, carried through the link (study::ChainedReplay).
#include "coopt/study/phase_chain.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/QR>

#include "coopt/collocated_trajectory.h"

namespace coopt::study {
namespace {

constexpr int kMaxGaussNewtonSteps = 20;

// psi's rows outside their bounds, by how far (zero inside).
Eigen::VectorXd outside(const Eigen::VectorXd& psi, const PhaseLink& link) {
  return psi - psi.cwiseMax(link.lower).cwiseMin(link.upper);
}

// x+ nearest `guess` with psi(x_minus, x+, p) within the link's bounds: Gauss-Newton steps,
// each the least change that meets the linearised rows (a reset map's rows are linear in
// x+, so one step; continuity of some states leaves the others where they were).
Eigen::VectorXd resetStart(const PhaseLink& link, const Eigen::VectorXd& x_minus, const Eigen::VectorXd& guess,
                           const Eigen::VectorXd& params, double& residual) {
  const TermFunction& f = *link.function;
  const int ns = f.numStates();
  Eigen::VectorXd args = Eigen::VectorXd::Zero(f.numArguments()), psi(f.numOutputs());
  args.head(ns) = x_minus;
  args.segment(ns, ns) = guess;
  args.segment(2 * ns, f.numParams()) = params;
  Eigen::MatrixXd jacobian(f.numOutputs(), f.numArguments());
  for (int step = 0;; ++step) {
    f.jacobian(args.data(), psi.data(), jacobian);
    const Eigen::VectorXd r = outside(psi, link);
    residual = r.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(residual)) return args.segment(ns, ns);
    if (residual <= 1e-14 * std::max(1.0, args.segment(ns, ns).lpNorm<Eigen::Infinity>()) ||
        step == kMaxGaussNewtonSteps)
      break;
    const Eigen::MatrixXd by_start = jacobian.middleCols(ns, ns);
    args.segment(ns, ns) -= by_start.completeOrthogonalDecomposition().solve(r);
  }
  return args.segment(ns, ns);
}

}  // namespace

std::vector<ChainedReplay> replayThroughLinks(const CoDesignProblem& problem, const std::vector<TaskReport>& phases,
                                              const Eigen::VectorXd& params, const VerificationOptions& options) {
  std::vector<ChainedReplay> chain;
  if (phases.empty() || !phases.front().report.verification.finite) return chain;
  Eigen::VectorXd end = phases.front().report.verification.sample_x.bottomRows(1).transpose();
  for (size_t k = 1; k < phases.size() && k - 1 < problem.links.size(); ++k) {
    const TrajectoryProblem& spec = problem.tasks[k].problem;
    const SolveReport& r = phases[k].report;
    ChainedReplay replay{phases[k].name, std::numeric_limits<double>::infinity(), spec.headline_tolerance, 0.0, 0.0};
    if (!r.hasIterate() || !end.allFinite()) {
      chain.push_back(replay);
      end.setConstant(std::nan(""));
      continue;
    }
    const Eigen::VectorXd collocated_start = r.trajectory.x.row(0).transpose();
    const Eigen::VectorXd start = resetStart(problem.links[k - 1], end, collocated_start, params, replay.link_residual);
    replay.start_change = (start - collocated_start).lpNorm<Eigen::Infinity>();
    const CollocatedTrajectory collocated(spec.plant, r.options.transcription, r.trajectory);
    const VerificationReport v = verifyOpenLoop(collocated, start, options);
    if (v.finite) {
      replay.deviation = v.max_state_error(spec.headline_state);
      end = v.sample_x.bottomRows(1).transpose();
    } else {
      end.setConstant(std::nan(""));
    }
    chain.push_back(replay);
  }
  return chain;
}

}  // namespace coopt::study
