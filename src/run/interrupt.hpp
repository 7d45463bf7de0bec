// SIGINT and SIGTERM do not kill a run: they set a flag; the run finishes its step, writes a
// checkpoint and exits with kExitResumable.
#pragma once

namespace unjam {

constexpr int kExitResumable = 75;  // EX_TEMPFAIL: interrupted, `unjam resume DIR` continues

void install_interrupt_handlers();
bool interrupt_requested();
// Signal number received (0 if none).
int interrupt_signal();
// Forgets a received signal (an embedding, like the Python module, that runs again after one).
void reset_interrupt();

}  // namespace unjam
