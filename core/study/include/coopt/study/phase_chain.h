// coopt/study/phase_chain.h: the phases of a solved program replayed in a chain, each later
// phase from where the earlier one's replay ended, carried through the link: the physics
// verified across the impacts, not phase by phase (study::solve fills ProgramReport::chain).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopt/co_design_problem.h"
#include "coopt/open_loop_verification.h"
#include "coopt/study/program_report.h"

namespace coopt::study {

/// The phases replayed in a chain (ChainedReplay; study::solve fills ProgramReport::chain
/// with it): one per phase after the first that follows a replayable one, none when the
/// first phase's own replay is not finite. A phase without an iterate, or after one whose
/// replay failed, gets an infinite deviation.
std::vector<ChainedReplay> replayThroughLinks(const CoDesignProblem& problem, const std::vector<TaskReport>& phases,
                                              const Eigen::VectorXd& params, const VerificationOptions& options = {});

}  // namespace coopt::study
