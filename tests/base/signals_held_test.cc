// SignalsHeld (base/signals_held.h): the outermost one on a thread blocks the asynchronous
// signals and the mask comes back when it ends; the faults stay deliverable.
#include "sinav/base/signals_held.h"

#include <gtest/gtest.h>
#include <pthread.h>

namespace sinav {
namespace {

bool blocked(int sig) {
  sigset_t now;
  pthread_sigmask(SIG_SETMASK, nullptr, &now);
  return sigismember(&now, sig) == 1;
}

TEST(SignalsHeld, HoldsWhileTheOutermostLivesAndRestoresTheMask) {
  ASSERT_FALSE(blocked(SIGTERM));
  EXPECT_FALSE(SignalsHeld::active());
  {
    const SignalsHeld outer;
    EXPECT_TRUE(SignalsHeld::active());
    EXPECT_TRUE(blocked(SIGTERM));
    EXPECT_TRUE(blocked(SIGINT));
    EXPECT_TRUE(blocked(SIGPROF));
    EXPECT_FALSE(blocked(SIGSEGV));
    EXPECT_FALSE(blocked(SIGFPE));
    {
      const SignalsHeld inner;
      EXPECT_TRUE(blocked(SIGTERM));
    }
    EXPECT_TRUE(blocked(SIGTERM)) << "an inner one must not release the outer's hold";
  }
  EXPECT_FALSE(SignalsHeld::active());
  EXPECT_FALSE(blocked(SIGTERM));
}

TEST(SignalsHeld, ASignalThatArrivedWhileHeldIsDeliveredAfter) {
  static volatile sig_atomic_t got = 0;
  struct sigaction action {
  }, before{};
  action.sa_handler = [](int) { got = 1; };
  sigemptyset(&action.sa_mask);
  ASSERT_EQ(sigaction(SIGUSR2, &action, &before), 0);
  got = 0;
  {
    const SignalsHeld held;
    pthread_kill(pthread_self(), SIGUSR2);
    EXPECT_EQ(got, 0);
  }
  EXPECT_EQ(got, 1);
  sigaction(SIGUSR2, &before, nullptr);
}

}  // namespace
}  // namespace sinav
