// SPDX-License-Identifier: GPL-3.0-or-later
// The editable fields of each project-tree item: label, project-file path (used in
// messages and as the undo merge key), quantity (decides the unit shown) and SI
// accessors. The property editor is generic over this table.
#pragma once
#include <QString>
#include <QStringList>
#include <functional>
#include <vector>

#include "app/gui/document/units.h"
#include "app/gui/editors/item_ref.h"
#include "io/project.h"

class QComboBox;

namespace telltale::gui {

/// One row of the property editor, made from a field-table entry (core/option_table.h):
/// label, unit, range and help come from the table, so the GUI offers what the file
/// format and the validators accept.
struct Field {
  QString label;
  QString path;  ///< e.g. "sails[0].plan.foot_chord_m"
  Quantity quantity = Quantity::kRatio;
  QStringList choices;  ///< non-empty: an enum shown as a combo box, value = index
  QString unit;         ///< the table's unit, shown when the quantity has no display unit
  double lo = 0.0;      ///< SI limits of the table (the validators refuse values beyond)
  double hi = 0.0;
  QString tooltip;  ///< help, path, range and unit
  std::function<double(const io::Project&)> get;
  std::function<void(io::Project&, double)> set;
  /// Whether the project uses the field as it stands (empty: always). A field it does not
  /// use (the apparent-wind inputs in true-wind mode) is shown disabled, so that a value the
  /// solver ignores is never read as the one it uses.
  std::function<bool(const io::Project&)> used;
  QString unused_note;  ///< why, when it is not used
};

/// The field's range as the user sees it: "lo .. hi unit" in the display unit (speeds in kn
/// or m/s by preference); empty for a choice.
QString range_text(const Field& f);

/// A refused edit of `f` to `si` (SI), as the user sees the field: its label, the value in
/// the display unit, the JSON path, and the limit it breaks ("0.01 m <= Foot chord <= 100 m");
/// a value within the range was refused by a rule across fields: `reason` (the validator's
/// messages) says which.
QString refusal_text(const Field& f, double si, const QString& reason);

/// The validator's messages of a refused edit (one per line, "path = value unit, violated
/// constraint: ..."), each line whose path is a field of `project` rewritten by
/// refusal_text (label, value in the display unit, path, limit); other lines as they are.
QString readable_refusal(const io::Project& project, const QString& reason);

/// The one wording of a refused edit for every editor: "Refused: " and the validator's lines
/// as readable_refusal words them (labels, values and limits in the units the fields are
/// edited in: speeds by the preference, angles in degrees, a station's camber and draft in %).
/// With `edited` (the field the user changed to `si`), a refusal whose lines do not name that
/// field starts with it.
QString refusal_message(const io::Project& project, const QString& error, const Field* edited = nullptr,
                        double si = 0.0);

/// The fields of mould station `station` of sail `sail` (the Mould editor's columns, in table
/// order: height, camber [%], draft [%], twist [deg], Sailcut's leech and luff factors).
std::vector<Field> mould_station_fields(int sail, int station);

/// Fields of `item`; empty when the item has none (a group, the results) or does not
/// exist in `project` any more.
std::vector<Field> fields_for(const ItemRef& item, const io::Project& project);

/// Trim of sail k, the trims list grown to the sail count first (an empty list = no change).
/// Fills a sail chooser with the sails' names, rebuilt whenever a name differs (not only the
/// count: a project opened with as many sails as the last one has other names), the
/// selection kept where it still exists; signals blocked.
void set_sail_names(QComboBox* box, const std::vector<coupling::SailCase>& sails);

coupling::SailTrim& trim_of(io::Project& project, int sail);
const coupling::SailTrim& trim_of(const io::Project& project, int sail);

}  // namespace telltale::gui
