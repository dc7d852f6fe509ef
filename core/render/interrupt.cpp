#include "core/render/interrupt.h"

#include <atomic>
#include <csignal>

namespace zs {

namespace {

std::atomic<int> requested{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

}  // namespace

bool RequestInterrupt(int signal) noexcept {
    int none = 0;
    return requested.compare_exchange_strong(none, signal, std::memory_order_relaxed);
}

int InterruptSignal() noexcept { return requested.load(std::memory_order_relaxed); }

std::string SignalName(int signal) {
    if (signal == SIGINT) return "SIGINT";
    if (signal == SIGTERM) return "SIGTERM";
    return "signal " + std::to_string(signal);
}

void ThrowIfInterrupted(const std::string &doing) {
    if (int s = InterruptSignal())
        throw Interrupted(s, "interrupted by " + SignalName(s) + " while " + doing);
}

}  // namespace zs
