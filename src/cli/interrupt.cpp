#include "cli/interrupt.h"

#include <unistd.h>

namespace uav::cli {
namespace {

volatile std::sig_atomic_t gReceived = 0;

extern "C" void onSignal(int signal) {
  if (gReceived != 0) _exit(128 + signal);  // asked twice: stop now
  gReceived = signal;
}

}  // namespace

InterruptGuard::InterruptGuard() {
  gReceived = 0;
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInt_);
  sigaction(SIGTERM, &action, &previousTerm_);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previousInt_, nullptr);
  sigaction(SIGTERM, &previousTerm_, nullptr);
}

int InterruptGuard::received() const {
  return gReceived;
}

const char* InterruptGuard::name(int signal) {
  return signal == SIGINT ? "SIGINT" : "SIGTERM";
}

}  // namespace uav::cli
