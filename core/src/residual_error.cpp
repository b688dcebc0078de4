#include "coopt/residual_error.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/quadrature/gauss.hpp>

namespace coopt {

ResidualErrors integratedResidual(const CollocatedTrajectory& c) {
  using Rule = boost::math::quadrature::gauss<double, 10>;  // even: abscissae come in +- pairs
  const Plant& plant = c.plant();
  const Trajectory& nodes = c.nodes();
  const int nx = plant.numStates(), nu = plant.numInputs();
  const Eigen::VectorXd range = nodes.x.colwise().maxCoeff() - nodes.x.colwise().minCoeff();
  Eigen::VectorXd scale = range;
  for (int j = 0; j < nx; ++j)
    if (!(range(j) > 1e-12)) scale(j) = 1.0;

  ResidualErrors out;
  Eigen::VectorXd x(nx), xdot(nx), u(nu), f(nx), integral(nx);
  for (int i = 0; i < c.numIntervals(); ++i) {
    const double t0 = c.knotTime(i), h = c.knotTime(i + 1) - t0;
    integral.setZero();
    for (size_t k = 0; k < Rule::abscissa().size(); ++k)
      for (const double side : {-1.0, 1.0}) {
        const double t = t0 + 0.5 * h * (1.0 + side * Rule::abscissa()[k]);
        c.evaluate(i, t, x, xdot, u);
        plant.dynamics(x.data(), u.data(), nodes.p.data(), f.data());
        integral += (0.5 * h * Rule::weights()[k]) * (xdot - f).cwiseAbs();
      }
    const double e = integral.cwiseQuotient(scale).maxCoeff();
    const double ei = integral.allFinite() ? e : std::numeric_limits<double>::quiet_NaN();
    out.per_interval.push_back(ei);
    out.sum += ei;
    out.max = (std::isnan(ei) || std::isnan(out.max)) ? std::numeric_limits<double>::quiet_NaN()
                                                       : std::max(out.max, ei);
  }
  return out;
}

}  // namespace coopt
