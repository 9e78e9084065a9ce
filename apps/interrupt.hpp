#pragma once
// SIGINT / SIGTERM during a run: the first one asks the frame loop to stop after the current
// frame (the run then writes its outputs and exits 128 + signal); a second one exits at once.
namespace hf::cli {

/// Installs the handlers (once per process).
void install_interrupt_handlers();
/// The signal that asked to stop (SIGINT, SIGTERM), or 0.
int interrupt_signal();

}  // namespace hf::cli
