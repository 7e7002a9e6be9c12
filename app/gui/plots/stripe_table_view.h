// SPDX-License-Identifier: GPL-3.0-or-later
// The stripe table (the sailmaker's draft stripes): camber, draft, twist, entry and exit of
// the mould and of the flying shape at the chosen heights (geometry/stripes.h).
#pragma once
#include <QWidget>
#include <memory>
#include <vector>

#include "app/gui/plots/plot_csv.h"
#include "coupling/runner.h"

class QComboBox;
class QTableWidget;

namespace telltale::gui {

class StripeTableView : public QWidget, public CsvSource {
  Q_OBJECT
 public:
  explicit StripeTableView(QWidget* parent = nullptr);
  void set_snapshot(std::shared_ptr<const coupling::Snapshot> snapshot);
  /// Luff fractions of the stripes (the project's outputs.stripe_heights).
  void set_heights(std::vector<double> heights);
  io::CsvTable csv_table() const override { return table_; }
  QTableWidget* table_widget() const { return view_; }

 private:
  void refresh();

  std::shared_ptr<const coupling::Snapshot> snapshot_;
  std::vector<double> heights_{0.25, 0.5, 0.75};
  io::CsvTable table_;
  QComboBox* sail_ = nullptr;
  QTableWidget* view_ = nullptr;
};

}  // namespace telltale::gui
