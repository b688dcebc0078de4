#include "coopt/random_guess.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "coopt/typical_magnitude.h"

namespace coopt {
namespace {

constexpr double kPi = 3.14159265358979323846;

// std::mt19937_64 is specified to the bit, std::uniform_real_distribution is not (libstdc++
// and libc++ differ): the 53 high bits as a fraction keep a seed's guess the same everywhere.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double symmetric() { return 2.0 * (*this)() - 1.0; }                             // [-1, 1)

 private:
  std::mt19937_64 engine_;
};

bool finiteBound(double b) { return std::abs(b) < kNoBound; }

double clip(double v, double lower, double upper) { return std::min(std::max(v, lower), upper); }

// A smooth curve over s in [0, 1] with |value| <= 1: random amplitudes and phases of the
// first `modes` sines, the higher ones weaker so the curve stays smooth.
Eigen::VectorXd smoothCurve(Uniform& uniform, const Eigen::VectorXd& s, int modes) {
  Eigen::VectorXd curve = Eigen::VectorXd::Zero(s.size());
  double total_weight = 0.0;
  for (int m = 1; m <= modes; ++m) {
    const double weight = 1.0 / m, amplitude = uniform.symmetric(), phase = 2.0 * kPi * uniform();
    curve += weight * amplitude * (m * kPi * s.array() + phase).sin().matrix();
    total_weight += weight;
  }
  return total_weight > 0.0 ? Eigen::VectorXd(curve / total_weight) : curve;
}

// Each column moved by its own curve, scaled by its typical magnitude, then clipped.
void perturbColumns(Eigen::MatrixXd& values, const Box& bounds, const Eigen::VectorXd& s, Uniform& uniform,
                    const RandomGuessOptions& o) {
  for (Eigen::Index c = 0; c < values.cols(); ++c) {
    const double lower = bounds.lower(c), upper = bounds.upper(c);
    const double typical = typicalMagnitude(lower, upper, values.col(c).cwiseAbs().maxCoeff());
    values.col(c) += o.amplitude * typical * smoothCurve(uniform, s, o.modes);
    for (Eigen::Index k = 0; k < values.rows(); ++k) values(k, c) = clip(values(k, c), lower, upper);
  }
}

}  // namespace

Trajectory randomGuess(const TrajectoryProblem& problem, int knots, std::uint64_t seed, const RandomGuessOptions& o) {
  if (knots < 2) throw std::invalid_argument("randomGuess: needs 2 or more knots");
  if (!problem.initial_guess) throw std::invalid_argument("randomGuess: problem '" + problem.name + "' has no guess");
  const Trajectory base = problem.initial_guess(knots);
  Uniform uniform(seed);

  double duration = base.duration();
  if (!(duration > 0.0)) duration = finiteBound(problem.max_duration) ? 0.5 * (problem.min_duration + problem.max_duration) : 1.0;
  duration *= std::pow(o.duration_factor, uniform.symmetric());
  duration = clip(duration, problem.min_duration, problem.max_duration);

  Trajectory g;
  g.t = Eigen::VectorXd::LinSpaced(knots, 0.0, duration);
  // The guess's own shape on this mesh (a problem may give fewer or more rows).
  const Eigen::VectorXd base_times = base.duration() > 0.0 ? Eigen::VectorXd(g.t * (base.duration() / duration))
                                                           : Eigen::VectorXd::Zero(knots);
  const Trajectory shape = base.numKnots() >= 2 ? resample(base, base_times) : base;
  g.x = shape.x;
  g.u = shape.u;
  const Eigen::VectorXd s = Eigen::VectorXd::LinSpaced(knots, 0.0, 1.0);
  perturbColumns(g.x, problem.state_bounds, s, uniform, o);
  perturbColumns(g.u, problem.input_bounds, s, uniform, o);

  g.p = base.p;
  for (Eigen::Index j = 0; j < g.p.size(); ++j) {
    const double lower = problem.param_bounds.lower(j), upper = problem.param_bounds.upper(j);
    if (finiteBound(lower) && finiteBound(upper)) {
      g.p(j) = lower + uniform() * (upper - lower);
    } else {
      g.p(j) += o.amplitude * typicalMagnitude(lower, upper, std::abs(g.p(j))) * uniform.symmetric();
      g.p(j) = clip(g.p(j), lower, upper);
    }
  }
  return g;
}

}  // namespace coopt
