#pragma once
// What the palpate process does about signals: SIGINT, SIGTERM and SIGHUP
// remove the temporaries it holds (core/temporary_paths.hpp) before it dies of
// the signal, and a child started by a sweep dies with its parent.

namespace palpate::cli {

/// Call first in main, before any thread starts: the signals are blocked in
/// every thread and taken by one thread of their own, which removes the
/// registered temporaries, then lets the signal end the process as it would
/// have (so the parent sees the signal in the exit status).
void remove_temporaries_on_signals();

/// When the environment names this process's parent
/// (PALPATE_DIE_WITH_PARENT=<pid>, set by a sweep for its children), asks the
/// kernel for SIGTERM when that parent dies. Returns false when the parent
/// is gone already: the caller should exit.
[[nodiscard]] bool die_with_parent_when_asked();

}  // namespace palpate::cli
