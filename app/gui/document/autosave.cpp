// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <exception>
#include <string>

#include "app/gui/document/document.h"
#include "io/atomic_file.h"

namespace telltale::gui {

Autosaver::Autosaver(Document* doc) : QObject(doc), doc_(doc) {
  pool_.setMaxThreadCount(1);
  connect(&timer_, &QTimer::timeout, this, &Autosaver::save_now);
  set_interval_ms(kDefaultInterval_ms);
}

Autosaver::~Autosaver() {
  pool_.waitForDone();
}

void Autosaver::set_interval_ms(int ms) {
  if (ms <= 0) {
    timer_.stop();
    return;
  }
  timer_.start(ms);
}

void Autosaver::save_now() {
  if (!pending_ || !doc_->is_dirty()) return;
  pending_ = false;
  // Serialise here (GUI thread, the project is not shared), write there.
  auto text = std::make_shared<std::string>(io::project_to_json(doc_->project()).dump(2) + "\n");
  const QString path = doc_->autosave_path();
  own_.insert(path);
  pool_.start([this, text, path] {
    QString error;
    try {
      QDir().mkpath(QFileInfo(path).absolutePath());
      io::write_file_atomic(path.toStdString(), *text);
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, path, error] {
          if (error.isEmpty())
            emit written(path);
          else
            emit failed(error);
        },
        Qt::QueuedConnection);
  });
}

bool Autosaver::wait(int timeout_ms) {
  return pool_.waitForDone(timeout_ms);
}

void Autosaver::discard(const QString& path) {
  pool_.waitForDone();  // a write in flight would re-create the file
  QFile::remove(path);
  own_.remove(path);
}

void Autosaver::discard_own(const QString& path) {
  if (own_.contains(path)) discard(path);
}

}  // namespace telltale::gui
