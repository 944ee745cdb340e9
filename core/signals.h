#pragma once
// Graceful stops: SIGINT, SIGTERM and SIGHUP (a terminal's hangup, unless started ignoring it: nohup) set a flag that
// long-running loops poll at safe points (after an update), so they can write their state and exit 130 instead of dying
// mid-write. A later SIGINT or SIGTERM, of either kind, at least kDuplicateWindowMs after the first stop signal takes
// its default action at once, so a repeated Ctrl-C still kills a stuck process (also under ivrl-sweep, which forwards
// the first as SIGTERM); one sooner is the same request arriving twice (a process group's signal that ivrl-sweep also
// forwards to its runs) and is ignored, as is a later SIGHUP (a terminal closed after a Ctrl-C).

namespace ivrl {

class StopSignals {
 public:
  /// A second signal of the same kind sooner than this after the first is taken as the same request.
  static constexpr int kDuplicateWindowMs = 2000;

  /// Installs the handlers for SIGINT, SIGTERM and (when not ignored) SIGHUP (idempotent).
  static void install();
  /// True once one of them arrived.
  static bool requested();
  /// The first signal that arrived (0: none).
  static int signal();
  /// The first signal that arrived (0: none), forgotten at once: the next one is a first again (a launcher
  /// forwarding every signal; no signal is lost between reading and forgetting).
  static int take();
  /// Forgets an arrived signal (tests).
  static void clear();
};

/// The conventional exit code after a stop by SIGINT: 128 + 2.
inline constexpr int kExitInterrupted = 130;

}  // namespace ivrl
