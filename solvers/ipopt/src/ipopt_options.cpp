#include "coopt/ipopt_options.h"

#include <cmath>
#include <stdexcept>

namespace coopt {

void validate(const IpoptOptions& o) {
  if (!(o.tolerance > 0.0) || !std::isfinite(o.tolerance))
    throw std::invalid_argument("ipopt tolerance must be positive and finite (got " +
                                std::to_string(o.tolerance) + ")");
  if (o.max_iterations < 0)
    throw std::invalid_argument("ipopt max_iterations must be >= 0 (got " +
                                std::to_string(o.max_iterations) + ")");
  if (o.hessian_approximation != "auto" && o.hessian_approximation != "exact" &&
      o.hessian_approximation != "limited-memory")
    throw std::invalid_argument("hessian approximation '" + o.hessian_approximation +
                                "' is not one of: auto, exact, limited-memory");
  if (o.scaling != "auto" && o.scaling != "gradient-based" && o.scaling != "off")
    throw std::invalid_argument("scaling '" + o.scaling + "' is not one of: auto, gradient-based, off");
  if (!(o.bound_relax_factor >= 0.0) || !std::isfinite(o.bound_relax_factor))
    throw std::invalid_argument("ipopt bound_relax_factor must be >= 0 and finite (got " +
                                std::to_string(o.bound_relax_factor) + ")");
  if (o.mumps_mem_percent < 1)
    throw std::invalid_argument("ipopt mumps_mem_percent must be >= 1, as Ipopt doubles it when MUMPS "
                                "runs short (got " + std::to_string(o.mumps_mem_percent) + ")");
  if (o.mumps_pivot_order < 0 || o.mumps_pivot_order > 7)
    throw std::invalid_argument("ipopt mumps_pivot_order must be 0 to 7 (got " +
                                std::to_string(o.mumps_pivot_order) + ")");
  if (!(o.warm_start.feasible >= 0.0) || !std::isfinite(o.warm_start.feasible))
    throw std::invalid_argument("ipopt warm_start.feasible must be >= 0 and finite (got " +
                                std::to_string(o.warm_start.feasible) + ")");
  // Ipopt takes pushes in (0, 0.5]: its bound fractions are of the distance between two bounds.
  for (const auto& [name, push] : {std::pair<const char*, double>{"push", o.warm_start.push},
                                   {"moved_push", o.warm_start.moved_push}})
    if (!(push > 0.0 && push <= 0.5))
      throw std::invalid_argument(std::string("ipopt warm_start.") + name + " must be in (0, 0.5] (got " +
                                  std::to_string(push) + ")");
  // Ipopt aborts the whole process (no status to catch) when it cannot load HSL's MC19,
  // which this scaling needs and Debian's Ipopt lacks; refuse it here instead.
  for (const auto& [name, value] : o.raw)
    if (name == "nlp_scaling_method" && value == "equilibration-based")
      throw std::invalid_argument("ipopt option nlp_scaling_method=equilibration-based needs HSL's MC19 "
                                  "(libhsl), which this Ipopt does not have; use --scaling auto or "
                                  "gradient-based");
  if (o.print_level < 0 || o.print_level > 12)
    throw std::invalid_argument("ipopt print_level must be in 0..12 (got " +
                                std::to_string(o.print_level) + ")");
}

std::pair<std::string, std::string> parseRawOption(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument("ipopt option '" + text + "' is not of the form NAME=VALUE");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace coopt
