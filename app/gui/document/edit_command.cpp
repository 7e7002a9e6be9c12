// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/edit_command.h"

#include "app/gui/document/document.h"

namespace telltale::gui {

EditCommand::EditCommand(Document* doc, const QString& text, io::Project before, io::Project after,
                         QString merge_key)
    : QUndoCommand(text),
      doc_(doc),
      before_(std::move(before)),
      after_(std::move(after)),
      merge_key_(std::move(merge_key)) {}

void EditCommand::undo() {
  doc_->set_project_from_command(before_);
}
void EditCommand::redo() {
  doc_->set_project_from_command(after_);
}

bool EditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const EditCommand*>(other);
  if (o == nullptr || o->merge_key_ != merge_key_) return false;
  after_ = o->after_;
  // A drag that came back to where it started leaves nothing to undo.
  setObsolete(same_project(before_, after_));
  return true;
}

bool same_project(const io::Project& a, const io::Project& b) {
  return io::project_to_json(a) == io::project_to_json(b);
}

}  // namespace telltale::gui
