#include "interrupt.h"

#include <csignal>

#include <unistd.h>

#include "exit_code.h"

namespace coopt {
namespace {

// Reached by the handler without touching the token's shared pointer; the token returned
// by installInterruptHandlers, never destroyed, keeps it alive (a signal can come during exit).
std::atomic<bool>* g_stop = nullptr;

// Only async-signal-safe calls: a lock-free exchange, write(2) and _exit(2).
extern "C" void onInterrupt(int) {
  if (g_stop->exchange(true)) _exit(kInterrupted);  // the second signal: at once
  static const char message[] = "\ncoopt: interrupted: stopping at the next iteration (again to end at once)\n";
  const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
  (void)ignored;
}

}  // namespace

StopToken installInterruptHandlers() {
  static const StopToken* const token = new StopToken(StopToken::create());
  if (!g_stop) {
    g_stop = token->flag();
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;  // waitpid and file writes carry on; the solves poll the token
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
  }
  return *token;
}

}  // namespace coopt
