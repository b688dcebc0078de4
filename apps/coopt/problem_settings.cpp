#include "problem_settings.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace coopt {
namespace {

using nlohmann::json;

[[noreturn]] void bad(const std::string& key, const std::string& what) {
  throw std::invalid_argument("--set " + key + ": " + what);
}

double toNumber(const std::string& key, const std::string& text) {
  if (text == "inf" || text == "+inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || std::isnan(v))
    bad(key, "'" + text + "' is not a number");
  return v;
}

std::pair<double, double> toRange(const std::string& key, const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || text.find(':', colon + 1) != std::string::npos)
    bad(key, "'" + text + "' is not a range LO:HI");
  const double lo = toNumber(key, text.substr(0, colon)), hi = toNumber(key, text.substr(colon + 1));
  if (lo > hi) bad(key, "lower bound " + text.substr(0, colon) + " is above upper bound " + text.substr(colon + 1));
  return {lo, hi};
}

int toKnots(const std::string& key, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || v < 2 || v > 100000)
    bad(key, "'" + text + "' is not a knot count in 2..100000");
  return static_cast<int>(v);
}

int indexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

// Levenshtein distance, for "did you mean".
size_t distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

[[noreturn]] void unknown(const std::string& key, const TrajectoryProblem& problem) {
  std::vector<std::string> keys = settingKeys(problem);
  std::stable_sort(keys.begin(), keys.end(), [&](const std::string& a, const std::string& b) {
    return distance(key, a) < distance(key, b);
  });
  std::string closest;
  for (size_t i = 0; i < std::min<size_t>(3, keys.size()); ++i) closest += (i ? ", " : "") + keys[i];
  throw std::invalid_argument("--set " + key + ": unknown key (closest: " + closest +
                              "; coopt describe " + problem.name + " lists them all)");
}

// Sets (or with "free" removes) the unit row of `bc` on `state`.
void setCondition(LinearKnotConstraint& bc, int state, const std::string& key, const std::string& value) {
  int row = -1;
  for (int r = 0; r < bc.rows(); ++r)
    if (bc.A(r, state) == 1.0 && bc.A.row(r).cwiseAbs().sum() == 1.0) row = r;
  if (value == "free") {
    if (row < 0) bad(key, "has no condition to free");
    const int keep = bc.rows() - 1;
    for (int r = row; r < keep; ++r) bc.A.row(r) = bc.A.row(r + 1), bc.b(r) = bc.b(r + 1);
    bc.A.conservativeResize(keep, Eigen::NoChange);
    bc.b.conservativeResize(keep);
    return;
  }
  const double v = toNumber(key, value);
  if (!std::isfinite(v)) bad(key, "a boundary value must be finite");
  if (row < 0) {
    row = bc.rows();
    bc.A.conservativeResize(row + 1, Eigen::NoChange);
    bc.b.conservativeResize(row + 1);
    bc.A.row(row).setZero();
    bc.A(row, state) = 1.0;
  }
  bc.b(row) = v;
}

// A boundary value outside its state's bounds can never be met.
void checkConditions(const TrajectoryProblem& p) {
  const std::vector<std::string> states = p.plant->stateNames();
  for (const auto& [which, bc] : {std::pair<const char*, const LinearKnotConstraint*>{"initial", &p.initial},
                                  {"final", &p.final}})
    for (int r = 0; r < bc->rows(); ++r)
      for (int s = 0; s < bc->A.cols(); ++s)
        if (bc->A(r, s) == 1.0 && bc->A.row(r).cwiseAbs().sum() == 1.0 &&
            (bc->b(r) < p.state_bounds.lower(s) || bc->b(r) > p.state_bounds.upper(s))) {
          std::ostringstream m;
          m << which << "." << states[s] << " = " << bc->b(r) << " lies outside the bounds of " << states[s]
            << " [" << p.state_bounds.lower(s) << ", " << p.state_bounds.upper(s) << "]";
          throw std::invalid_argument(m.str());
        }
}

void flatten(const json& j, const std::string& prefix, std::vector<Setting>& out, const std::string& path,
             int depth = 0) {
  if (depth > 4) throw std::invalid_argument(path + ": " + prefix + " nests deeper than any key");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    const json& v = it.value();
    if (v.is_object()) {
      flatten(v, key, out, path, depth + 1);
    } else if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number()) {
      std::ostringstream s;
      s.precision(17);
      s << v[0].get<double>() << ":" << v[1].get<double>();
      out.emplace_back(key, s.str());
    } else if (v.is_string()) {
      out.emplace_back(key, v.get<std::string>());
    } else if (v.is_number_integer()) {
      out.emplace_back(key, std::to_string(v.get<long long>()));
    } else if (v.is_number()) {
      std::ostringstream s;
      s.precision(17);
      s << v.get<double>();
      out.emplace_back(key, s.str());
    } else {
      throw std::invalid_argument(path + ": " + key + " must be a number, a string, [LO, HI] or an object");
    }
  }
}

}  // namespace

Setting parseSetting(const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set " + text + ": expected KEY=VALUE");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

std::vector<Setting> readConfigFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot be read");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parseConfig(buffer.str(), path);
}

std::vector<Setting> parseConfig(const std::string& text, const std::string& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, column = 1;
      else ++column;
    }
    throw std::invalid_argument(path + ": not JSON at line " + std::to_string(line) + ", column " +
                                std::to_string(column));
  } catch (const json::exception& e) {  // e.g. a number too large for a double (found by fuzzing)
    throw std::invalid_argument(path + ": not usable JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw std::invalid_argument(path + ": must hold a JSON object of settings");
  std::vector<Setting> out;
  flatten(j, "", out, path);
  return out;
}

std::vector<std::string> settingKeys(const TrajectoryProblem& p) {
  if (!p.plant) return {};
  std::vector<std::string> keys = {"knots", "transcription", "formulation", "time_steps", "quadrature",
                                   "duration", "step"};
  const std::vector<std::string> states = p.plant->stateNames(), inputs = p.plant->inputNames(),
                                 params = p.plant->paramNames();
  for (const auto* names : {&states, &inputs, &params})
    for (const std::string& n : *names) keys.push_back("bounds." + n);
  for (const std::string& n : params) keys.push_back("param." + n);
  for (const std::string& n : states) keys.push_back("initial." + n);
  for (const std::string& n : states) keys.push_back("final." + n);
  keys.push_back("ipopt.<option>");
  return keys;
}

void applySettings(const std::vector<Setting>& settings, TrajectoryProblem& p, CollocationOptions& c,
                   IpoptOptions& ipopt) {
  validate(p);  // a malformed problem (a plugin's, without a plant) is refused before it is read
  const std::vector<std::string> states = p.plant->stateNames(), inputs = p.plant->inputNames(),
                                 params = p.plant->paramNames();
  for (const auto& [key, value] : settings) {
    const size_t dot = key.find('.');
    const std::string head = key.substr(0, dot), name = dot == std::string::npos ? "" : key.substr(dot + 1);
    try {
      if (key == "knots") c.knots = toKnots(key, value);
      else if (key == "transcription") c.transcription = parseTranscription(value);
      else if (key == "formulation") c.formulation = parseFormulation(value);
      else if (key == "time_steps") c.time_steps = parseTimeSteps(value);
      else if (key == "quadrature") c.quadrature = parseQuadrature(value);
      else if (key == "duration") std::tie(p.min_duration, p.max_duration) = toRange(key, value);
      else if (key == "step") std::tie(p.min_step, p.max_step) = toRange(key, value);
      else if (head == "ipopt" && !name.empty()) ipopt.raw.emplace_back(name, value);
      else if (head == "bounds" && indexOf(states, name) >= 0)
        std::tie(p.state_bounds.lower(indexOf(states, name)), p.state_bounds.upper(indexOf(states, name))) =
            toRange(key, value);
      else if (head == "bounds" && indexOf(inputs, name) >= 0)
        std::tie(p.input_bounds.lower(indexOf(inputs, name)), p.input_bounds.upper(indexOf(inputs, name))) =
            toRange(key, value);
      else if (head == "bounds" && indexOf(params, name) >= 0)
        std::tie(p.param_bounds.lower(indexOf(params, name)), p.param_bounds.upper(indexOf(params, name))) =
            toRange(key, value);
      else if (head == "param" && indexOf(params, name) >= 0)
        p.param_bounds.lower(indexOf(params, name)) = p.param_bounds.upper(indexOf(params, name)) =
            toNumber(key, value);
      else if (head == "initial" && indexOf(states, name) >= 0) setCondition(p.initial, indexOf(states, name), key, value);
      else if (head == "final" && indexOf(states, name) >= 0) setCondition(p.final, indexOf(states, name), key, value);
      else unknown(key, p);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      if (what.rfind("--set ", 0) == 0) throw;
      bad(key, what);  // from the option parsers: name the key too
    }
  }
  validate(p);
  checkConditions(p);
}

}  // namespace coopt
