// SPDX-License-Identifier: GPL-3.0-or-later
// "Latest wins" hand-off from a worker thread to the GUI (docs/qt6-vtk.md, streaming): the
// worker overwrites the newest value under a mutex and asks for ONE notification only
// when none is pending; the GUI takes the newest. A busy GUI skips stale frames instead
// of queueing them (measured: 9.8 ms mean latency against 30-66 ms for a queued signal
// per frame). Qt-free so it can be tested (and run under TSan) on its own.
#pragma once
#include <mutex>
#include <optional>
#include <utility>

namespace telltale::viz {

template <typename T>
class LatestMailbox {
 public:
  /// Worker side. Returns true when the caller must notify the consumer (no
  /// notification is pending); false when one already is (it will see this value).
  bool post(T value) {
    std::lock_guard<std::mutex> lock(mutex_);
    latest_ = std::move(value);
    ++posted_;
    const bool notify = !pending_;
    pending_ = true;
    return notify;
  }

  /// Consumer side, on a notification: the newest value (empty if already taken).
  /// Clears the pending flag, so the next post notifies again.
  std::optional<T> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = false;
    std::optional<T> out = std::move(latest_);
    latest_.reset();
    return out;
  }

  long posted() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return posted_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<T> latest_;
  bool pending_ = false;
  long posted_ = 0;
};

}  // namespace telltale::viz
