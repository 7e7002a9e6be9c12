// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/run/run_guard.h"

#include <QMessageBox>
#include <QWidget>
#include <cstdlib>
#include <string>

#include "core/validation.h"
#include "coupling/memory.h"

namespace telltale::app {

QString memory_refusal(const coupling::Case& c) {
  double budget_B = 0.0;  // the machine's MemAvailable
  if (const char* v = std::getenv(kMemoryBudgetVariable)) {
    char* end = nullptr;
    const double gb = std::strtod(v, &end);
    if (end != v && gb > 0.0) budget_B = gb * 1e9;
  }
  try {
    coupling::check_memory(c, budget_B, kMemoryBudgetVariable);
  } catch (const ValidationError& e) {
    QString text;
    for (const auto& m : e.problems())
      text += (text.isEmpty() ? QString() : QStringLiteral("\n")) + QString::fromStdString(m);
    return text;
  }
  return {};
}

void show_refusal(QWidget* parent, const QString& object_name, const QString& title, const QString& text,
                  const QString& informative) {
  auto* box = new QMessageBox(QMessageBox::Critical, title, text, QMessageBox::Ok, parent);
  box->setObjectName(object_name);
  box->setInformativeText(informative);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace telltale::app
