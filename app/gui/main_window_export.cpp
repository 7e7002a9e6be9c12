// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: File > Export. The flying shape of the frame the time slider shows (OBJ,
// binary STL, VTP, STEP, IGES, as the CLI's run output writes them), a screenshot PNG,
// and the ParaView series of every kept frame (.pvd + one .vtp per step and part). Every
// file goes through io's atomic writers, so a failure leaves no half-written file; the
// reason is shown in a message box naming the file.
#include <QAction>
#include <QApplication>
#include <QBuffer>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>
#include <filesystem>
#include <optional>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "app/gui/run/flow_slice_controls.h"
#include "app/gui/run/run_controller.h"
#include "app/gui/run/run_panel.h"
#include "app/gui/run/series_export.h"
#include "io/atomic_file.h"
#include "io/output_folder.h"
#include "io/project.h"
#include "io/run_output.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

std::optional<io::ShapeFormat> format_from_suffix(const QString& path) {
  const QString s = QFileInfo(path).suffix().toLower();
  if (s == QLatin1String("obj")) return io::ShapeFormat::kObj;
  if (s == QLatin1String("stl")) return io::ShapeFormat::kStl;
  if (s == QLatin1String("vtp")) return io::ShapeFormat::kVtp;
  if (s == QLatin1String("step") || s == QLatin1String("stp")) return io::ShapeFormat::kStep;
  if (s == QLatin1String("iges") || s == QLatin1String("igs")) return io::ShapeFormat::kIges;
  return std::nullopt;
}

// "STEP (*.step *.stp)" -> ".step"
QString suffix_of_filter(const QString& filter) {
  const int star = filter.indexOf(QLatin1String("*."));
  if (star < 0) return {};
  int end = star + 1;
  while (end < filter.size() && filter[end] != QLatin1Char(' ') && filter[end] != QLatin1Char(')')) ++end;
  return filter.mid(star + 1, end - star - 1);
}

std::filesystem::path fs_path(const QString& path) {
  return std::filesystem::path(path.toStdString());
}

// The folder a file is written in ("." for a bare name): no export into a run's folder.
QString in_use_for(const QString& file) {
  return QString::fromStdString(io::folder_in_use(series_folder(fs_path(file))));
}

// PNG encoded in memory, then written atomically (no half-written image on a full disk).
bool export_screenshot_atomic(const QImage& image, const QString& path, QString* error) {
  if (const QString in_use = in_use_for(path); !in_use.isEmpty()) {
    *error = QObject::tr("Could not write %1: %2").arg(path, in_use);
    return false;
  }
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (image.isNull() || !image.save(&buffer, "PNG")) {
    *error = QObject::tr("Could not write %1: the view could not be captured as a PNG image").arg(path);
    return false;
  }
  try {
    io::write_file_atomic(fs_path(path), std::string_view(png.constData(), static_cast<size_t>(png.size())));
  } catch (const std::exception& e) {
    *error = QObject::tr("Could not write %1: %2").arg(path, QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

}  // namespace

bool MainWindow::export_screenshot(const QString& png_path, QString* error) {
  QString why;
  const bool ok = export_screenshot_atomic(view_->grabFramebuffer(), png_path, &why);
  statusBar()->showMessage(ok ? tr("Screenshot saved to %1").arg(png_path) : why);
  if (!ok && error != nullptr) *error = why;
  return ok;
}

bool MainWindow::export_flying_shape(const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    const QString text = tr("Could not export the flying shape to %1: %2").arg(path, why);
    statusBar()->showMessage(text);
    if (error != nullptr) *error = text;
    return false;
  };
  const auto format = format_from_suffix(path);
  if (!format)
    return fail(tr("unknown format \"%1\" (use .obj, .stl, .vtp, .step/.stp or .iges/.igs)")
                    .arg(QFileInfo(path).suffix()));
  const auto frame = run_->frame(run_panel_->slider_index());
  if (frame == nullptr) return fail(tr("no run step to export yet (press Run first)"));
  if (const QString in_use = in_use_for(path); !in_use.isEmpty()) return fail(in_use);
  std::vector<io::NamedGrid> grids;
  for (const auto& s : frame->snapshot->sails) grids.push_back({s.name, s.flying_aero});
  try {
    io::write_shape_file(fs_path(path), grids, *format);  // as the CLI writes flying_shape.<format>
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  statusBar()->showMessage(
      tr("Flying shape of %1, %2, exported to %3").arg(doc_->display_name(), frame_note(*frame), path));
  return true;
}

QString MainWindow::frame_note(const RunFrame& frame) const {
  const int step = frame.snapshot->record.step;
  const bool last = frame.index == run_->frame_count() - 1;
  if (!run_termination_) return tr("step %1, not converged (the run is going on)").arg(step);
  if (last && *run_termination_ == coupling::Termination::kConverged)
    return tr("step %1, converged").arg(step);
  if (last)
    return tr("step %1, not converged (the run ended: %2)")
        .arg(step)
        .arg(QString::fromStdString(coupling::to_string(*run_termination_)));
  return tr("step %1 of %2, not the final step").arg(step).arg(run_->frame_count());
}

std::vector<std::shared_ptr<const RunFrame>> MainWindow::kept_frames() const {
  std::vector<std::shared_ptr<const RunFrame>> frames;
  const int count = run_->frame_count();  // the steps kept now; a run going on adds more later
  for (int i = 0; i < count; ++i) frames.push_back(run_->frame(i));
  return frames;
}

bool MainWindow::export_series(const QString& pvd_path, QString* error) {
  auto fail = [&](const QString& why) {
    const QString text = tr("Could not export the ParaView series to %1: %2").arg(pvd_path, why);
    statusBar()->showMessage(text);
    if (error != nullptr) *error = text;
    return false;
  };
  const auto frames = kept_frames();
  if (frames.empty()) return fail(tr("no run steps kept yet (press Run first)"));
  if (const QString in_use = in_use_for(pvd_path); !in_use.isEmpty()) return fail(in_use);
  try {
    prepare_series_folder(fs_path(pvd_path));
    const io::FolderLock lock(series_folder(fs_path(pvd_path)), "the folder", "; choose another folder");
    write_series(frames, fs_path(pvd_path), nullptr, {}, flow_slice_->plane());
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  statusBar()->showMessage(tr("ParaView series of %1 steps exported to %2").arg(frames.size()).arg(pvd_path));
  return true;
}

bool MainWindow::start_series_export(const QString& pvd_path, QString* error) {
  QString why;
  auto frames = kept_frames();
  const int total = static_cast<int>(frames.size());
  if (!series_export_->start(std::move(frames), pvd_path, &why, flow_slice_->plane())) {
    statusBar()->showMessage(why);
    if (error != nullptr) *error = why;
    return false;
  }
  auto* dialog = new QProgressDialog(tr("Writing the ParaView series to %1…").arg(pvd_path), tr("Cancel"), 0,
                                     total, this);
  dialog->setObjectName(QStringLiteral("dialog.export_series"));
  dialog->setWindowTitle(tr("Export ParaView series"));
  dialog->setWindowModality(Qt::NonModal);  // the window keeps working (a run may go on)
  dialog->setAutoClose(false);
  dialog->setAutoReset(false);
  dialog->setMinimumDuration(500);
  dialog->setValue(0);
  connect(dialog, &QProgressDialog::canceled, this, [this] {
    series_export_->cancel();
    statusBar()->showMessage(tr("Cancelling the export after the step being written…"));
  });
  connect(series_export_, &SeriesExport::progress, dialog, [this, dialog, pvd_path](int done, int total) {
    if (!dialog->wasCanceled()) dialog->setValue(done);  // setValue would show it again
    statusBar()->showMessage(
        tr("Exporting the ParaView series: step %1 of %2 to %3…").arg(done).arg(total).arg(pvd_path));
  });
  connect(series_export_, &SeriesExport::finished, dialog,
          [this, dialog, pvd_path](bool ok, bool cancelled, int done, int total, const QString& message) {
            QObject::disconnect(series_export_, nullptr, dialog, nullptr);  // this export's only
            dialog->deleteLater();
            QString text;
            if (!ok) {
              text = tr("Could not export the ParaView series to %1: %2").arg(pvd_path, message);
              auto* box = new QMessageBox(QMessageBox::Warning, tr("Export ParaView series"), text,
                                          QMessageBox::Ok, this);
              box->setObjectName(QStringLiteral("dialog.export_error"));
              box->setAttribute(Qt::WA_DeleteOnClose);
              box->open();  // not exec(): the export ended, nothing waits for the answer
            } else if (cancelled) {
              text = tr("ParaView series export cancelled: %1 of %2 steps written; %3 lists those")
                         .arg(done)
                         .arg(total)
                         .arg(pvd_path);
            } else {
              text = tr("ParaView series of %1 steps exported to %2").arg(total).arg(pvd_path);
            }
            statusBar()->showMessage(text);
          });
  statusBar()->showMessage(tr("Exporting the ParaView series to %1…").arg(pvd_path));
  return true;
}

void MainWindow::build_export_menu(QMenu* file) {
  series_export_ = new SeriesExport(this);  // its destructor cancels and waits for a running export
  QMenu* menu = file->addMenu(tr("&Export"));
  menu->setObjectName(QStringLiteral("menu.export"));
  QAction* shape = menu->addAction(tr("&Flying shape…"), this, [this] {
    QString filter;
    QString path =
        QFileDialog::getSaveFileName(this, tr("Export flying shape"), QStringLiteral("flying_shape.obj"),
                                     tr("Wavefront OBJ (*.obj);;Binary STL (*.stl);;VTK PolyData "
                                        "(*.vtp);;STEP (*.step *.stp);;IGES (*.iges *.igs)"),
                                     &filter);
    if (path.isEmpty()) return;
    if (QFileInfo(path).suffix().isEmpty()) path += suffix_of_filter(filter);
    QString error;
    if (!export_flying_shape(path, &error)) QMessageBox::warning(this, tr("Export flying shape"), error);
  });
  shape->setObjectName(QStringLiteral("action.export_flying_shape"));
  QAction* shot = menu->addAction(tr("&Screenshot (PNG)…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export screenshot"), QStringLiteral("telltale.png"), tr("PNG images (*.png)"));
    if (path.isEmpty()) return;
    QString error;
    if (!export_screenshot(path, &error)) QMessageBox::warning(this, tr("Export screenshot"), error);
  });
  shot->setObjectName(QStringLiteral("action.export_screenshot"));
  QAction* series = menu->addAction(tr("&ParaView series…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export ParaView series"), QStringLiteral("series.pvd"), tr("ParaView collections (*.pvd)"));
    if (path.isEmpty()) return;
    QString error;  // written in the background; a second export while one runs is refused
    if (!start_series_export(path, &error)) QMessageBox::warning(this, tr("Export ParaView series"), error);
  });
  series->setObjectName(QStringLiteral("action.export_series"));
}

}  // namespace telltale::app
