#include "core/signals.h"

#include <time.h>

#include <csignal>
#include <cstdint>
#include <initializer_list>

namespace ivrl {

namespace {

// The process-wide state a signal handler can touch: the stop signal that arrived, and when (monotonic ms).
volatile std::sig_atomic_t g_signal = 0;
std::int64_t g_first_ms = 0;  // written only by the handler (the stop signals are blocked while it runs) and clear()

std::int64_t monotonic_ms() {  // clock_gettime is async-signal-safe
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000 + now.tv_nsec / 1000000;
}

extern "C" void on_stop_signal(int sig) {
  if (g_signal != sig) {
    g_signal = sig;
    g_first_ms = monotonic_ms();
    return;
  }
  // The same kind again. Within the window it is the same request delivered twice (a signal to a process
  // group that a parent, ivrl-sweep, also forwards to its runs): ignored. Later, it is the user insisting: the
  // default action, now (a stuck process dies).
  if (monotonic_ms() - g_first_ms < StopSignals::kDuplicateWindowMs) return;
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // blocked while this handler runs; delivered, and fatal, as it returns
}

}  // namespace

void StopSignals::install() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&action.sa_mask, sig);  // never interrupt each other
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  // A terminal's hangup stops like SIGTERM, unless the process was started to ignore it (nohup, setsid
  // wrappers): that choice is kept.
  struct sigaction hangup {};
  if (sigaction(SIGHUP, nullptr, &hangup) == 0 && hangup.sa_handler != SIG_IGN) sigaction(SIGHUP, &action, nullptr);
}

bool StopSignals::requested() {
  return g_signal != 0;
}

int StopSignals::signal() {
  return static_cast<int>(g_signal);
}

void StopSignals::clear() {
  g_signal = 0;
  g_first_ms = 0;
}

}  // namespace ivrl
