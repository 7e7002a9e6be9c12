// SPDX-License-Identifier: GPL-3.0-or-later
// Cancellation and progress reporting owned by the solver library: front ends
// (GUI, CLI) hold a CancellationToken and pass it in; the solver never calls them.
#pragma once
#include <atomic>
#include <memory>

namespace telltale {

/// Thread-safe cancel / pause flag shared between a running solver and its caller.
class CancellationToken {
 public:
  void request_cancel() noexcept { cancelled_.store(true, std::memory_order_relaxed); }
  bool cancel_requested() const noexcept { return cancelled_.load(std::memory_order_relaxed); }
  void reset() noexcept { cancelled_.store(false, std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
};

/// What a step callback answers (Ceres' IterationCallback style).
enum class CallbackResult { kContinue, kAbort };

}  // namespace telltale
