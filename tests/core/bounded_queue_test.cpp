#include "scoretrack/core/bounded_queue.hpp"

#include <gtest/gtest.h>

#include <thread>
#include <vector>

namespace scoretrack {
namespace {

TEST(BoundedQueue, DeliversItemsInOrderAcrossThreadsAndDrainsAfterClose) {
  BoundedQueue<int> q(3);  // smaller than the stream: the producer has to wait for the consumer
  std::vector<int> received;
  std::thread consumer([&] {
    while (auto v = q.pop()) received.push_back(*v);
  });
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(q.push(i));
  q.close();
  consumer.join();
  ASSERT_EQ(received.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(received[static_cast<std::size_t>(i)], i);
}

TEST(BoundedQueue, AbortReleasesABlockedProducerAndStopsTheConsumer) {
  BoundedQueue<int> q(1);
  ASSERT_TRUE(q.push(1));
  bool second_push = true;
  std::thread producer([&] { second_push = q.push(2); });  // blocks: the queue is full
  q.abort();
  producer.join();
  EXPECT_FALSE(second_push);
  EXPECT_FALSE(q.pop().has_value());
  EXPECT_FALSE(q.try_pop().has_value());
}

TEST(BoundedQueue, TryPopNeverBlocks) {
  BoundedQueue<int> q(2);
  EXPECT_FALSE(q.try_pop().has_value());
  q.push(7);
  EXPECT_EQ(q.try_pop(), 7);
}

}  // namespace
}  // namespace scoretrack
