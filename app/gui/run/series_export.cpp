// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/series_export.h"

#include <QMetaObject>
#include <cstdio>
#include <exception>

#include "app/gui/run/run_controller.h"
#include "io/atomic_file.h"
#include "io/output_folder.h"
#include "io/run_output.h"
#include "io/vtp_writer.h"

namespace telltale::app {
namespace {

std::string subfolder(const std::filesystem::path& pvd) {
  return pvd.stem().string() + "_vtp";  // the .pvd lists "<stem>_vtp/..." relatively
}

}  // namespace

std::filesystem::path series_folder(const std::filesystem::path& pvd) {
  return pvd.parent_path().empty() ? std::filesystem::path(".") : pvd.parent_path();
}

void prepare_series_folder(const std::filesystem::path& pvd) {
  io::ensure_writable_directory(series_folder(pvd));
  std::filesystem::create_directories(pvd.parent_path() / subfolder(pvd));
}

int write_series(const std::vector<std::shared_ptr<const RunFrame>>& frames, const std::filesystem::path& pvd,
                 const std::atomic<bool>* cancel, const std::function<void(int)>& on_step,
                 const SlicePlane& plane) {
  const std::string sub = subfolder(pvd);
  io::PvdSeries series(pvd);
  int done = 0;
  for (const auto& frame : frames) {
    if (cancel != nullptr && cancel->load()) break;
    const coupling::Snapshot& snap = *frame->snapshot;
    std::vector<std::string> files;
    auto parts = io::snapshot_parts(snap);
    if (plane.moved && snap.flow_survey && !snap.flow_survey->volume.empty())
      for (auto& [part, data] : parts)
        if (part == "flow") {  // the plane the view draws, not the survey's own slice
          aero::FlowSurvey moved = *snap.flow_survey;
          moved.slice = aero::cut_slice(moved.volume, plane.normal_axis, plane.position_m);
          data = io::flow_polydata(moved);
        }
    for (const auto& [part, data] : parts) {
      char name[64];
      std::snprintf(name, sizeof name, "step_%05d_%s.vtp", snap.record.step, part.c_str());
      const std::string file = sub + "/" + name;
      io::write_vtp(pvd.parent_path() / file, data, io::VtpEncoding::kBase64Binary);
      files.push_back(file);
    }
    series.add_step(snap.record.step, files);  // the .pvd lists complete .vtp files only
    ++done;
    if (on_step) on_step(done);
  }
  return done;
}

SeriesExport::SeriesExport(QObject* parent) : QObject(parent) {}

SeriesExport::~SeriesExport() {
  cancel_ = true;
  join();  // the worker stops after the step it is writing; its queued events die with us
}

void SeriesExport::join() {
  if (thread_.joinable()) thread_.join();
}

void SeriesExport::cancel() {
  cancel_ = true;
}

bool SeriesExport::start(std::vector<std::shared_ptr<const RunFrame>> frames, const QString& pvd_path,
                         QString* error, const SlicePlane& plane) {
  auto refuse = [&](const QString& why) {
    if (error != nullptr) *error = tr("Could not export the ParaView series to %1: %2").arg(pvd_path, why);
    return false;
  };
  if (busy_)
    return refuse(tr("the export to %1 is still being written (wait for it or cancel it)").arg(path_));
  if (frames.empty()) return refuse(tr("no run steps kept yet (press Run first)"));
  const std::filesystem::path pvd(pvd_path.toStdString());
  std::unique_ptr<io::FolderLock> lock;  // held by the worker to its end: no run writes there meanwhile
  try {
    const std::string in_use = io::folder_in_use(series_folder(pvd));
    if (!in_use.empty()) return refuse(QString::fromStdString(in_use));
    prepare_series_folder(pvd);
    lock = std::make_unique<io::FolderLock>(series_folder(pvd), "the folder", "; choose another folder");
  } catch (const std::exception& e) {
    return refuse(QString::fromStdString(e.what()));
  }
  join();  // the previous worker has posted its end already
  busy_ = true;
  path_ = pvd_path;
  cancel_ = false;
  done_ = 0;
  const int total = static_cast<int>(frames.size());
  thread_ = std::thread([this, frames = std::move(frames), pvd, total, plane, lock = std::move(lock)] {
    bool ok = true;
    QString message;
    int done = 0;
    try {
      done = write_series(
          frames, pvd, &cancel_,
          [this, total](int k) {
            done_ = k;
            if (progress_posted_.exchange(true)) return;  // the GUI has not read the last one yet
            QMetaObject::invokeMethod(
                this,
                [this, total] {
                  progress_posted_ = false;
                  emit progress(done_.load(), total);
                },
                Qt::QueuedConnection);
          },
          plane);
    } catch (const std::exception& e) {
      ok = false;
      done = done_.load();
      message = QString::fromStdString(e.what());
    }
    const bool cancelled = ok && done < total;
    if (done == 0) {  // nothing written: leave no empty "<stem>_vtp" folder behind
      std::error_code ignored;
      std::filesystem::remove(pvd.parent_path() / subfolder(pvd), ignored);
    }
    QMetaObject::invokeMethod(
        this,
        [this, ok, cancelled, done, total, message] {
          join();
          busy_ = false;
          emit finished(ok, cancelled, done, total, message);
        },
        Qt::QueuedConnection);
  });
  return true;
}

}  // namespace telltale::app
