#include "interruptible.h"

namespace coopt::python {

std::mutex& solverLock() {
  static std::mutex lock;
  return lock;
}

}  // namespace coopt::python
