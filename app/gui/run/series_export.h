// SPDX-License-Identifier: GPL-3.0-or-later
// File > Export > ParaView series in the background: a .pvd plus one .vtp per kept step
// and part, written by io's atomic writers on a std::thread so that the window keeps
// drawing (89 steps of the default sloop took ~3 s on the GUI thread). The frames are
// immutable shared_ptr<const RunFrame>, copied when the export starts, so the worker
// reads them without a lock while the run goes on. One export at a time; a cancel stops
// after the step being written, and the .pvd (rewritten after every complete step) then
// lists the complete steps only.
#pragma once
#include <QObject>
#include <QString>
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "app/gui/run/flow_slice_controls.h"

namespace telltale::app {

struct RunFrame;

/// Writes `frames` as the series `pvd` ("<stem>_vtp/step_NNNNN_<part>.vtp" beside it).
/// `on_step(k)` after step k (1-based) is complete and listed; returns the number of steps
/// written (fewer than frames.size() when `cancel` became true). Throws io::IoError /
/// std::exception naming the file. A moved `plane` is written as each survey's slice (cut
/// from its volume, as the view draws it); else the survey's own slice.
int write_series(const std::vector<std::shared_ptr<const RunFrame>>& frames, const std::filesystem::path& pvd,
                 const std::atomic<bool>* cancel = nullptr, const std::function<void(int)>& on_step = {},
                 const SlicePlane& plane = {});

/// The folder the series is written in (the .pvd's; "." for a bare file name).
std::filesystem::path series_folder(const std::filesystem::path& pvd);

/// The folder and the "<stem>_vtp" subfolder exist and are writable; throws otherwise.
void prepare_series_folder(const std::filesystem::path& pvd);

class SeriesExport : public QObject {
  Q_OBJECT
 public:
  explicit SeriesExport(QObject* parent = nullptr);
  /// Cancels an export still going and waits for its thread.
  ~SeriesExport() override;

  /// Starts writing `frames` to `pvd_path` on a worker thread. False with the reason in
  /// `error` (another export is going on, no frames, the folder is not writable); nothing
  /// is started then.
  bool start(std::vector<std::shared_ptr<const RunFrame>> frames, const QString& pvd_path, QString* error,
             const SlicePlane& plane = {});
  void cancel();
  bool busy() const { return busy_; }
  QString path() const { return path_; }

 signals:
  /// `done` of `total` steps are complete (GUI thread; may skip values under load).
  void progress(int done, int total);
  /// The worker ended: `ok` false with `message` naming the file and the cause; a cancel
  /// is ok with `cancelled` true and `done` the steps the .pvd lists.
  void finished(bool ok, bool cancelled, int done, int total, const QString& message);

 private:
  void join();
  std::thread thread_;
  std::atomic<bool> cancel_{false};
  std::atomic<int> done_{0};
  std::atomic<bool> progress_posted_{false};  ///< one progress event in the queue at most
  bool busy_ = false;                         ///< GUI thread: from start() until finished
  QString path_;
};

}  // namespace telltale::app
