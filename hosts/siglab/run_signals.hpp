// The signals that stop a run: SIGINT (Ctrl-C), SIGTERM (kill, Slurm's time limit), SIGHUP (a
// closed terminal), SIGUSR1 (a scheduler's warning) and SIGPIPE (a closed output pipe). Each sets
// the stop flag the trainer polls, so the run checkpoints and is recorded as interrupted with the
// signal's name instead of dying unrecorded.
#pragma once

#include <atomic>
#include <string>

namespace siglab::cli {

// Installs the handlers; returns the flag they set.
const std::atomic<bool>* install_stop_signals();
// "SIGTERM" ...: the first signal that arrived ("" if none).
std::string stop_signal_name();

}  // namespace siglab::cli
