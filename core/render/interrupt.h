// Stopping long work when the user interrupts it (SIGINT, SIGTERM). The program's signal handler
// (cli/main.cpp) only records the signal with RequestInterrupt, which is async-signal-safe; the
// render loop, the POV-Ray runner and the image writers poll it between units of work and throw
// Interrupted, so that the destructors and cleanups on the way out remove every temporary file
// and main() exits with 128 + the signal number.
#pragma once

#include <stdexcept>
#include <string>

namespace zs {

class Interrupted : public std::runtime_error {
  public:
    Interrupted(int signal, const std::string &what) : std::runtime_error(what), signal_(signal) {}
    int Signal() const { return signal_; }

  private:
    int signal_;
};

// Records `signal`; true if it is the first one (which is kept). Async-signal-safe: a lock-free
// atomic only.
bool RequestInterrupt(int signal) noexcept;
// The signal recorded, or 0 if none.
int InterruptSignal() noexcept;
// "SIGINT", "SIGTERM", else "signal N".
std::string SignalName(int signal);
// Throws Interrupted ("interrupted by SIGINT while <doing>") if an interrupt was requested.
void ThrowIfInterrupted(const std::string &doing);

}  // namespace zs
