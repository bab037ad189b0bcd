#include "scoretrack/core/interrupt.hpp"

#include <gtest/gtest.h>
#include <signal.h>

namespace {

TEST(Interrupt, NothingPendingByDefault) {
  EXPECT_EQ(scoretrack::interrupt_signal(), 0);
  EXPECT_NO_THROW(scoretrack::throw_if_interrupted());
}

TEST(Interrupt, FirstRequestWinsAndIsThrownWithItsSignal) {
  scoretrack::request_interrupt(SIGINT);
  scoretrack::request_interrupt(SIGTERM);
  EXPECT_EQ(scoretrack::interrupt_signal(), SIGINT);
  try {
    scoretrack::throw_if_interrupted();
    ADD_FAILURE() << "expected Interrupted";
  } catch (const scoretrack::Interrupted& e) {
    EXPECT_EQ(e.signal(), SIGINT);
  }
  scoretrack::clear_interrupt();
  EXPECT_EQ(scoretrack::interrupt_signal(), 0);
}

}  // namespace
