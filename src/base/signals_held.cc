#include "sinav/base/signals_held.h"

#include <pthread.h>

#include <initializer_list>

namespace sinav {
namespace {

thread_local int t_depth = 0;  // SignalsHeld alive on this thread

const sigset_t& asynchronous_signals() {
  static const sigset_t set = [] {
    sigset_t s;
    sigfillset(&s);
    for (int fault : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGSYS, SIGABRT}) {
      sigdelset(&s, fault);
    }
    return s;
  }();
  return set;
}

}  // namespace

SignalsHeld::SignalsHeld() {
  if (t_depth++ == 0) pthread_sigmask(SIG_BLOCK, &asynchronous_signals(), &before_);
}

SignalsHeld::~SignalsHeld() {
  if (--t_depth == 0) pthread_sigmask(SIG_SETMASK, &before_, nullptr);
}

bool SignalsHeld::active() { return t_depth > 0; }

}  // namespace sinav
