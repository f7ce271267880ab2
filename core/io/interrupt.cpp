// prismesh — interrupt cleanup. The handler only calls unlink, signal and raise (async-signal-
// safe); the paths sit in a fixed table of slots (no allocation the handler could see freed),
// each taken and released by an atomic state outside it.
#include "core/io/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace prismesh {
namespace {

constexpr int slots = 256;  // temporaries at once: a run writes a handful
constexpr size_t path_max = 4096;
enum : int { free_slot, filling, active };
std::atomic<int> state[slots];
char temporaries[slots][path_max];
std::atomic<int> deferring{0};
volatile std::sig_atomic_t pending = 0;

void remove_temporaries() {
  for (int i = 0; i < slots; ++i)
    if (state[i].load() == active) ::unlink(temporaries[i]);
}

void die_by(int sig) {
  remove_temporaries();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void on_signal(int sig) {
  if (deferring.load() > 0) {
    pending = sig;
    return;
  }
  die_by(sig);
}

}  // namespace

void install_interrupt_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction sa;
    std::memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    ::sigaction(sig, &sa, nullptr);
  }
}

InterruptCleanup::InterruptCleanup(const std::string& path) : slot_(-1) {
  if (path.size() >= path_max) return;  // not removed on a signal (no such path opens anyway)
  for (int i = 0; i < slots; ++i) {
    int expected = free_slot;
    if (state[i].compare_exchange_strong(expected, filling)) {
      std::memcpy(temporaries[i], path.c_str(), path.size() + 1);
      state[i].store(active);
      slot_ = i;
      return;
    }
  }
}

InterruptCleanup::~InterruptCleanup() {
  if (slot_ >= 0) state[slot_].store(free_slot);
}

DeferSignals::DeferSignals() { ++deferring; }

DeferSignals::~DeferSignals() {
  if (--deferring == 0 && pending) die_by(pending);
}

}  // namespace prismesh
