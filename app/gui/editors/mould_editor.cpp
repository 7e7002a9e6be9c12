// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/mould_editor.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "app/gui/document/document.h"
#include "app/gui/editors/property_fields.h"
#include "app/gui/editors/section_view.h"

namespace telltale::gui {

namespace {

/// Table columns: the station fields (mould_station_fields, in table order), each in the
/// unit it is edited in (camber and draft in %), with these decimals.
constexpr int kDecimals[] = {3, 2, 1, 2, 3, 3};
constexpr int kColumnCount = 6;
constexpr int kFirstSailcutColumn = 4;  // Sailcut's profile factors: used by the sailcut family only

QString header_of(const Field& f) {
  const QString unit = unit_label(f.quantity).isEmpty() ? f.unit : unit_label(f.quantity);
  return unit.isEmpty() ? f.label : QStringLiteral("%1 [%2]").arg(f.label, unit);
}

}  // namespace

MouldEditor::MouldEditor(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("editor.mould"));
  sail_ = new QComboBox;
  sail_->setObjectName(QStringLiteral("mould.sail"));
  table_ = new QTableWidget(0, kColumnCount);
  table_->setObjectName(QStringLiteral("mould.stations"));
  const std::vector<Field> columns = mould_station_fields(0, 0);  // labels and units only
  Q_ASSERT(static_cast<int>(columns.size()) == kColumnCount);
  for (int c = 0; c < kColumnCount; ++c) {
    auto* header = new QTableWidgetItem(header_of(columns[static_cast<size_t>(c)]));
    header->setToolTip(columns[static_cast<size_t>(c)].tooltip);
    table_->setHorizontalHeaderItem(c, header);
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  section_ = new SectionView;
  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020"));
  auto* add = new QPushButton(tr("Add station"));
  auto* remove = new QPushButton(tr("Remove station"));
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Sail")));
  top->addWidget(sail_, 1);
  top->addWidget(add);
  top->addWidget(remove);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(table_, 1);
  layout->addWidget(section_, 1);
  layout->addWidget(message_);
  connect(sail_, &QComboBox::currentIndexChanged, this, &MouldEditor::refresh);
  connect(table_, &QTableWidget::cellChanged, this, &MouldEditor::on_cell_changed);
  connect(table_, &QTableWidget::currentCellChanged, this, &MouldEditor::refresh);
  connect(add, &QPushButton::clicked, this, &MouldEditor::add_station);
  connect(remove, &QPushButton::clicked, this, &MouldEditor::remove_station);
  connect(doc_, &Document::project_changed, this, &MouldEditor::refresh);
  refresh();
}

int MouldEditor::current_sail() const {
  return std::max(0, sail_->currentIndex());
}
QString MouldEditor::message() const {
  return message_->text();
}

void MouldEditor::refresh() {
  if (updating_) return;
  updating_ = true;
  const auto& sails = doc_->project().analysis.sails;
  set_sail_names(sail_, sails);
  if (sails.empty()) {
    table_->setRowCount(0);
    updating_ = false;
    return;
  }
  const geometry::SailPlan& plan = sails[static_cast<size_t>(current_sail())].plan;
  table_->setRowCount(static_cast<int>(plan.stations.size()));
  // Sailcut's two factors shape the sailcut family only: shown for it, hidden otherwise.
  const bool sailcut = plan.camber_family == geometry::CamberFamily::kSailcut;
  for (int c = kFirstSailcutColumn; c < kColumnCount; ++c) table_->setColumnHidden(c, !sailcut);
  for (int r = 0; r < table_->rowCount(); ++r) {
    const std::vector<Field> fields = mould_station_fields(current_sail(), r);
    for (int c = 0; c < kColumnCount; ++c) {
      const Field& f = fields[static_cast<size_t>(c)];
      const QString text = QString::number(to_display(f.quantity, f.get(doc_->project())), 'f', kDecimals[c]);
      if (QTableWidgetItem* item = table_->item(r, c))
        item->setText(text);  // items are kept: refresh can run inside their own cellChanged
      else
        table_->setItem(r, c, new QTableWidgetItem(text));
    }
  }
  const int row = std::clamp(table_->currentRow(), 0, std::max(0, table_->rowCount() - 1));
  if (!plan.stations.empty()) {
    const auto& st = plan.stations[static_cast<size_t>(row)];
    section_->set_section(plan.camber_family, st.camber_ratio, st.draft_fraction, st.twist_deg,
                          st.height_fraction, {st.leech_factor, st.luff_factor});
  }
  updating_ = false;
}

void MouldEditor::on_cell_changed(int row, int column) {
  if (updating_ || column < 0 || column >= kColumnCount) return;
  bool number = false;
  const double shown = table_->item(row, column)->text().toDouble(&number);
  const Field f = mould_station_fields(current_sail(), row)[static_cast<size_t>(column)];
  const double si = from_display(f.quantity, shown);  // camber 12.5 % -> 0.125
  QString error = tr("%1: not a number: \"%2\"").arg(header_of(f), table_->item(row, column)->text());
  const bool ok = number && doc_->edit(
                                tr("Edit mould station %1").arg(row + 1),
                                [&](io::Project& p) { f.set(p, si); }, {}, &error);
  message_->setText(ok ? QString() : refusal_message(doc_->project(), error));
  if (!ok) refresh();
}

void MouldEditor::add_station() {
  const int k = current_sail();
  if (doc_->project().analysis.sails.empty()) return;
  QString error;
  // A new station halfway between the two highest-apart neighbours keeps the heights sorted.
  const bool ok = doc_->edit(
      tr("Add mould station"),
      [k](io::Project& p) {
        auto& st = p.analysis.sails[static_cast<size_t>(k)].plan.stations;
        if (st.size() < 2) {  // one station: add the other end of the luff
          geometry::MouldStation other = st.front();
          other.height_fraction = st.front().height_fraction < 0.5 ? 1.0 : 0.0;
          st.insert(other.height_fraction > st.front().height_fraction ? st.end() : st.begin(), other);
          return;
        }
        size_t gap = 0;
        for (size_t i = 1; i + 1 < st.size(); ++i)
          if (st[i + 1].height_fraction - st[i].height_fraction >
              st[gap + 1].height_fraction - st[gap].height_fraction)
            gap = i;
        geometry::MouldStation mid = st[gap];
        mid.height_fraction = 0.5 * (st[gap].height_fraction + st[gap + 1].height_fraction);
        mid.camber_ratio = 0.5 * (st[gap].camber_ratio + st[gap + 1].camber_ratio);
        mid.draft_fraction = 0.5 * (st[gap].draft_fraction + st[gap + 1].draft_fraction);
        mid.twist_deg = 0.5 * (st[gap].twist_deg + st[gap + 1].twist_deg);
        mid.leech_factor = 0.5 * (st[gap].leech_factor + st[gap + 1].leech_factor);
        mid.luff_factor = 0.5 * (st[gap].luff_factor + st[gap + 1].luff_factor);
        st.insert(st.begin() + static_cast<long>(gap) + 1, mid);
      },
      {}, &error);
  message_->setText(ok ? QString() : refusal_message(doc_->project(), error));
}

void MouldEditor::remove_station() {
  const int k = current_sail();
  const int row = table_->currentRow();
  if (doc_->project().analysis.sails.empty() || row < 0) return;
  QString error;
  const bool ok = doc_->edit(
      tr("Remove mould station"),
      [k, row](io::Project& p) {
        auto& st = p.analysis.sails[static_cast<size_t>(k)].plan.stations;
        st.erase(st.begin() + row);
      },
      {}, &error);
  message_->setText(ok ? QString() : refusal_message(doc_->project(), error));
}

}  // namespace telltale::gui
