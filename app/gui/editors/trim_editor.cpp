// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/trim_editor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/document/document.h"
#include "app/gui/editors/property_fields.h"

namespace telltale::gui {

TrimEditor::TrimEditor(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("editor.trim"));
  auto* layout = new QVBoxLayout(this);
  sail_ = new QComboBox;
  sail_->setObjectName(QStringLiteral("trim.sail"));
  layout->addWidget(sail_);
  auto* grid = new QGridLayout;
  layout->addLayout(grid);
  message_ = new QLabel;
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020"));
  layout->addWidget(message_);
  layout->addStretch(1);
  // Ranges are what a trimmer reaches for; the validators still have the last word.
  add_row(
      QStringLiteral("sheeting"), tr("Sheeting change"), tr("deg"), -15, 15, 0.1,
      [](const io::Project& p, int k) { return trim_of(p, k).sheeting_delta_deg; },
      [](io::Project& p, int k, double v) { trim_of(p, k).sheeting_delta_deg = v; });
  add_row(
      QStringLiteral("twist"), tr("Twist change"), tr("deg"), -15, 15, 0.1,
      [](const io::Project& p, int k) { return trim_of(p, k).twist_delta_deg; },
      [](io::Project& p, int k, double v) { trim_of(p, k).twist_delta_deg = v; });
  add_row(
      QStringLiteral("camber"), tr("Camber scale"), QString(), 0.5, 1.5, 0.01,
      [](const io::Project& p, int k) { return trim_of(p, k).camber_scale; },
      [](io::Project& p, int k, double v) { trim_of(p, k).camber_scale = v; });
  add_row(
      QStringLiteral("heel"), tr("Heel"), tr("deg"), 0, 45, 0.1,
      [](const io::Project& p, int) { return p.analysis.attitude.heel_deg; },
      [](io::Project& p, int, double v) { p.analysis.attitude.heel_deg = v; });
  add_row(
      QStringLiteral("leeway"), tr("Leeway"), tr("deg"), 0, 10, 0.1,
      [](const io::Project& p, int) { return p.analysis.attitude.leeway_deg; },
      [](io::Project& p, int, double v) { p.analysis.attitude.leeway_deg = v; });
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const Row& row = rows_[static_cast<size_t>(r)];
    grid->addWidget(new QLabel(row.slider->toolTip()), r, 0);
    grid->addWidget(row.slider, r, 1);
    grid->addWidget(row.spin, r, 2);
  }
  connect(sail_, &QComboBox::currentIndexChanged, this, &TrimEditor::refresh);
  connect(doc_, &Document::project_changed, this, &TrimEditor::refresh);
  refresh();
}

void TrimEditor::add_row(const QString& name, const QString& label, const QString& unit, double lo, double hi,
                         double step, std::function<double(const io::Project&, int)> get,
                         std::function<void(io::Project&, int, double)> set) {
  Row row{name, new QSlider(Qt::Horizontal), new QDoubleSpinBox, step, std::move(get), std::move(set)};
  row.slider->setObjectName(QStringLiteral("trim.") + name);
  row.slider->setToolTip(label);
  row.spin->setObjectName(QStringLiteral("trim.") + name + QStringLiteral(".value"));
  row.slider->setRange(static_cast<int>(std::lround(lo / step)), static_cast<int>(std::lround(hi / step)));
  row.spin->setRange(-1e6, 1e6);  // typed values beyond the slider go to the validators
  row.spin->setDecimals(step < 0.1 ? 2 : 1);
  row.spin->setSingleStep(step);
  row.spin->setKeyboardTracking(false);
  if (!unit.isEmpty()) row.spin->setSuffix(QLatin1Char(' ') + unit);
  const size_t index = rows_.size();
  connect(row.slider, &QSlider::valueChanged, this,
          [this, index](int ticks) { commit(rows_[index], ticks * rows_[index].step); });
  connect(row.slider, &QSlider::sliderReleased, doc_, &Document::end_merge);
  connect(row.spin, &QDoubleSpinBox::valueChanged, this, [this, index](double v) {
    commit(rows_[index], v);
    doc_->end_merge();
  });
  rows_.push_back(row);
}

QSlider* TrimEditor::slider(const QString& name) const {
  for (const Row& r : rows_)
    if (r.name == name) return r.slider;
  return nullptr;
}

QDoubleSpinBox* TrimEditor::value_box(const QString& name) const {
  for (const Row& r : rows_)
    if (r.name == name) return r.spin;
  return nullptr;
}

int TrimEditor::current_sail() const {
  return std::max(0, sail_->currentIndex());
}
void TrimEditor::set_current_sail(int k) {
  if (k >= 0 && k < sail_->count()) sail_->setCurrentIndex(k);
}
QString TrimEditor::message() const {
  return message_->text();
}

void TrimEditor::commit(const Row& row, double value) {
  if (updating_ || doc_->project().analysis.sails.empty()) return;
  const int k = current_sail();
  QString error;
  const bool ok = doc_->edit(
      tr("Trim %1").arg(row.slider->toolTip()), [&](io::Project& p) { row.set(p, k, value); },
      QStringLiteral("trim[%1].%2").arg(k).arg(row.name), &error);
  message_->setText(ok ? QString() : refusal_message(doc_->project(), error));
  if (!ok) refresh();
}

void TrimEditor::refresh() {
  updating_ = true;
  const auto& sails = doc_->project().analysis.sails;
  set_sail_names(sail_, sails);
  const int k = current_sail();
  for (const Row& r : rows_) {
    const double v = sails.empty() ? 0.0 : r.get(doc_->project(), k);
    const QSignalBlocker b1(r.slider), b2(r.spin);
    r.slider->setValue(static_cast<int>(std::lround(v / r.step)));
    r.spin->setValue(v);
  }
  updating_ = false;
}

}  // namespace telltale::gui
