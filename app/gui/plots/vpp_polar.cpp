// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/vpp_polar.h"

#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QMessageBox>
#include <QPen>
#include <QPolarChart>
#include <QScatterSeries>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

#include "io/atomic_file.h"
#include "vpp/orc_sails.h"

namespace telltale::gui {
namespace {

namespace fs = std::filesystem;

TextTable read_text_table(const fs::path& path) {
  std::istringstream in(io::read_file(path));
  TextTable t;
  auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::stringstream ls(l);
    for (std::string x; std::getline(ls, x, ',');) c.push_back(x);
    if (!l.empty() && l.back() == ',') c.emplace_back();
    return c;
  };
  std::string line;
  if (std::getline(in, line)) t.header = cells(line);
  while (std::getline(in, line))
    if (!line.empty()) t.rows.push_back(cells(line));
  return t;
}

// A cell as a number; NaN when empty or not one (a point not found).
double number(const TextTable& t, size_t row, int col) {
  if (col < 0 || static_cast<size_t>(col) >= t.rows[row].size()) return std::nan("");
  try {
    size_t used = 0;
    const std::string& s = t.rows[row][static_cast<size_t>(col)];
    const double x = std::stod(s, &used);
    return used == s.size() ? x : std::nan("");
  } catch (const std::exception&) {
    return std::nan("");
  }
}

}  // namespace

int TextTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

VppPolarView::VppPolarView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plot.vpp_polar"));
  chart_ = new QPolarChart;
  chart_->setAnimationOptions(QChart::NoAnimation);
  chart_->setTitle(tr("Boat speed [kn] against true wind angle [deg]"));
  chart_->legend()->setAlignment(Qt::AlignRight);  // one entry a line: 8 wind speeds and the VMG
  auto* view = new QChartView(chart_);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumSize(420, 420);
  table_ = new QTableWidget;
  table_->setObjectName(QStringLiteral("vpp.sail_table"));
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  note_ = new QLabel;
  note_->setWordWrap(true);
  auto* right = new QWidget;
  auto* rl = new QVBoxLayout(right);
  rl->setContentsMargins(0, 0, 0, 0);
  rl->addWidget(new QLabel(tr("Sail-force table (best_trim.csv)")));
  rl->addWidget(table_, 1);
  orc_chart_ = new QChart;
  orc_chart_->setAnimationOptions(QChart::NoAnimation);
  orc_chart_->setTitle(tr("Sail C_l: Telltale against ORC 2013"));
  orc_chart_->legend()->setAlignment(Qt::AlignRight);
  auto* orc_view = new QChartView(orc_chart_);
  orc_view->setObjectName(QStringLiteral("vpp.orc_chart"));
  orc_view->setRenderHint(QPainter::Antialiasing);
  orc_view->setMinimumHeight(260);
  rl->addWidget(orc_view, 1);
  orc_cd_chart_ = new QChart;
  orc_cd_chart_->setAnimationOptions(QChart::NoAnimation);
  orc_cd_chart_->setTitle(tr("Sail parasitic C_d: Telltale (viscous) against ORC 2013"));
  orc_cd_chart_->legend()->setAlignment(Qt::AlignRight);
  auto* orc_cd_view = new QChartView(orc_cd_chart_);
  orc_cd_view->setObjectName(QStringLiteral("vpp.orc_cd_chart"));
  orc_cd_view->setRenderHint(QPainter::Antialiasing);
  orc_cd_view->setMinimumHeight(260);
  rl->addWidget(orc_cd_view, 1);
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(view);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setSizes({660, 440});  // the chart first: the table's width hint would take most
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split, 1);
  layout->addWidget(note_);
}

bool VppPolarView::load(const QString& dir, QString* error) {
  const fs::path d = dir.toStdString();
  try {
    TextTable polar = read_text_table(d / "polar.csv");
    for (const char* c : {"tws_kn", "twa_deg", "boat_speed_kn"})
      if (polar.column(c) < 0)
        throw io::IoError((d / "polar.csv").string() + ": no column '" + c +
                          "', violated constraint: a polar.csv");
    polar_ = std::move(polar);
    vmg_ = fs::exists(d / "vmg.csv") ? read_text_table(d / "vmg.csv") : TextTable{};
    sails_ = fs::exists(d / "best_trim.csv") ? read_text_table(d / "best_trim.csv") : TextTable{};
    orc_ = fs::exists(d / "orc_coefficients.csv") ? read_text_table(d / "orc_coefficients.csv") : TextTable{};
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  redraw();
  return true;
}

void VppPolarView::redraw() {
  chart_->removeAllSeries();
  for (QAbstractAxis* ax : chart_->axes()) chart_->removeAxis(ax);
  // Angular axis: the true wind angle over the whole circle, 0 deg (head to wind) at the
  // top, clockwise, as polar diagrams are drawn; the curves lie in the close-hauled to
  // 90 deg sector.
  auto* angle = new QValueAxis;
  angle->setRange(0, 360);
  angle->setTickCount(13);  // every 30 deg
  angle->setLabelFormat("%.0f");
  auto* speed = new QValueAxis;
  speed->setLabelFormat("%.0f");
  chart_->addAxis(angle, QPolarChart::PolarOrientationAngular);
  chart_->addAxis(speed, QPolarChart::PolarOrientationRadial);
  const int c_tws = polar_.column("tws_kn"), c_twa = polar_.column("twa_deg"),
            c_v = polar_.column("boat_speed_kn");
  std::map<double, QLineSeries*> curves;
  double v_max = 0.0;
  size_t missing = 0;
  for (size_t r = 0; r < polar_.rows.size(); ++r) {
    const double tws = number(polar_, r, c_tws), twa = number(polar_, r, c_twa), v = number(polar_, r, c_v);
    if (!std::isfinite(tws) || !std::isfinite(twa) || !std::isfinite(v)) {
      ++missing;  // not found: polar.csv says why
      continue;
    }
    auto& s = curves[tws];
    if (!s) {
      s = new QLineSeries;
      s->setName(tr("%1 kn").arg(tws));
    }
    s->append(twa, v);
    v_max = std::max(v_max, v);
  }
  int k = 0;
  for (auto& [tws, s] : curves) {
    // One hue per wind speed, light to dark blue-to-red: the default theme's five colours
    // would repeat within the 8 wind speeds.
    const int n = static_cast<int>(curves.size());
    s->setPen(QPen(QColor::fromHsv(240 - 240 * k++ / std::max(1, n - 1), 200, 210), 2));
    chart_->addSeries(s);
    s->attachAxis(angle);
    s->attachAxis(speed);
  }
  auto* vmg = new QScatterSeries;
  vmg->setName(tr("optimum VMG"));
  vmg->setMarkerSize(10);
  vmg->setColor(Qt::black);
  vmg->setBorderColor(Qt::white);
  const int m_twa = vmg_.column("twa_deg"), m_v = vmg_.column("boat_speed_kn");
  for (size_t r = 0; r < vmg_.rows.size(); ++r) {
    const double twa = number(vmg_, r, m_twa), v = number(vmg_, r, m_v);
    if (std::isfinite(twa) && std::isfinite(v)) vmg->append(twa, v);
  }
  chart_->addSeries(vmg);
  vmg->attachAxis(angle);
  vmg->attachAxis(speed);
  // Rings every 2 kn (every 1 kn below 4 kn).
  const double ring = v_max < 4.0 ? 1.0 : 2.0;
  const double top = std::max(1.0, ring * std::ceil(v_max / ring));
  speed->setRange(0, top);
  speed->setTickCount(static_cast<int>(std::lround(top / ring)) + 1);

  table_->clear();
  table_->setColumnCount(static_cast<int>(sails_.header.size()));
  table_->setRowCount(static_cast<int>(sails_.rows.size()));
  QStringList head;
  for (const auto& h : sails_.header) head << QString::fromStdString(h);
  table_->setHorizontalHeaderLabels(head);
  for (size_t r = 0; r < sails_.rows.size(); ++r)
    for (size_t c = 0; c < sails_.rows[r].size() && c < sails_.header.size(); ++c) {
      // Numbers shortened for reading; the file keeps the written digits.
      const double x = number(sails_, r, static_cast<int>(c));
      const QString text =
          std::isfinite(x) ? QString::number(x, 'g', 4) : QString::fromStdString(sails_.rows[r][c]);
      table_->setItem(static_cast<int>(r), static_cast<int>(c), new QTableWidgetItem(text));
    }
  table_->resizeColumnsToContents();
  redraw_orc();
  note_->setText(
      tr("%1 wind speeds, %2 points not found (see polar.csv's reason). %3")
          .arg(curves.size())
          .arg(missing)
          .arg(sails_.rows.empty()
                   ? tr("Sail forces: the ORC 2013 tables (no best_trim.csv in this folder).")
                   : tr("Sail forces: Telltale's best-trim table, %1 rows.").arg(sails_.rows.size())));
}

void VppPolarView::redraw_orc() {
  // The ORC 2013 "high" curves (docs/vpp.md §1).
  vpp::Rig rig;
  rig.high_curves = true;
  const vpp::OrcSailModel orc(rig);
  redraw_comparison(
      orc_chart_, "_cl", "C_l", 0.5, [&](double a) { return orc.main_cl(a); },
      [&](double a) { return orc.jib_cl(a); });
  redraw_comparison(
      orc_cd_chart_, "_cd_parasitic", "parasitic C_d", 0.05, [&](double a) { return orc.main_cd(a); },
      [&](double a) { return orc.jib_cd(a); });
}

void VppPolarView::redraw_comparison(QChart* chart, const std::string& suffix, const QString& y_title,
                                     double y_tick, const std::function<double(double)>& orc_main,
                                     const std::function<double(double)>& orc_jib) {
  chart->removeAllSeries();
  for (QAbstractAxis* ax : chart->axes()) chart->removeAxis(ax);
  const int c_aws = orc_.column("aws_mps"), c_awa = orc_.column("awa_deg");
  if (orc_.rows.empty() || c_aws < 0 || c_awa < 0) return;
  auto* x = new QValueAxis;
  x->setTitleText(tr("AWA [deg]"));
  x->setLabelFormat("%.0f");
  auto* y = new QValueAxis;
  y->setTitleText(y_title);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  double awa_lo = 90.0, awa_hi = 0.0, y_hi = 0.0;
  // Telltale: one curve per sail (each "<sail><suffix>" column; the "orc_..." columns are
  // the ORC's own, drawn below from the model) and apparent wind speed.
  int hue = 0;
  for (size_t c = 0; c < orc_.header.size(); ++c) {
    const std::string& h = orc_.header[c];
    if (h.size() <= suffix.size() || h.compare(h.size() - suffix.size(), suffix.size(), suffix) != 0 ||
        h.rfind("orc_", 0) == 0)
      continue;
    const std::string sail = h.substr(0, h.size() - suffix.size());
    std::map<double, QLineSeries*> by_aws;
    for (size_t r = 0; r < orc_.rows.size(); ++r) {
      const double aws = number(orc_, r, c_aws), awa = number(orc_, r, c_awa),
                   v = number(orc_, r, static_cast<int>(c));
      if (!std::isfinite(aws) || !std::isfinite(awa) || !std::isfinite(v)) continue;
      auto& s = by_aws[aws];
      if (!s) {
        s = new QLineSeries;
        s->setName(tr("%1, AWS %2 m/s").arg(QString::fromStdString(sail)).arg(aws));
        s->setPointsVisible(true);
        s->setPen(QPen(QColor::fromHsv((hue * 67) % 360, 220, 200), 2));
        ++hue;
      }
      s->append(awa, v);
      awa_lo = std::min(awa_lo, awa);
      awa_hi = std::max(awa_hi, awa);
      y_hi = std::max(y_hi, v);
    }
    for (auto& [aws, s] : by_aws) {
      chart->addSeries(s);
      s->attachAxis(x);
      s->attachAxis(y);
    }
  }
  // The ORC 2013 curves over the table's AWA range, 1 deg apart.
  for (const bool main : {true, false}) {
    auto* s = new QLineSeries;
    s->setName(main ? tr("ORC 2013 main") : tr("ORC 2013 jib"));
    QPen pen(Qt::black, 1.5, main ? Qt::DashLine : Qt::DotLine);
    s->setPen(pen);
    for (double a = std::floor(awa_lo); a <= std::ceil(awa_hi) + 1e-9; a += 1.0) {
      const double v = main ? orc_main(a) : orc_jib(a);
      s->append(a, v);
      y_hi = std::max(y_hi, v);
    }
    chart->addSeries(s);
    s->attachAxis(x);
    s->attachAxis(y);
  }
  x->setRange(std::floor(awa_lo), std::max(std::ceil(awa_hi), std::floor(awa_lo) + 1.0));
  x->setTickType(QValueAxis::TicksDynamic);  // every 5 deg of AWA
  x->setTickAnchor(0.0);
  x->setTickInterval(5.0);
  y->setRange(0.0, std::max(y_tick, std::ceil(y_hi * 1.05 / y_tick) * y_tick));  // headroom above the highest
  y->setTickType(QValueAxis::TicksDynamic);
  y->setTickAnchor(0.0);
  y->setTickInterval(y_tick);
}

io::CsvTable VppPolarView::csv_table() const {
  io::CsvTable t;
  t.header = {"series", "twa_deg", "boat_speed_kn"};
  for (QAbstractSeries* s : chart_->series())
    if (auto* xy = qobject_cast<QXYSeries*>(s))
      for (const QPointF& p : xy->points()) t.rows.push_back({xy->name().toStdString(), p.x(), p.y()});
  return t;
}

void open_vpp_results(QWidget* parent) {
  const QString dir =
      QFileDialog::getExistingDirectory(parent, QObject::tr("Open VPP results (the --out folder)"));
  if (dir.isEmpty()) return;
  auto* view = new VppPolarView;
  QString error;
  if (!view->load(dir, &error)) {
    delete view;
    QMessageBox::warning(parent, QObject::tr("Open VPP results"), error);
    return;
  }
  auto* window = new QWidget(parent, Qt::Window);
  window->setAttribute(Qt::WA_DeleteOnClose);
  window->setWindowTitle(QObject::tr("VPP: %1").arg(dir));
  auto* layout = new QVBoxLayout(window);
  layout->addWidget(view);
  window->resize(1100, 800);
  window->show();
}

}  // namespace telltale::gui
