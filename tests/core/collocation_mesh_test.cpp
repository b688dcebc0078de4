// Non-uniform meshes (CollocationOptions::mesh): their validation, the steps they give, and
// that a mesh equal to the uniform one solves the same problem as none.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "brachistochrone/brachistochrone.h"
#include "coopt/phase_collocation.h"
#include "study/solve_with.h"

namespace coopt {
namespace {

std::string meshError(const std::vector<double>& mesh) {
  try {
    validateMesh(mesh);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(CollocationMesh, NamesWhatIsWrongWithAMesh) {
  EXPECT_EQ(meshError({0.0, 0.3, 1.0}), "");
  EXPECT_EQ(meshError({0.0}), "a mesh needs at least 2 knots, 0 and 1 (got 1)");
  EXPECT_EQ(meshError({0.1, 0.5, 1.0}), "a mesh starts at 0 (its first knot is 0.1)");
  EXPECT_EQ(meshError({0.0, 0.5, 0.9}), "a mesh ends at 1 (its last knot is 0.9)");
  EXPECT_EQ(meshError({0.0, 0.5, 0.5, 1.0}), "a mesh increases: knot 2 (0.5) is not above knot 1 (0.5)");
  EXPECT_EQ(meshError({0.0, NAN, 1.0}), "mesh knot 1 is not finite");
  CollocationOptions options;
  options.mesh = {0.0, 0.5, 1.0};
  EXPECT_EQ(meshKnots(options, 81), 3);
  options.knots = 4;
  EXPECT_THROW(meshKnots(options, 81), std::invalid_argument);
  EXPECT_THROW(PhaseCollocation(brachistochrone::makeProblem(), options), std::invalid_argument);
}

TEST(CollocationMesh, EqualStepsFollowTheMesh) {
  const std::vector<double> mesh = {0.0, 0.1, 0.15, 0.5, 0.8, 1.0};
  for (const Transcription t : {Transcription::kTrapezoid, Transcription::kHermiteSimpson, Transcription::kLobatto4}) {
    CollocationOptions options;
    options.transcription = t;
    options.mesh = mesh;
    PhaseCollocation nlp(brachistochrone::makeProblem(), options);
    ASSERT_EQ(nlp.numKnots(), 6);
    Eigen::VectorXd z = nlp.initialPoint();
    const Trajectory tr = nlp.trajectory(z.data());
    const double tf = tr.t(tr.numKnots() - 1);
    const int per_interval = (tr.numKnots() - 1) / (nlp.numKnots() - 1);  // nodes after each knot
    for (int k = 0; k < nlp.numKnots(); ++k)
      EXPECT_NEAR(tr.t(k * per_interval) / tf, mesh[k], 1e-15) << toString(t) << " knot " << k;
  }
}

TEST(CollocationMesh, TheUniformMeshGivenSolvesAsNone) {
  const TrajectoryProblem p = brachistochrone::makeProblem();
  CollocationOptions none = p.defaults, given = p.defaults;
  for (int k = 0; k < none.knots; ++k) given.mesh.push_back(static_cast<double>(k) / (none.knots - 1));
  given.knots = 0;
  const study::SolveReport a = solveWith(p, none), b = solveWith(p, given);
  ASSERT_TRUE(a.good() && b.good());
  EXPECT_NEAR(a.solver.objective, b.solver.objective, 1e-12);
  EXPECT_EQ(a.solver.iterations, b.solver.iterations);
  EXPECT_EQ(b.options.mesh, given.mesh);
}

}  // namespace
}  // namespace coopt
