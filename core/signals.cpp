#include "core/signals.h"

#include <csignal>

namespace ivrl {

namespace {

// The one piece of process-wide state a signal handler can touch.
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
  if (g_signal == sig) {  // the second one of the same kind: its default action, now (a stuck process dies)
    std::signal(sig, SIG_DFL);
    std::raise(sig);  // blocked while this handler runs; delivered, and fatal, as it returns
    return;
  }
  g_signal = sig;
}

}  // namespace

void StopSignals::install() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool StopSignals::requested() {
  return g_signal != 0;
}

int StopSignals::signal() {
  return static_cast<int>(g_signal);
}

void StopSignals::clear() {
  g_signal = 0;
}

}  // namespace ivrl
