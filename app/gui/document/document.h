// SPDX-License-Identifier: GPL-3.0-or-later
// The open project as an undoable document (Tiled style: every change is a
// QUndoCommand). The model is io::Project (coupling::Case + outputs): no second model.
//
//   Document doc;
//   doc.open(path, &error);                        // false: `error` names the problem,
//                                                   // the current document is untouched
//   doc.edit(tr("Sheeting"), [](io::Project& p) { p.analysis.sails[0].plan.sheeting_angle_deg = 15; },
//            "sails[0].plan.sheeting_angle_deg"); // refused with the limit if out of range
//   doc.undo_stack()->undo();
//
// Dirty state = the undo stack's clean index; saving keeps the history. An autosave copy
// is written in the background (autosave.h) and offered back at open after a crash.
#pragma once
#include <QObject>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>

#include "io/project.h"

class QUndoStack;

namespace telltale::gui {

class Autosaver;

class Document : public QObject {
  Q_OBJECT
 public:
  using Mutator = std::function<void(io::Project&)>;
  /// Asked at open when an autosave newer than the file exists; true = recover it.
  using RecoveryPrompt = std::function<bool(const QString& project_path, const QString& autosave_path)>;

  explicit Document(QObject* parent = nullptr);
  /// An orderly shutdown removes the autosave copy (it only outlives a crash).
  ~Document() override;

  const io::Project& project() const { return project_; }
  QUndoStack* undo_stack() const { return undo_.get(); }
  QString file_path() const { return path_; }
  /// File name, or "untitled", with "*" when dirty.
  QString display_name() const;
  bool is_dirty() const;

  /// Loads and validates `path`. On failure returns false, `error` holds the io layer's
  /// message (JSON path or line:column, value, limit) and nothing changes, unless an
  /// autosave copy newer than the file (or the file is gone) exists: it is offered, and
  /// recovered it becomes the document (dirty, under the file's name; load_warnings says so).
  bool open(const QString& path, QString* error = nullptr);
  bool save(QString* error = nullptr);
  bool save_as(const QString& path, QString* error = nullptr);
  /// A new, untitled document (history cleared).
  void reset(const io::Project& project);
  /// At start-up: the untitled document's autosave left by a crash is offered (the prompt
  /// gets an empty project path). True when it was recovered (dirty, untitled); declined,
  /// the copy is removed. A copy not offered is never removed by this session.
  bool recover_untitled();
  static QString untitled_autosave_path();

  /// Applies `mutate` to a copy, validates the copy (coupling::Case::validate) and pushes
  /// an undo command if it is valid; otherwise refuses: returns false, emits
  /// edit_refused and sets `error` to the validator's message (field, value, limit).
  /// Consecutive edits with the same non-empty `merge_key` merge into one undo step
  /// (a slider drag) until end_merge().
  bool edit(const QString& text, const Mutator& mutate, const QString& merge_key = {},
            QString* error = nullptr);
  /// Ends the current merge run (call on slider / handle release).
  void end_merge() { ++merge_generation_; }

  void set_recovery_prompt(RecoveryPrompt prompt) { recovery_prompt_ = std::move(prompt); }
  /// `<file>.autosave` beside a saved file; untitled_autosave_path() otherwise.
  QString autosave_path() const;
  Autosaver& autosaver() const { return *autosaver_; }

  static QStringList recent_files();

 signals:
  /// After every edit, undo, redo, open or reset.
  void project_changed();
  void file_path_changed(const QString& path);
  void dirty_changed(bool dirty);
  void edit_refused(const QString& message);
  /// Non-fatal remarks of a load (unknown keys, migration, recovery).
  void load_warnings(const QStringList& warnings);

 private:
  friend class EditCommand;
  void set_project_from_command(const io::Project& p);
  void set_path(const QString& path);
  bool offer_recovery(const QString& path, io::Project& project, QStringList& warnings);
  /// `path` failed to load with `load_error`: offers its newer autosave copy.
  bool recover_unreadable(const QString& path, const QString& load_error);
  void adopt_recovered(const io::Project& project, const QString& path, const QString& copy);

  io::Project project_;
  QString path_;
  std::unique_ptr<QUndoStack> undo_;
  std::unique_ptr<Autosaver> autosaver_;
  RecoveryPrompt recovery_prompt_;
  int merge_generation_ = 0;
};

}  // namespace telltale::gui
