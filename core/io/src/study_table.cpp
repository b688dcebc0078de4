#include "coopt/io/study_table.h"

#include "coopt/io/atomic_file.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace coopt::io {
namespace {

using study::ParetoMeasure;
using study::ParetoRow;
using study::PointResult;
using study::SweepSpec;

namespace fs = std::filesystem;

// NaN (not measured, not solved) is an empty field.
std::string number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string paramHeader(const StudyColumns& c) {
  std::string h;
  for (const std::string& n : c.param_names) h += "," + n;
  return h;
}

std::string paramFields(const StudyColumns& c, const PointResult& p) {
  std::string f;
  for (size_t i = 0; i < c.param_names.size(); ++i) f += "," + number(static_cast<Eigen::Index>(i) < p.run.params.size() ? p.run.params(static_cast<Eigen::Index>(i)) : NAN);
  return f;
}

}  // namespace

std::vector<double> objectiveSlopes(const std::vector<PointResult>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> slope(n, NAN);
  auto good = [&](int i) { return i >= 0 && i < n && p[i].verified(); };
  for (int i = 0; i < n; ++i) {
    if (!good(i)) continue;
    const int a = good(i - 1) ? i - 1 : i, b = good(i + 1) ? i + 1 : i;
    if (a == b || p[b].value == p[a].value) continue;
    slope[i] = (p[b].run.solver.objective - p[a].run.solver.objective) / (p[b].value - p[a].value);
  }
  return slope;
}

std::string sweepTable(const StudyColumns& c, const SweepSpec& spec, const std::vector<PointResult>& points) {
  const std::vector<double> slope = objectiveSlopes(points);
  std::ostringstream s;
  s << "index,param,mode,value,value_display,display_unit,display_scale,status,verified,objective_name,"
       "objective_display_unit,objective_display_scale,objective,t_f"
    << paramHeader(c) << ",iterations,wall_time,warm_from,fd_slope,sensitivity\n";
  for (size_t i = 0; i < points.size(); ++i) {
    const PointResult& p = points[i];
    s << p.index << "," << spec.param << "," << study::toString(spec.mode) << "," << number(p.value) << ","
      << number(p.value * c.param_display_scale) << "," << c.param_unit << "," << number(c.param_display_scale) << ","
      << statusName(p.run.solver.status) << "," << (p.verified() ? 1 : 0) << "," << c.objective_name << "," << c.objective_display_unit << ","
      << number(c.objective_display_scale) << "," << number(p.run.solver.objective) << ","
      << number(p.run.final_time) << paramFields(c, p) << "," << p.run.solver.iterations << "," << number(p.run.solver.wall_time) << ","
      << p.warm_from << "," << number(slope[i]) << "," << number(p.sensitivity) << "\n";
  }
  return s.str();
}

std::string paretoTable(const StudyColumns& c, const ParetoMeasure& m, const std::vector<ParetoRow>& rows) {
  const bool param = m.kind == ParetoMeasure::Kind::kParam;
  const double scale = param ? c.param_display_scale : 1.0;
  const std::string display_unit = param ? c.param_unit : m.unit;
  std::ostringstream s;
  s << "index,epsilon,status,verified,dominated,on_front,f1_name,objective_display_unit,"
       "objective_display_scale,f1,f2_name,f2,f2_unit,f2_display,f2_display_unit,"
       "display_unit,display_scale,t_f"
    << paramHeader(c) << ",iterations,wall_time,warm_from\n";
  for (const ParetoRow& r : rows) {
    const PointResult& p = r.result;
    s << p.index << "," << number(p.value) << "," << statusName(p.run.solver.status) << "," << (p.verified() ? 1 : 0) << ","
      << (r.dominated ? 1 : 0) << "," << (r.onFront() ? 1 : 0) << "," << c.objective_name << ","
      << c.objective_display_unit << "," << number(c.objective_display_scale) << "," << number(p.run.solver.objective) << ","
      << m.name << "," << number(r.f2) << "," << m.unit << "," << number(r.f2 * scale) << "," << display_unit << ","
      << c.param_unit << "," << number(c.param_display_scale) << "," << number(p.run.final_time) << paramFields(c, p)
      << "," << p.run.solver.iterations << "," << number(p.run.solver.wall_time) << "," << p.warm_from << "\n";
  }
  return s.str();
}

void writeSweepTable(const std::string& path, const StudyColumns& columns, const SweepSpec& spec,
                     const std::vector<PointResult>& points) {
  writeFileAtomically(path, sweepTable(columns, spec, points));
}

void writeParetoTable(const std::string& path, const StudyColumns& columns, const ParetoMeasure& measure,
                      const std::vector<ParetoRow>& rows) {
  writeFileAtomically(path, paretoTable(columns, measure, rows));
}

}  // namespace coopt::io
