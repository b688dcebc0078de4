// tasks_module.cpp: the multi-task half of coopt._coopt: conversions only, the solves run as
// every solve from Python does (interruptible.h: the GIL released, Ctrl-C, the solver lock).
#include <sstream>
#include <tuple>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "coopt/io/problem_description.h"
#include "coopt/study/price_of_sharing.h"
#include "interruptible.h"
#include "problems.h"
#include "tasks.h"

namespace py = pybind11;

namespace coopt::python {

void bindTasks(py::module_& m) {
  m.def("co_design_problems", [] {
    std::vector<std::tuple<std::string, std::string>> v;
    for (const MultiTaskEntry& e : registry().multiTaskEntries()) v.emplace_back(e.name, e.summary);
    return v;
  });
  m.def(
      "describe_tasks",
      [](const std::string& name) {
        const MultiTaskEntry* entry = registry().findTasks(name);
        if (!entry) throw std::invalid_argument("unknown problem of several tasks '" + name + "'");
        CoDesignProblem problem = entry->make();
        validate(problem);
        std::ostringstream out;
        io::describeTasks(out, problem);
        return out.str();
      },
      py::arg("name"));

  py::class_<NativeTasks, std::shared_ptr<NativeTasks>>(m, "NativeTasks")
      .def_property_readonly("name", [](const NativeTasks& t) { return t.report().name; })
      .def_property_readonly("combination", [](const NativeTasks& t) { return toString(t.report().combination); })
      .def_property_readonly("status", [](const NativeTasks& t) { return statusName(t.report().solver.status); })
      .def_property_readonly("message", [](const NativeTasks& t) { return t.report().solver.message; })
      .def_property_readonly("converged", [](const NativeTasks& t) { return t.report().solver.converged(); })
      .def_property_readonly("verified", [](const NativeTasks& t) { return t.report().verified(); })
      .def_property_readonly("objective", [](const NativeTasks& t) { return t.report().solver.objective; })
      .def_property_readonly("iterations", [](const NativeTasks& t) { return t.report().solver.iterations; })
      .def_property_readonly("wall_time", [](const NativeTasks& t) { return t.report().solver.wall_time; })
      .def_property_readonly("params", [](const NativeTasks& t) -> const Eigen::VectorXd& { return t.report().params; })
      .def_property_readonly("param_names", &NativeTasks::paramNames)
      .def_property_readonly("phased", [](const NativeTasks& t) { return t.problem().phased(); })
      .def_property_readonly("tasks",
                             [](const NativeTasks& t) {
                               std::vector<std::tuple<std::string, double, bool>> v;
                               for (const study::TaskReport& k : t.report().tasks)
                                 v.emplace_back(k.name, k.weight, k.resolved_at_design);
                               return v;
                             })
      .def_property_readonly("results", &NativeTasks::results)
      .def_property_readonly("links", [](const NativeTasks& t) {
        std::vector<std::tuple<std::string, double, double, bool>> v;
        for (const study::LinkCheck& l : t.report().links) v.emplace_back(l.name, l.residual, l.tolerance, l.passed());
        return v;
      })
      .def_property_readonly("chain", [](const NativeTasks& t) {
        std::vector<std::tuple<std::string, double, double, bool>> v;
        for (const study::ChainedReplay& c : t.report().chain) v.emplace_back(c.phase, c.deviation, c.tolerance, c.passed());
        return v;
      });

  m.def(
      "solve_program",
      [](const io::SolveRequest& request, const std::string& combination) {
        const StopToken stop = StopToken::create();
        return runInterruptibly(
            stop, [&] { return solve(request, combination, stop); },
            [](const std::shared_ptr<NativeTasks>& result, py::error_already_set& e) {
              py::setattr(e.value(), "result", py::cast(result));
            });
      },
      py::arg("request"), py::arg("combination"));

  // B's front against the others: a list of points, each point's shared solve a NativeTasks.
  py::class_<NativeFrontPoint>(m, "NativeFrontPoint")
      .def_readonly("epsilon", &NativeFrontPoint::epsilon)
      .def_readonly("constrained", &NativeFrontPoint::constrained)
      .def_readonly("others", &NativeFrontPoint::others)
      .def_readonly("result", &NativeFrontPoint::result);
  m.def(
      "task_front",
      [](const io::SolveRequest& request, const std::string& task, int points, bool continuation) {
        const StopToken stop = StopToken::create();
        return runInterruptibly(stop, [&] { return taskFront(request, task, points, continuation, stop); });
      },
      py::arg("request"), py::arg("task"), py::arg("points"), py::arg("continuation"));

  // Each task alone, with the edits and options of the shared solve.
  m.def(
      "price_of_sharing",
      [](const NativeTasks& shared) {
        if (shared.problem().phased())
          throw std::invalid_argument(shared.problem().name + " is phased: one trajectory, no price of sharing");
        study::SolveOptions options = shared.options();
        options.stop = StopToken::create();
        const std::vector<study::SharingPrice> prices = runInterruptibly(
            options.stop, [&] { return study::priceOfSharing(shared.problem(), shared.report(), options); });
        py::list rows;
        for (const study::SharingPrice& p : prices) {
          py::dict d;
          d["task"] = p.task;
          d["shared"] = p.shared;
          d["own"] = p.own;
          d["own_params"] = p.own_params;
          d["own_good"] = p.own_good;
          rows.append(d);
        }
        return rows;
      },
      py::arg("shared"));
}

}  // namespace coopt::python
