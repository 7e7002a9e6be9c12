// SPDX-License-Identifier: GPL-3.0-or-later
// The latest-wins hand-off: the consumer always ends with the newest value, gets at
// most one notification per take, and never sees values go backwards.
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <thread>

#include "viz/latest_mailbox.h"

namespace telltale::viz {
namespace {

TEST(LatestMailbox, OneNotificationUntilTaken) {
  LatestMailbox<int> box;
  EXPECT_TRUE(box.post(1));   // nothing pending: notify
  EXPECT_FALSE(box.post(2));  // pending: the consumer will see 2
  EXPECT_FALSE(box.post(3));
  EXPECT_EQ(box.take(), 3);
  EXPECT_EQ(box.take(), std::nullopt);  // already taken
  EXPECT_TRUE(box.post(4));             // take() cleared the pending flag
  EXPECT_EQ(box.posted(), 4);
}

TEST(LatestMailbox, ProducerThreadConsumerThread) {
  LatestMailbox<int> box;
  constexpr int kPosts = 20000;
  std::mutex m;
  std::condition_variable cv;
  int notifications = 0;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (int k = 1; k <= kPosts; ++k) {
      if (box.post(k)) {
        std::lock_guard<std::mutex> lock(m);
        ++notifications;
        cv.notify_one();
      }
    }
    done = true;
    cv.notify_one();
  });
  int last = 0, takes = 0;
  bool monotonic = true;
  auto consume = [&] {
    if (auto v = box.take()) {
      monotonic = monotonic && *v > last;
      last = *v;
    }
  };
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(m);
      cv.wait(lock, [&] { return notifications > takes || done; });
    }
    const bool finished = done;  // read before taking: every post happened before it
    consume();
    ++takes;
    if (finished) {
      consume();  // whatever the last post left
      break;
    }
  }
  producer.join();
  EXPECT_TRUE(monotonic);
  EXPECT_EQ(last, kPosts);  // the newest value always arrives
  EXPECT_LE(notifications, kPosts);
  EXPECT_EQ(box.posted(), kPosts);
  std::cout << kPosts << " posts, " << notifications << " notifications\n";
}

}  // namespace
}  // namespace telltale::viz
