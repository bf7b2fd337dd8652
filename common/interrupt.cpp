#include "common/interrupt.hpp"

#include <csignal>

namespace lf {

namespace {
std::atomic<int> g_signal{0};
extern "C" void on_signal(int s) { g_signal.store(s); }
}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() { return g_signal.load(std::memory_order_relaxed) != 0; }
void clear_interrupt() { g_signal.store(0); }
int interrupt_signal() { return g_signal.load(); }

}  // namespace lf
