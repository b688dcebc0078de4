// interruptible.h: running a solve (or a whole study) from Python with the GIL released, so
// that other Python threads run meanwhile, and Ctrl-C still works.
//
// Python's own SIGINT handler only sets a flag that the interpreter checks between
// bytecodes, which never run while C++ solves. So the work runs on a worker thread, and the
// calling thread waits for it with the GIL released, taking the GIL every 50 ms to run
// Python's pending signal handlers (PyErr_CheckSignals). When one raises (KeyboardInterrupt,
// or whatever the user's handler raises), the stop token is requested: the solver ends at
// its next iteration, nothing is written, and the exception is raised here once the worker
// has finished. Signal handlers run only on Python's main thread; called from another
// thread, the work is simply not interruptible by a signal.
//
// MUMPS, Ipopt's linear solver, is not thread-safe: works run one at a time in the process
// (a second Python thread's solve waits for the first).
#pragma once

#include <chrono>
#include <exception>
#include <future>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include <pybind11/pybind11.h>

#include "coopt/stop_token.h"

namespace coopt::python {

/// The lock every solve holds while it runs (see the file comment).
std::mutex& solverLock();

/// Runs work() as the file comment says and returns its value. Interrupted, it calls
/// on_interrupt(value, exception) first, so that the exception can carry what the work
/// returned (a solve's last iterate), then raises the exception.
template <typename Work, typename OnInterrupt>
auto runInterruptibly(const StopToken& stop, Work work, OnInterrupt on_interrupt) -> decltype(work()) {
  namespace py = pybind11;
  using Result = decltype(work());
  std::packaged_task<Result()> task([&work] {
    const std::lock_guard<std::mutex> lock(solverLock());
    return work();
  });
  std::future<Result> done = task.get_future();
  std::optional<py::error_already_set> raised;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      py::gil_scoped_acquire acquire;
      if (!raised && PyErr_CheckSignals() != 0) {
        raised.emplace();  // fetches the pending exception
        stop.requestStop();
      }
    }
    worker.join();
  }
  if (!raised) return done.get();
  try {
    on_interrupt(done.get(), *raised);
  } catch (const std::exception& e) {  // the work's own failure says less than the interrupt
    PySys_WriteStderr("coopt: %s\n", e.what());
  }
  throw *raised;
}

template <typename Work>
auto runInterruptibly(const StopToken& stop, Work work) -> decltype(work()) {
  return runInterruptibly(stop, std::move(work), [](const auto&, pybind11::error_already_set&) {});
}

}  // namespace coopt::python
