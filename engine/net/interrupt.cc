#include "engine/net/interrupt.h"

#include <csignal>

namespace amloc {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

extern "C" void HandleInterrupt(int signal_number) {
  if (g_interrupted) {  // second signal: the user insists
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);
    return;
  }
  g_interrupted = 1;
}

}  // namespace

void InstallInterruptHandler() {
  struct sigaction action {};
  action.sa_handler = HandleInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: blocking calls return EINTR
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool InterruptRequested() { return g_interrupted != 0; }

void SetInterruptRequested(bool requested) { g_interrupted = requested ? 1 : 0; }

}  // namespace amloc
