// Asynchronous signals held (blocked) on the calling thread while a SignalsHeld lives. Nestable:
// only the outermost one on a thread changes its mask (a system call of ~1 µs each way), so a hot
// loop takes one around its whole body and the products inside it pay a thread-local counter.
//
// Why: oneDNN 2.6's JIT sgemm kernels (Debian 12's libdnnl, src/nn/gemm.cc) point rsp into a heap
// buffer while they run (oneDNN issue 4845, fixed in 3.x), so a signal handled on that thread
// writes its frame over the heap: a Ctrl-C, `kill` or profiler tick during training corrupted
// memory. A held signal waits until the outermost SignalsHeld ends, or goes to another thread that
// does not hold it. The faults a computation itself raises (SIGSEGV, SIGFPE, ...) are never held.
#pragma once

#include <csignal>

namespace sinav {

class SignalsHeld {
 public:
  SignalsHeld();
  ~SignalsHeld();
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

  // Whether the calling thread holds them now.
  static bool active();

 private:
  sigset_t before_;
};

}  // namespace sinav
