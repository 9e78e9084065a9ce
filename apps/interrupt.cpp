#include "interrupt.hpp"

#include <unistd.h>

#include <csignal>

namespace hf::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;

/// Only async-signal-safe work: remember the signal, or leave at once on the second one (the
/// user has seen the run is stopping and wants it gone; files being written keep their
/// temporary names, io/atomic_file.hpp).
void on_signal(int sig) {
  if (g_signal != 0) _exit(128 + sig);
  g_signal = sig;
  static const char kMsg[] = "\nhlsfusion: stopping after this frame and writing the outputs (again to quit now)\n";
  const ssize_t ignored = write(STDERR_FILENO, kMsg, sizeof kMsg - 1);
  (void)ignored;
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // file reads and writes in progress carry on
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int interrupt_signal() { return g_signal; }

}  // namespace hf::cli
