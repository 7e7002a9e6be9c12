// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a coupling::Runner on a worker thread. Every step is kept (for the time slider
// and the plots); the GUI is told about the newest one through a latest-wins mailbox,
// so a busy GUI skips stale frames instead of queueing them (qt6-vtk.md).
#pragma once
#include <QObject>
#include <QString>
#include <memory>
#include <mutex>
#include <vector>

#include "core/cancel.h"
#include "coupling/runner.h"
#include "viz/latest_mailbox.h"
#include "viz/overlay_content.h"
#include "viz/scene_content.h"

class QThread;

namespace telltale::app {

/// One step as kept and drawn: built on the worker thread, read-only afterwards.
struct RunFrame {
  int index = 0;  ///< position in the history (0-based)
  std::shared_ptr<const coupling::Snapshot> snapshot;
  viz::SceneContent scene;  ///< ΔCp on the sails, wakes by ring strength
  viz::OverlayContent overlays;  ///< streamlines, mould ghost, cords, forces (viz/overlays_from_snapshot.h)
};

class RunController : public QObject {
  Q_OBJECT
 public:
  explicit RunController(QObject* parent = nullptr);
  /// Cancels a run still going and waits for the worker (request -> wait, Tiled style).
  ~RunController() override;

  /// Starts `c` from the beginning. False (with the validator's or runner's message in
  /// `error`) when the case is invalid or a run is going on; nothing changes then.
  bool start(const coupling::Case& c, QString* error = nullptr);
  /// Asks the worker to stop; it does at the end of the current step.
  void cancel();
  bool running() const;
  int max_steps() const { return max_steps_; }

  int frame_count() const;
  std::shared_ptr<const RunFrame> frame(int index) const;  ///< nullptr outside [0, count)
  std::vector<coupling::StepRecord> records() const;

 signals:
  /// The newest step (GUI thread). Steps may be skipped when the GUI is busy; all are in frame().
  void frame_ready(std::shared_ptr<const telltale::app::RunFrame> frame);
  /// The run ended: the runner's termination and message.
  void finished(coupling::Termination termination, const QString& message);

 private:
  void deliver();
  void work(std::shared_ptr<coupling::Runner> runner);
  CallbackResult on_step(const coupling::Runner& runner);

  QThread* thread_ = nullptr;
  CancellationToken cancel_;
  viz::LatestMailbox<std::shared_ptr<const RunFrame>> mailbox_;
  mutable std::mutex history_mutex_;
  std::vector<std::shared_ptr<const RunFrame>> history_;
  int max_steps_ = 0;
};

}  // namespace telltale::app
