// SIGINT, SIGTERM, SIGHUP (the terminal closed) and SIGQUIT do not kill a run: they set a
// flag; the run finishes its step, writes a checkpoint and exits with kExitResumable.
#pragma once

#include <csignal>
#include <iterator>

namespace unjam {

constexpr int kInterruptSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

constexpr int kExitResumable = 75;  // EX_TEMPFAIL: interrupted, `unjam resume DIR` continues

void install_interrupt_handlers();
bool interrupt_requested();
// Signal number received (0 if none).
int interrupt_signal();
// Forgets a received signal (an embedding, like the Python module, that runs again after one).
void reset_interrupt();

// The handlers of kInterruptSignals installed for its lifetime, the previous ones restored
// after (and the flag reset): for an embedding with handlers of its own, like Python.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  struct sigaction saved_[std::size(kInterruptSignals)] = {};
};

}  // namespace unjam
