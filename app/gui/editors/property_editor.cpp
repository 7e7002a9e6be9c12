// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/property_editor.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/gui/document/document.h"
#include "coupling/mast_placement.h"

namespace telltale::gui {

namespace {

constexpr double kSpinLimit = 1e9;

/// Swallows wheel events on editors without focus: scrolling the form must not change a
/// value the mouse happens to pass over (seen under Xvfb: a scroll set the reference
/// height to 0 m).
class WheelGuard : public QObject {
 public:
  using QObject::QObject;
  bool eventFilter(QObject* watched, QEvent* e) override {
    auto* w = qobject_cast<QWidget*>(watched);
    if (e->type() == QEvent::Wheel && w != nullptr && !w->hasFocus()) {
      e->ignore();
      return true;
    }
    return false;
  }
};  // the validators, not the spin box, decide what is allowed

QString title_of(const ItemRef& item, const io::Project& p) {
  using K = ItemRef::Kind;
  const auto sail_name = [&] {
    return item.sail >= 0 && item.sail < static_cast<int>(p.analysis.sails.size())
               ? QString::fromStdString(p.analysis.sails[static_cast<size_t>(item.sail)].plan.name)
               : QString();
  };
  switch (item.kind) {
    case K::kRig:
      return QObject::tr("Rig");
    case K::kSail:
      return QObject::tr("Sail: %1").arg(sail_name());
    case K::kFibreLayouts:
      return QObject::tr("Fibre layouts of %1").arg(sail_name());
    case K::kFibreLayout:
      return QObject::tr("Fibre layout %1 of %2").arg(item.index + 1).arg(sail_name());
    case K::kBattens:
      return QObject::tr("Battens of %1").arg(sail_name());
    case K::kBatten:
      return QObject::tr("Batten %1 of %2").arg(item.index + 1).arg(sail_name());
    case K::kWind:
      return QObject::tr("Wind");
    case K::kTrim:
      return QObject::tr("Trim of %1").arg(sail_name());
    case K::kSolver:
      return QObject::tr("Solver");
    case K::kResults:
      return QObject::tr("Results (shown in the plots while a run goes on)");
    case K::kMast:
      return QObject::tr("Mast");
    case K::kHull:
      return p.analysis.hull && !p.analysis.hull->offsets_csv.empty()
                 ? QObject::tr("Hull (offsets: %1)").arg(QString::fromStdString(p.analysis.hull->offsets_csv))
                 : QObject::tr("Hull");
    case K::kNone:
      break;
  }
  return QObject::tr("Select an item in the project tree to edit it.");
}

}  // namespace

PropertyEditor::PropertyEditor(Document* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  setObjectName(QStringLiteral("property.editor"));
  auto* layout = new QVBoxLayout(this);
  title_ = new QLabel;
  title_->setStyleSheet(QStringLiteral("font-weight: bold"));
  layout->addWidget(title_);
  form_host_ = new QWidget;
  form_ = new QFormLayout(form_host_);
  layout->addWidget(form_host_);
  buttons_ = new QHBoxLayout;
  layout->addLayout(buttons_);
  message_ = new QLabel;
  message_->setObjectName(QStringLiteral("property.message"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020"));
  layout->addWidget(message_);
  layout->addStretch(1);
  connect(doc_, &Document::project_changed, this, [this] {
    if (fields_for(item_, doc_->project()).size() != fields_.size() || bodies_key() != bodies_key_)
      rebuild();
    else
      refresh_values();
  });
  rebuild();
}

void PropertyEditor::set_item(const ItemRef& item) {
  item_ = item;
  message_->clear();
  rebuild();
}

QString PropertyEditor::message() const {
  return message_->text();
}

QWidget* PropertyEditor::editor_for(const QString& path) const {
  for (size_t k = 0; k < fields_.size(); ++k)
    if (fields_[k].path == path) return editors_[k];
  return nullptr;
}

QString PropertyEditor::bodies_key() const {
  const io::Project& p = doc_->project();
  return QStringLiteral("%1%2").arg(p.analysis.mast ? 'm' : '-').arg(p.analysis.hull ? 'h' : '-');
}

void PropertyEditor::rebuild() {
  bodies_key_ = bodies_key();
  while (form_->rowCount() > 0) form_->removeRow(0);
  while (QLayoutItem* b = buttons_->takeAt(0)) {
    delete b->widget();
    delete b;
  }
  editors_.clear();
  fields_ = fields_for(item_, doc_->project());
  title_->setText(title_of(item_, doc_->project()));
  for (size_t k = 0; k < fields_.size(); ++k) {
    const Field& f = fields_[k];
    QWidget* editor = nullptr;
    if (!f.choices.isEmpty()) {
      auto* combo = new QComboBox;
      combo->addItems(f.choices);
      connect(combo, &QComboBox::currentIndexChanged, this, [this, k](int index) { commit(k, index, true); });
      editor = combo;
    } else {
      auto* spin = new QDoubleSpinBox;
      spin->setRange(-kSpinLimit, kSpinLimit);
      spin->setDecimals(display_decimals(f.quantity));
      const QString unit = unit_label(f.quantity).isEmpty() ? f.unit : unit_label(f.quantity);
      if (!unit.isEmpty()) spin->setSuffix(QLatin1Char(' ') + unit);
      spin->setKeyboardTracking(false);  // one edit per Enter / focus change / arrow step
      connect(spin, &QDoubleSpinBox::valueChanged, this, [this, k](double v) { commit(k, v, false); });
      connect(spin, &QDoubleSpinBox::editingFinished, doc_, &Document::end_merge);
      editor = spin;
    }
    editor->setFocusPolicy(Qt::StrongFocus);
    editor->installEventFilter(new WheelGuard(editor));
    editor->setObjectName(f.path);
    editor->setToolTip(f.tooltip);
    editors_.push_back(editor);
    form_->addRow(f.label, editor);
  }
  add_collection_buttons();
  refresh_values();
}

void PropertyEditor::refresh_values() {
  const QSignalBlocker guard(this);
  updating_ = true;
  for (size_t k = 0; k < fields_.size(); ++k) {
    const double si = fields_[k].get(doc_->project());
    if (auto* combo = qobject_cast<QComboBox*>(editors_[k]))
      combo->setCurrentIndex(static_cast<int>(si));
    else if (auto* spin = qobject_cast<QDoubleSpinBox*>(editors_[k]))
      spin->setValue(to_display(fields_[k].quantity, si));
    const bool used = !fields_[k].used || fields_[k].used(doc_->project());
    editors_[k]->setEnabled(used);
    editors_[k]->setToolTip(used ? fields_[k].tooltip
                                 : fields_[k].unused_note + QLatin1Char('\n') + fields_[k].tooltip);
  }
  updating_ = false;
}

void PropertyEditor::commit(size_t k, double shown, bool end_of_edit) {
  if (updating_ || k >= fields_.size()) return;
  const Field f = fields_[k];  // a copy: the edit may rebuild the form
  const double si = f.choices.isEmpty() ? from_display(f.quantity, shown) : shown;
  QString error;
  const bool ok = doc_->edit(
      tr("Set %1").arg(f.label), [&f, si](io::Project& p) { f.set(p, si); }, f.path, &error);
  message_->setText(ok ? QString() : refusal_message(doc_->project(), error, &f, si));
  if (!ok) refresh_values();  // put the accepted value back
  if (end_of_edit) doc_->end_merge();
}

void PropertyEditor::add_collection_buttons() {
  using K = ItemRef::Kind;
  const int k = item_.sail;
  auto button = [this](const QString& text, std::function<void(io::Project&)> change) {
    auto* b = new QPushButton(text);
    connect(b, &QPushButton::clicked, this, [this, text, change] {
      QString error;
      const bool ok = doc_->edit(text, change, {}, &error);
      message_->setText(ok ? QString() : refusal_message(doc_->project(), error));
    });
    buttons_->addWidget(b);
  };
  auto sail = [k](io::Project& p) -> coupling::SailCase& { return p.analysis.sails[static_cast<size_t>(k)]; };
  if (item_.kind == K::kFibreLayouts)
    button(tr("Add fibre layout"), [sail](io::Project& p) { sail(p).fibre_layouts.push_back({}); });
  if (item_.kind == K::kBattens) {
    button(tr("Add batten"), [sail](io::Project& p) {
      auto& b = sail(p).battens;
      coupling::BattenPlacement next;
      next.height_fraction = b.empty() ? 0.25 : std::min(0.95, b.back().height_fraction + 0.2);
      b.push_back(next);
    });
  }
  // The bodies (docs/bodies.md), one undo step each: the mast ahead of the main's luff
  // (coupling/mast_placement.h), the hull with the library's defaults.
  const io::Project& now = doc_->project();
  if (item_.kind == K::kRig && !now.analysis.mast)
    button(tr("Add mast"),
           [](io::Project& p) { p.analysis.mast = coupling::mast_ahead_of_luff(p.analysis.sails); });
  if (item_.kind == K::kRig && !now.analysis.hull)
    button(tr("Add hull"), [](io::Project& p) { p.analysis.hull.emplace(); });
  if (item_.kind == K::kMast) button(tr("Remove mast"), [](io::Project& p) { p.analysis.mast.reset(); });
  if (item_.kind == K::kHull) button(tr("Remove hull"), [](io::Project& p) { p.analysis.hull.reset(); });
  const int i = item_.index;
  if (item_.kind == K::kFibreLayout)
    button(tr("Remove layout"),
           [sail, i](io::Project& p) { sail(p).fibre_layouts.erase(sail(p).fibre_layouts.begin() + i); });
  if (item_.kind == K::kBatten)
    button(tr("Remove batten"),
           [sail, i](io::Project& p) { sail(p).battens.erase(sail(p).battens.begin() + i); });
}

}  // namespace telltale::gui
