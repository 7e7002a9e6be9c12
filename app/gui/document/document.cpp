// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/document.h"

#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QUndoStack>
#include <algorithm>
#include <exception>

#include "app/gui/document/autosave.h"
#include "app/gui/document/default_project.h"
#include "app/gui/document/edit_command.h"
#include "app/gui/document/recent_files.h"

namespace telltale::gui {

namespace {

using io::validate_project;

/// Problems of `after` that `before` did not already have: an edit is refused for what
/// it breaks, not for an older problem elsewhere (a migrated file, say).
std::vector<std::string> new_problems(const io::Project& before, const io::Project& after) {
  const Validator old_v = validate_project(before);
  const Validator new_v = validate_project(after);  // kept alive: problems() is a reference into it
  const auto& old_p = old_v.problems();
  std::vector<std::string> out;
  for (const auto& p : new_v.problems())
    if (std::find(old_p.begin(), old_p.end(), p) == old_p.end()) out.push_back(p);
  return out;
}

QString join_problems(const std::vector<std::string>& problems) {
  QStringList lines;
  for (const auto& p : problems) lines << QString::fromStdString(p);
  return lines.join(QLatin1Char('\n'));
}

}  // namespace

Document::Document(QObject* parent)
    : QObject(parent),
      project_(default_project()),
      undo_(std::make_unique<QUndoStack>()),
      autosaver_(std::make_unique<Autosaver>(this)) {
  connect(undo_.get(), &QUndoStack::cleanChanged, this, [this](bool clean) { emit dirty_changed(!clean); });
}

Document::~Document() {
  autosaver_->discard_own(autosave_path());  // a crash copy not offered yet stays for the next start
  // The stack's commands point back here: delete them while *this is whole. Deleting a
  // dirty stack emits cleanChanged; with undo_ already null, a listener asking
  // display_name() would crash (quit with unsaved edits did), so silence it first.
  undo_->disconnect(this);
  undo_->blockSignals(true);
  undo_.reset();
}

QString Document::display_name() const {
  const QString name = path_.isEmpty() ? tr("untitled") : QFileInfo(path_).fileName();
  return is_dirty() ? name + QLatin1Char('*') : name;
}

bool Document::is_dirty() const {
  return !undo_->isClean();
}

QString Document::autosave_path() const {
  if (!path_.isEmpty()) return path_ + QStringLiteral(".autosave");
  return untitled_autosave_path();
}

QString Document::untitled_autosave_path() {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  return QDir(dir).filePath(QStringLiteral("untitled.json.autosave"));
}

void Document::adopt_recovered(const io::Project& project, const QString& path, const QString& copy) {
  autosaver_->discard_own(autosave_path());  // the old document's copy
  undo_->clear();
  project_ = project;
  set_path(path);
  undo_->resetClean();  // dirty with no undo step: nothing on disk to go back to
  autosaver_->adopt(copy);
  autosaver_->mark_changed();
  emit project_changed();
  emit dirty_changed(is_dirty());
}

bool Document::recover_untitled() {
  const QString copy = untitled_autosave_path();
  if (!QFileInfo::exists(copy) || autosaver_->owns(copy) || !recovery_prompt_) return false;
  if (!recovery_prompt_(QString(), copy)) {
    autosaver_->discard(copy);  // declined
    return false;
  }
  try {
    const io::Project recovered = io::load_project(copy.toStdString()).project;
    adopt_recovered(recovered, QString(), copy);
    emit load_warnings({tr("Recovered the unsaved untitled project from %1").arg(copy)});
    return true;
  } catch (const std::exception& e) {
    emit load_warnings(
        {tr("The autosave copy %1 could not be read: %2").arg(copy, QString::fromStdString(e.what()))});
    return false;
  }
}

bool Document::recover_unreadable(const QString& path, const QString& load_error) {
  const QFileInfo file(path);
  const QFileInfo copy(path + QStringLiteral(".autosave"));
  // The file cannot be read (missing, damaged since, refused): its autosave copy, whatever
  // the times, is the only readable version of the work; it is offered.
  if (!copy.exists()) return false;
  if (!recovery_prompt_ || !recovery_prompt_(file.absoluteFilePath(), copy.absoluteFilePath())) return false;
  try {
    const io::Project recovered = io::load_project(copy.absoluteFilePath().toStdString()).project;
    adopt_recovered(recovered, file.absoluteFilePath(), copy.absoluteFilePath());
    add_recent_file(path_);
    emit load_warnings({tr("%1 could not be read (%2); the autosave copy %3 was recovered instead. Save to "
                           "replace the file.")
                            .arg(file.fileName(), load_error, copy.fileName())});
    return true;
  } catch (const std::exception&) {
    return false;  // the file's own error is the one to show
  }
}

bool Document::open(const QString& path, QString* error) {
  io::LoadedProject loaded;
  try {
    loaded = io::load_project(path.toStdString());
  } catch (const std::exception& e) {
    const QString why = QString::fromStdString(e.what());
    if (recover_unreadable(path, why)) return true;
    // Nothing is touched: the project, path and history stay as they were.
    if (error != nullptr) *error = why;
    return false;
  }
  QStringList warnings;
  for (const auto& w : loaded.warnings) warnings << QString::fromStdString(w);
  io::Project recovered = loaded.project;
  const bool recover = offer_recovery(path, recovered, warnings);

  autosaver_->discard_own(autosave_path());  // the old document's copy
  undo_->clear();
  project_ = loaded.project;
  set_path(QFileInfo(path).absoluteFilePath());
  undo_->setClean();
  if (recover) {
    // Recovery is an undoable edit on top of the file, so the document is dirty and
    // "undo" shows what was on disk.
    undo_->push(new EditCommand(this, tr("Recover autosave"), loaded.project, recovered, {}));
  }
  add_recent_file(path_);
  emit project_changed();
  emit dirty_changed(is_dirty());
  if (!warnings.isEmpty()) emit load_warnings(warnings);
  return true;
}

bool Document::offer_recovery(const QString& path, io::Project& project, QStringList& warnings) {
  const QFileInfo file(path);
  const QFileInfo copy(path + QStringLiteral(".autosave"));
  if (!copy.exists() || copy.lastModified() <= file.lastModified()) return false;
  if (!recovery_prompt_ || !recovery_prompt_(file.absoluteFilePath(), copy.absoluteFilePath())) {
    if (recovery_prompt_) autosaver_->discard(copy.absoluteFilePath());  // declined
    return false;
  }
  try {
    project = io::load_project(copy.absoluteFilePath().toStdString()).project;
    autosaver_->adopt(copy.absoluteFilePath());
    warnings << tr("Recovered the autosave copy %1").arg(copy.fileName());
    return true;
  } catch (const std::exception& e) {
    warnings << tr("The autosave copy could not be read, the file was opened instead: %1")
                    .arg(QString::fromStdString(e.what()));
    return false;
  }
}

bool Document::save(QString* error) {
  if (path_.isEmpty()) {
    if (error != nullptr) *error = tr("The document has no file name yet: use Save As");
    return false;
  }
  return save_as(path_, error);
}

bool Document::save_as(const QString& path, QString* error) {
  try {
    io::save_project(path.toStdString(), project_);
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
  autosaver_->discard_own(autosave_path());
  set_path(QFileInfo(path).absoluteFilePath());
  autosaver_->discard_own(autosave_path());  // a copy this session wrote for the new name
  undo_->setClean();                         // the history stays: undo past a save is allowed
  add_recent_file(path_);
  return true;
}

void Document::reset(const io::Project& project) {
  autosaver_->discard_own(autosave_path());
  undo_->clear();
  project_ = project;
  set_path(QString());
  undo_->setClean();
  emit project_changed();
}

bool Document::edit(const QString& text, const Mutator& mutate, const QString& merge_key, QString* error) {
  io::Project after = project_;
  mutate(after);
  const auto problems = new_problems(project_, after);
  if (!problems.empty()) {
    const QString message = join_problems(problems);
    if (error != nullptr) *error = message;
    emit edit_refused(message);
    return false;
  }
  if (same_project(project_, after)) return true;  // nothing to record
  const QString key =
      merge_key.isEmpty() ? QString() : merge_key + QLatin1Char('#') + QString::number(merge_generation_);
  undo_->push(new EditCommand(this, text, project_, std::move(after), key));
  return true;
}

void Document::set_project_from_command(const io::Project& p) {
  project_ = p;
  autosaver_->mark_changed();
  emit project_changed();
}

void Document::set_path(const QString& path) {
  if (path == path_) return;
  path_ = path;
  emit file_path_changed(path_);
}

QStringList Document::recent_files() {
  return gui::recent_files();
}

}  // namespace telltale::gui
