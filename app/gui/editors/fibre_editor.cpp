// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/fibre_editor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>
#include <algorithm>

#include "app/gui/document/document.h"
#include "app/gui/editors/fibre_canvas.h"
#include "app/gui/editors/property_editor.h"
#include "app/gui/editors/property_fields.h"

namespace telltale::gui {

namespace {

/// A free-form fibre a designer starts from: a diagonal load path from low luff to high
/// leech, three points so the middle one can be dragged into a curve.
structure::Fibre new_free_fibre() {
  structure::Fibre f;
  f.points_uv = {Vec2(0.15, 0.2), Vec2(0.5, 0.45), Vec2(0.85, 0.7)};
  f.strength_N = 2e4;
  return f;
}

}  // namespace

FibreEditor::FibreEditor(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("editor.fibres"));
  sails_ = new QComboBox;
  sails_->setObjectName(QStringLiteral("fibre.sail"));
  list_ = new QListWidget;
  list_->setObjectName(QStringLiteral("fibre.list"));
  list_->setMaximumHeight(130);
  auto* add_preset = new QPushButton(tr("Add preset"));
  auto* add_free = new QPushButton(tr("Add free fibre"));
  remove_ = new QPushButton(tr("Remove"));
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {add_preset, add_free, remove_}) buttons->addWidget(b);
  fields_ = new PropertyEditor(doc_);
  free_box_ = new QWidget;
  auto* free_row = new QHBoxLayout(free_box_);
  free_row->setContentsMargins(0, 0, 0, 0);
  free_strength_ = new QDoubleSpinBox;
  free_strength_->setObjectName(QStringLiteral("fibre.free_strength"));
  free_strength_->setRange(-1e12, 1e12);  // the validator, not the spin box, decides what is allowed
  free_strength_->setDecimals(0);
  free_strength_->setSuffix(QStringLiteral(" N"));
  free_strength_->setKeyboardTracking(false);
  free_row->addWidget(new QLabel(tr("Strength (AE)")));
  free_row->addWidget(free_strength_, 1);
  message_ = new QLabel;
  message_->setObjectName(QStringLiteral("fibre.message"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020"));
  canvas_ = new FibreCanvas(doc_);

  auto* side = new QVBoxLayout;
  side->addWidget(sails_);
  side->addWidget(list_);
  side->addLayout(buttons);
  side->addWidget(fields_);
  side->addWidget(free_box_);
  side->addWidget(message_);
  side->addStretch(1);
  auto* column = new QWidget;
  column->setLayout(side);
  column->setMaximumWidth(340);
  layout_ = new QBoxLayout(QBoxLayout::LeftToRight, this);
  layout_->addWidget(column);
  layout_->addWidget(canvas_, 1);
  connect_controls(add_preset, add_free);
  connect(doc_, &Document::project_changed, this, &FibreEditor::refresh);
  refresh();
}

// Sail choice, list selection, add / remove and the free fibre's strength: each an edit.
void FibreEditor::connect_controls(QPushButton* add_preset, QPushButton* add_free) {
  connect(sails_, &QComboBox::currentIndexChanged, this, [this](int k) {
    if (updating_ || k < 0) return;
    sail_ = k;
    row_ = 0;
    refresh();
  });
  connect(list_, &QListWidget::currentRowChanged, this, [this](int r) {
    if (!updating_ && r >= 0) select_row(r);
  });
  connect(add_preset, &QPushButton::clicked, this, [this] {
    const int at = layout_count();
    const size_t k = static_cast<size_t>(sail_);
    if (edit(tr("Add fibre preset"),
             [k](io::Project& p) { p.analysis.sails[k].fibre_layouts.push_back({}); }))
      select_row(at);
  });
  connect(add_free, &QPushButton::clicked, this, [this] {
    const int at = layout_count() + free_count();
    const size_t k = static_cast<size_t>(sail_);
    if (edit(tr("Add free fibre"),
             [k](io::Project& p) { p.analysis.sails[k].membrane.fibres.push_back(new_free_fibre()); }))
      select_row(at);
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    const size_t k = static_cast<size_t>(sail_);
    const int r = row_, nl = layout_count();
    if (r < 0 || r >= nl + free_count()) return;
    edit(r < nl ? tr("Remove fibre preset") : tr("Remove free fibre"), [k, r, nl](io::Project& p) {
      auto& s = p.analysis.sails[k];
      if (r < nl)
        s.fibre_layouts.erase(s.fibre_layouts.begin() + r);
      else
        s.membrane.fibres.erase(s.membrane.fibres.begin() + (r - nl));
    });
  });
  connect(free_strength_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (updating_) return;
    const size_t k = static_cast<size_t>(sail_), f = static_cast<size_t>(row_ - layout_count());
    edit(
        tr("Set free fibre strength"),
        [k, f, v](io::Project& p) { p.analysis.sails[k].membrane.fibres[f].strength_N = v; },
        QStringLiteral("sails[%1].membrane.fibres[%2].strength_N").arg(sail_).arg(f));
    doc_->end_merge();
  });
}

int FibreEditor::layout_count() const {
  const auto& s = doc_->project().analysis.sails;
  return sail_ < static_cast<int>(s.size())
             ? static_cast<int>(s[static_cast<size_t>(sail_)].fibre_layouts.size())
             : 0;
}

int FibreEditor::free_count() const {
  const auto& s = doc_->project().analysis.sails;
  return sail_ < static_cast<int>(s.size())
             ? static_cast<int>(s[static_cast<size_t>(sail_)].membrane.fibres.size())
             : 0;
}

QString FibreEditor::message() const {
  return message_->text();
}

void FibreEditor::resizeEvent(QResizeEvent* e) {
  // Side by side when there is room; in a narrow dock the plan on top, the list under it.
  constexpr int kSideBySide_px = 760;
  layout_->setDirection(width() >= kSideBySide_px ? QBoxLayout::LeftToRight : QBoxLayout::BottomToTop);
  QWidget::resizeEvent(e);
}

bool FibreEditor::edit(const QString& text, const std::function<void(io::Project&)>& change,
                       const QString& key) {
  QString error;
  const bool ok = doc_->edit(text, change, key, &error);
  message_->setText(ok ? QString() : refusal_message(doc_->project(), error));
  if (!ok) refresh();  // put the accepted values back
  return ok;
}

void FibreEditor::set_item(const ItemRef& item) {
  using K = ItemRef::Kind;
  if (item.kind != K::kFibreLayouts && item.kind != K::kFibreLayout && item.kind != K::kSail) return;
  if (item.sail < 0 || item.sail >= static_cast<int>(doc_->project().analysis.sails.size())) return;
  sail_ = item.sail;
  row_ = item.kind == K::kFibreLayout ? item.index
                                      : std::min(row_, std::max(0, layout_count() + free_count() - 1));
  refresh();
}

void FibreEditor::select_row(int row) {
  row_ = row;
  show_selection();
}

void FibreEditor::refresh() {
  const auto& sails = doc_->project().analysis.sails;
  updating_ = true;
  sail_ = std::clamp(sail_, 0, std::max(0, static_cast<int>(sails.size()) - 1));
  QStringList names;
  for (const auto& s : sails) names << QString::fromStdString(s.plan.name);
  QStringList shown;
  for (int i = 0; i < sails_->count(); ++i) shown << sails_->itemText(i);
  if (shown != names) {
    sails_->clear();
    sails_->addItems(names);
  }
  sails_->setCurrentIndex(sail_);
  sails_->setVisible(names.size() > 1);
  list_->clear();
  if (sail_ < static_cast<int>(sails.size())) {
    const auto& s = sails[static_cast<size_t>(sail_)];
    for (size_t l = 0; l < s.fibre_layouts.size(); ++l) {
      const auto& fl = s.fibre_layouts[l];
      list_->addItem(tr("%1. %2, %3 x %4 N")
                         .arg(l + 1)
                         .arg(QString::fromStdString(coupling::to_string(fl.kind)))
                         .arg(fl.count)
                         .arg(fl.strength_N_each, 0, 'g', 3));
    }
    for (size_t f = 0; f < s.membrane.fibres.size(); ++f)
      list_->addItem(tr("Free fibre %1, %2 points, %3 N")
                         .arg(f + 1)
                         .arg(s.membrane.fibres[f].points_uv.size())
                         .arg(s.membrane.fibres[f].strength_N, 0, 'g', 3));
  }
  updating_ = false;
  row_ = std::clamp(row_, 0, std::max(0, list_->count() - 1));
  show_selection();
}

void FibreEditor::show_selection() {
  updating_ = true;
  const int nl = layout_count(), nf = free_count();
  list_->setCurrentRow(row_ < nl + nf ? row_ : -1);
  remove_->setEnabled(row_ < nl + nf);
  const ItemRef want = row_ < nl ? ItemRef{ItemRef::Kind::kFibreLayout, sail_, row_} : ItemRef{};
  if (!(fields_->item() == want)) fields_->set_item(want);
  fields_->setVisible(row_ < nl);
  const bool free = row_ >= nl && row_ < nl + nf;
  free_box_->setVisible(free);
  if (free)
    free_strength_->setValue(doc_->project()
                                 .analysis.sails[static_cast<size_t>(sail_)]
                                 .membrane.fibres[static_cast<size_t>(row_ - nl)]
                                 .strength_N);
  canvas_->set_sail(sail_);
  canvas_->set_selected_layout(row_ < nl ? row_ : -1);
  updating_ = false;
}

}  // namespace telltale::gui
