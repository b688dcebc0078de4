#include "bat_perch_robust/bat_perch_robust.h"

#include <cmath>

#include "bat_perch/bat_perch.h"

namespace coopt {
namespace bat_perch_robust {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSteepPitch = -1.3;  // rad, about -74.5 degrees

}  // namespace

TrajectoryProblem makeTask(const std::string& name, double pitch, double rate) {
  TrajectoryProblem p = bat_perch::makeProblem();  // plant, bounds, final conditions, cost, drawing
  p.name = "bat_perch_robust." + name;
  p.description = "bat perch from q_y(0) = " + std::to_string(pitch) + " rad, qd_y(0) = " + std::to_string(rate) +
                  " rad/s";
  p.initial.b = Eigen::Vector2d(pitch, rate);  // the rows are q_y and qd_y (bat_perch.cpp)
  // The bat's guess, its pitch line starting where this task starts: it knows the start,
  // not the answer.
  p.initial_guess = [bat = p.initial_guess, pitch](int knots) {
    Trajectory g = bat(knots);
    const double end = g.x(g.numKnots() - 1, 0);
    for (int k = 0; k < g.numKnots(); ++k) g.x(k, 0) = pitch + (end - pitch) * k / (g.numKnots() - 1.0);
    return g;
  };
  // The thesis' 266 ms is the thesis start's alone.
  if (rate != 0.0 || pitch != -kPi / 3.0) p.reference = ReferenceObjective{};
  return p;
}

CoDesignProblem makeProblem(TaskCombination combination) {
  CoDesignProblem m;
  m.name = "bat_perch_robust";
  m.description = "one set of link masses for the bat perch from three starts (thesis, steep, backspin)";
  m.tasks = {{"thesis", makeTask("thesis", -kPi / 3.0, 0.0), 1.0},
             {"steep", makeTask("steep", kSteepPitch, 0.0), 1.0},
             {"backspin", makeTask("backspin", -kPi / 3.0, 3.0), 1.0}};
  // Starting against the turn, or with heavier wings (the worst case's design), the wing
  // rides its +-pi/2 stop: the Hermite cubics cross it between the knots by 2e-4 of its
  // magnitude unless the midpoints are bounded too.
  for (Task& task : m.tasks) task.problem.defaults.bound_midpoints = true;
  m.combination = combination;
  return m;
}

}  // namespace bat_perch_robust

namespace problems {
void register_bat_perch_robust(ProblemRegistry& registry) {
  registry.addTasks(MultiTaskEntry{"bat_perch_robust",
                              "one set of bat link masses for three perching starts (tasks sharing the design)",
                              [] { return bat_perch_robust::makeProblem(); }});
}
}  // namespace problems
}  // namespace coopt
