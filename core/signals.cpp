#include "core/signals.h"

#include <time.h>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <initializer_list>

namespace ivrl {

namespace {

// The process-wide state a signal handler can touch: the first stop signal that arrived, and when (monotonic
// ms; stored before the signal, so whoever sees the signal sees its time). Lock-free atomics: any thread may
// run the handler.
std::atomic<int> g_signal{0};
std::atomic<std::int64_t> g_first_ms{0};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<std::int64_t>::is_always_lock_free);

std::int64_t monotonic_ms() {  // clock_gettime is async-signal-safe
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000 + now.tv_nsec / 1000000;
}

extern "C" void on_stop_signal(int sig) {
  if (g_signal.load() == 0) {
    g_first_ms.store(monotonic_ms());
    int none = 0;
    if (g_signal.compare_exchange_strong(none, sig)) return;  // the first (another thread may race: it lost)
  }
  // A later one, of any kind. Within the window it is the same request delivered twice (a signal to a
  // process group that a parent, ivrl-sweep, also forwards to its runs, perhaps as SIGTERM): ignored. Later,
  // SIGINT or SIGTERM is the user insisting: the default action, now (a stuck process dies). A hangup then
  // (the terminal closed after a Ctrl-C) lets the stop finish.
  if (sig == SIGHUP || monotonic_ms() - g_first_ms.load() < StopSignals::kDuplicateWindowMs) return;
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
  return g_signal.load() != 0;
}

int StopSignals::signal() {
  return g_signal.load();
}

int StopSignals::take() {
  return g_signal.exchange(0);
}

void StopSignals::clear() {
  take();
}

}  // namespace ivrl
