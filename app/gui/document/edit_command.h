// SPDX-License-Identifier: GPL-3.0-or-later
// One document edit: the project before and after (io::Project is a value type, a few
// kB for a rig). Commands with the same merge key merge, so a drag is one undo step.
#pragma once
#include <QString>
#include <QUndoCommand>

#include "io/project.h"

namespace telltale::gui {

class Document;

class EditCommand : public QUndoCommand {
 public:
  EditCommand(Document* doc, const QString& text, io::Project before, io::Project after, QString merge_key);
  void undo() override;
  void redo() override;
  int id() const override { return merge_key_.isEmpty() ? -1 : kMergeableId; }
  bool mergeWith(const QUndoCommand* other) override;

  static constexpr int kMergeableId = 0x7e11;

 private:
  Document* doc_;
  io::Project before_;
  io::Project after_;
  QString merge_key_;
};

/// True when two projects serialise to the same canonical JSON.
bool same_project(const io::Project& a, const io::Project& b);

}  // namespace telltale::gui
