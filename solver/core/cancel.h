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

/// The token of the run the calling thread is stepping (run_steps installs it for the length
/// of a run), so that a loop deep inside a step (a Newton iteration, a matrix row, a wake
/// convection) can stop without a token on every function. nullptr outside a run.
inline const CancellationToken*& active_cancel_token() noexcept {
  thread_local const CancellationToken* token = nullptr;
  return token;
}

/// The active token asks to stop. Cheap (one relaxed load): call it in any loop that can take
/// more than ~0.1 s. Inside an OpenMP region, read active_cancel_token() before the region
/// (the team's other threads do not share the thread_local) and skip the remaining work.
inline bool cancel_requested_now() noexcept {
  const CancellationToken* t = active_cancel_token();
  return t != nullptr && t->cancel_requested();
}

/// Installs `token` as the calling thread's active token for its lifetime.
class ActiveCancelScope {
 public:
  explicit ActiveCancelScope(const CancellationToken* token) noexcept : previous_(active_cancel_token()) {
    active_cancel_token() = token;
  }
  ~ActiveCancelScope() { active_cancel_token() = previous_; }
  ActiveCancelScope(const ActiveCancelScope&) = delete;
  ActiveCancelScope& operator=(const ActiveCancelScope&) = delete;

 private:
  const CancellationToken* previous_;
};

/// What a step callback answers (Ceres' IterationCallback style).
enum class CallbackResult { kContinue, kAbort };

}  // namespace telltale
