#include "interrupt.hpp"

#include <csignal>

namespace unjam {
namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int sig) {
  g_signal = sig;
}
}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int sig : kInterruptSignals) sigaction(sig, &sa, nullptr);
  // A file-size limit (ulimit -f) then fails the write with EFBIG, reported like a full disk,
  // instead of killing the run mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
}

InterruptScope::InterruptScope() {
  for (std::size_t k = 0; k < std::size(kInterruptSignals); ++k)
    sigaction(kInterruptSignals[k], nullptr, &saved_[k]);
  install_interrupt_handlers();
}

InterruptScope::~InterruptScope() {
  for (std::size_t k = 0; k < std::size(kInterruptSignals); ++k)
    sigaction(kInterruptSignals[k], &saved_[k], nullptr);
  reset_interrupt();
}

bool interrupt_requested() {
  return g_signal != 0;
}
int interrupt_signal() {
  return g_signal;
}
void reset_interrupt() {
  g_signal = 0;
}

}  // namespace unjam
