// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a coupling::Runner on a worker thread. Every step is kept (for the time slider
// and the plots); the GUI is told about the newest one through a latest-wins mailbox,
// so a busy GUI skips stale frames instead of queueing them (docs/qt6-vtk.md).
//
// Pause / continue: the worker waits on a condition variable at the end of the step in
// progress. "Apply trim and continue" (paper Figure 6, "more cases"): the request is
// posted to the worker, which ends Runner::run() at the end of the step (on_step answers
// kAbort), calls Runner::apply_trim and runs on; after a run ended, the kept runner gets a
// new worker. Only the worker thread ever touches the Runner (it is not thread-safe).
//
// Every hand-off between the threads goes through C++ synchronisation that ThreadSanitizer
// sees (docs/qt6-vtk.md): the worker is a std::thread, and the calls it posts to the GUI
// thread wait in a mutex-guarded queue; Qt's queued event only wakes the GUI thread, by
// method name, and carries nothing. Qt's own locks (futexes inside Debian's uninstrumented
// libQt6Core) would hide the order from TSan, and every such hand-off would read as a race.
#pragma once
#include <QObject>
#include <QString>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "core/cancel.h"
#include "coupling/runner.h"
#include "viz/latest_mailbox.h"
#include "viz/overlay_content.h"
#include "viz/scene_content.h"

namespace telltale::app {

/// One step as kept and drawn: built on the worker thread, read-only afterwards.
struct RunFrame {
  int index = 0;       ///< position in the history (0-based)
  int case_index = 0;  ///< 0 for the case started by Run, +1 for every trim applied since
  std::shared_ptr<const coupling::Snapshot> snapshot;
  viz::SceneContent scene;       ///< ΔCp on the sails, wakes by ring strength
  viz::OverlayContent overlays;  ///< streamlines, mould ghost, cords, forces (viz/overlays_from_snapshot.h)
};

/// Where a trim was applied: frames from `first_frame` on belong to case `case_index`.
struct TrimMark {
  int case_index = 1;
  int first_frame = 0;  ///< index of the first frame of the new case
  int after_step = 0;   ///< the runner's step count when the trim was applied
};

class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(QObject* parent = nullptr);
  /// Cancels a run still going and waits for the worker (request -> wait, Tiled style).
  ~RunController() override;

  /// Starts `c` from the beginning (the history and a kept runner are dropped). False
  /// (with the validator's or runner's message in `error`) when the case is invalid or a
  /// run is going on; nothing changes then.
  bool start(const coupling::Case& c, QString* error = nullptr);
  /// Asks the worker to stop; it does at the end of the current step (also when paused).
  void cancel();
  /// The worker waits at the end of the current step until resume(), cancel() or apply_trim().
  void pause();
  void resume();
  bool pause_requested() const;
  /// New trims / attitude / wind from the current state. While a run goes on (or is
  /// paused) the worker applies them at the end of the current step and continues (a
  /// pause ends); after a run ended with the runner kept, a new worker continues it.
  /// False with the reason in `error` (the validator's field, value and limit, or no
  /// runner to continue) and nothing changes.
  bool apply_trim(const std::vector<coupling::SailTrim>& trims, const geometry::RigAttitude& attitude,
                  const wind::WindSpec& wind, QString* error = nullptr);
  /// True while running or paused, or after a run that ended with the runner kept
  /// (converged, step limit, cancelled), i.e. when apply_trim can continue.
  bool can_continue() const;
  /// Drops the runner kept after a run (another project was opened). No effect while running.
  void release_runner();
  /// Ends the run (cancels it and waits for the worker, at most the step in progress) and
  /// forgets it: no frames, no trim marks, no kept runner; a finished() of it is not emitted.
  void clear();
  bool running() const;
  /// The case the runner runs: the one started, with the trims, attitude and wind of the
  /// last trim applied (as trim_applied() is emitted; a refused trim leaves it). GUI thread.
  const coupling::Case& applied_case() const { return applied_case_; }
  /// The step budget of the run (coupling::Runner::max_steps, updated by apply_trim).
  int max_steps() const { return max_steps_.load(); }

  int frame_count() const;
  std::shared_ptr<const RunFrame> frame(int index) const;  ///< nullptr outside [0, count)
  std::vector<coupling::StepRecord> records() const;
  std::vector<TrimMark> trim_marks() const;

 signals:
  /// The newest step (GUI thread). Steps may be skipped when the GUI is busy; all are in frame().
  void frame_ready(std::shared_ptr<const telltale::app::RunFrame> frame);
  /// The run ended: the runner's termination and message.
  void finished(coupling::Termination termination, const QString& message);
  /// The worker waits after step `step` (the step's frame was delivered before).
  void paused(int step);
  void resumed();
  /// The trim was applied by the worker; the run continues up to step `max_steps`.
  void trim_applied(const telltale::app::TrimMark& mark, int max_steps);
  /// The runner refused the trim (Runner::apply_trim: sails that touch, say) and is as it
  /// was; `problems` are the validator's lines (field, value, limit; gui::refusal_message
  /// words them). paused() follows: Continue runs the last trim on, apply_trim() tries
  /// another, cancel() ends the run with its runner kept.
  void trim_refused(const QString& problems);

 private:
  struct TrimRequest {
    std::vector<coupling::SailTrim> trims;
    geometry::RigAttitude attitude;
    wind::WindSpec wind;
  };
  /// The worker thread of one launch: joined by wait(), running until work() returns.
  class Worker {
   public:
    explicit Worker(std::function<void()> body);
    ~Worker() { wait(); }
    Worker(const Worker&) = delete;
    Worker& operator=(const Worker&) = delete;
    void wait();
    bool isRunning() const { return running_.load(); }

   private:
    std::atomic<bool> running_{true};
    std::thread thread_;
  };

  Q_INVOKABLE void deliver();
  /// GUI thread: runs the calls post() queued, in order.
  Q_INVOKABLE void run_posted();
  void launch(std::shared_ptr<coupling::Runner> runner, std::optional<TrimRequest> first);
  void work(std::shared_ptr<coupling::Runner> runner, std::optional<TrimRequest> request, int generation);
  /// kRefused: Runner::apply_trim refused the trim (a ValidationError) and left the runner as it was.
  enum class Applied { kApplied, kRefused, kFailed };
  Applied apply_on_worker(coupling::Runner& runner, const TrimRequest& request, QString* error);
  CallbackResult on_step(const coupling::Runner& runner);
  void post(std::function<void()> gui_call);

  std::unique_ptr<Worker> thread_;
  std::mutex posted_mutex_;
  std::deque<std::function<void()>> posted_;  ///< guarded by posted_mutex_
  CancellationToken cancel_;
  viz::LatestMailbox<std::shared_ptr<const RunFrame>> mailbox_;
  mutable std::mutex history_mutex_;
  std::vector<std::shared_ptr<const RunFrame>> history_;
  std::vector<TrimMark> marks_;
  std::atomic<int> max_steps_{0};

  // Worker control (guarded by control_mutex_; the worker waits on wake_ when paused).
  mutable std::mutex control_mutex_;
  std::condition_variable wake_;
  bool pause_ = false;
  bool accepting_ = false;      ///< a worker is in its loop and will see `request_`
  bool runner_usable_ = false;  ///< the kept runner can continue (set by the worker at its end)
  std::optional<TrimRequest> request_;

  // GUI thread only.
  std::shared_ptr<coupling::Runner> runner_;  ///< kept after a run for "apply trim and continue"
  coupling::Case case_;                       ///< the case last started or trimmed (for validation)
  coupling::Case applied_case_;               ///< the case the runner runs (trim_applied updates it)
  int generation_ = 0;                        ///< a finished() of an older worker is dropped
  int case_index_ = 0;                        ///< worker only: the case being run
};

}  // namespace telltale::app
