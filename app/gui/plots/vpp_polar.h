// SPDX-License-Identifier: GPL-3.0-or-later
// A finished VPP output folder (`telltale-cli vpp ... --out DIR`, docs/vpp.md): the polar
// (DIR/polar.csv) as a polar chart, one curve of boat speed against true wind angle per
// true wind speed, the optimum-VMG point of each (DIR/vmg.csv) marked, and beside it the
// sail-force table behind it (DIR/best_trim.csv for Telltale's own sail forces; none for
// the ORC tables). Below the table, when DIR/orc_coefficients.csv exists, each sail's C_l
// on its own area against AWA (one curve per sail and wind speed) with the ORC 2013 main
// and jib C_l curves (vpp/orc_sails.h, the "high" set) beside them: the comparison of
// docs/vpp.md §5.1; below it the same for the parasitic C_d (Telltale's viscous drag,
// zero unless the table's runs had the boundary layer on). Opened from File > Open VPP results… in a window
// of its own. The GUI draws what the VPP wrote and the ORC tables as the solver defines them; it recomputes
// nothing.
#pragma once
#include <QString>
#include <QWidget>
#include <functional>
#include <string>

#include "app/gui/plots/plot_csv.h"

class QChart;
class QPolarChart;
class QTableWidget;
class QLabel;

namespace telltale::gui {

/// One CSV file read back: the header and the rows as text.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// The column named `name`, or -1.
  int column(const std::string& name) const;
};

class VppPolarView : public QWidget, public CsvSource {
  Q_OBJECT
 public:
  explicit VppPolarView(QWidget* parent = nullptr);
  /// Reads DIR/polar.csv (required), vmg.csv and best_trim.csv (optional); false with the
  /// reason in `error` (the view keeps what it showed).
  bool load(const QString& dir, QString* error = nullptr);
  QPolarChart* chart() const { return chart_; }
  QTableWidget* sail_table() const { return table_; }
  /// Telltale's per-sail C_l (orc_coefficients.csv) against the ORC 2013 curves; no
  /// series when the folder has no orc_coefficients.csv.
  QChart* orc_chart() const { return orc_chart_; }
  /// Telltale's per-sail parasitic (viscous) C_d against the ORC 2013 C_d curves; no
  /// series when the folder has no orc_coefficients.csv.
  QChart* orc_cd_chart() const { return orc_cd_chart_; }
  /// The polar's points shown: TWS, TWA, boat speed, and whether it is the VMG point.
  io::CsvTable csv_table() const override;

 private:
  void redraw();
  void redraw_orc();
  /// Each "<sail><suffix>" column of orc_coefficients.csv against AWA (one curve per sail
  /// and AWS), then the ORC 2013 main and jib curves over the same AWAs.
  void redraw_comparison(QChart* chart, const std::string& suffix, const QString& y_title, double y_tick,
                         const std::function<double(double)>& orc_main,
                         const std::function<double(double)>& orc_jib);
  TextTable polar_, vmg_, sails_, orc_;
  QPolarChart* chart_ = nullptr;
  QChart* orc_chart_ = nullptr;
  QChart* orc_cd_chart_ = nullptr;
  QTableWidget* table_ = nullptr;
  QLabel* note_ = nullptr;
};

/// File > Open VPP results…: asks for a VPP output folder and shows it in a window of its own.
void open_vpp_results(QWidget* parent);

}  // namespace telltale::gui
