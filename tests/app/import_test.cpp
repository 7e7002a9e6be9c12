// SPDX-License-Identifier: GPL-3.0-or-later
// File > Import > Sailcut sail (app/gui/main_window_import.cpp): the menu adds the sail of a
// .saildef to the shown project as one undoable edit; "new project" replaces the project;
// a refused file leaves the project as it was and says which field is wrong.
#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "tests/common/qt_scratch.h"
#include "viz/vtk_view_widget.h"

namespace telltale::app {
namespace {

QApplication& app() {
  static int argc = 1;
  static char name[] = "telltale-test";
  static char* argv[] = {name, nullptr};
  static QApplication* a = [] {
    tests::use_scratch_user_folders();
    viz::install_vtk_surface_format();
    QApplication::setAttribute(Qt::AA_DontUseNativeDialogs);  // the test finds and answers them
    return new QApplication(argc, argv);
  }();
  return *a;
}

const QString kMain =
    QString::fromUtf8(TELLTALE_SOURCE_DIR) + QStringLiteral("/tests/io/data/sailcut/default-main.saildef");

TEST(GuiImportSailcut, MenuAddsTheSailAsOneUndoableEdit) {
  app();
  MainWindow w;
  w.show();
  const size_t before = w.document()->project().analysis.sails.size();
  bool file_dialog = false, asked = false;
  QTimer timer;
  timer.setInterval(30);
  QObject::connect(&timer, &QTimer::timeout, [&] {
    for (QWidget* top : QApplication::topLevelWidgets()) {
      if (!top->isVisible()) continue;
      if (auto* files = qobject_cast<QFileDialog*>(top)) {
        file_dialog = true;
        // Typed into the name field, as a user would: here selectFile() with the absolute path
        // left the selection empty (Qt 6.4's widget dialog, the folder already listed), so
        // accept() refused and the dialog stayed open.
        auto* name = files->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
        if (name == nullptr) return;
        name->setText(kMain);
        static_cast<QDialog*>(files)->accept();
        return;
      }
      if (auto* box = qobject_cast<QMessageBox*>(top); box && box->objectName() == "dialog.import_where") {
        asked = true;
        box->findChild<QPushButton*>(QStringLiteral("button.import_add"))->click();
        return;
      }
    }
  });
  timer.start();
  auto* action = w.findChild<QAction*>(QStringLiteral("action.import_sailcut"));
  ASSERT_NE(action, nullptr);
  action->trigger();
  timer.stop();
  EXPECT_TRUE(file_dialog);
  EXPECT_TRUE(asked);
  const auto& sails = w.document()->project().analysis.sails;
  ASSERT_EQ(sails.size(), before + 1);
  EXPECT_EQ(sails.back().plan.name.rfind("main", 0), 0u) << sails.back().plan.name;
  EXPECT_EQ(sails.back().membrane.constraints.fixed_edges.size(), 3u);  // luff, foot, head: a mainsail
  EXPECT_TRUE(w.document()->is_dirty());
  w.document()->undo_stack()->undo();
  EXPECT_EQ(w.document()->project().analysis.sails.size(), before);
  // Importing the same sail again takes the next free name: every name stays unique.
  ASSERT_TRUE(w.import_sailcut(kMain, true));
  ASSERT_TRUE(w.import_sailcut(kMain, true));
  const auto& now = w.document()->project().analysis.sails;
  for (size_t a = 0; a < now.size(); ++a)
    for (size_t b = a + 1; b < now.size(); ++b) EXPECT_NE(now[a].plan.name, now[b].plan.name);
}

TEST(GuiImportSailcut, NewProjectHoldsOnlyTheSail) {
  app();
  MainWindow w;
  w.show();
  QString error;
  ASSERT_TRUE(w.import_sailcut(kMain, false, &error)) << error.toStdString();
  const auto& p = w.document()->project();
  ASSERT_EQ(p.analysis.sails.size(), 1u);
  EXPECT_EQ(p.analysis.sails[0].plan.name, "main");
  EXPECT_TRUE(w.document()->file_path().isEmpty());  // untitled: Save asks where
}

TEST(GuiImportSailcut, RefusedFileNamesTheField) {
  app();
  MainWindow w;
  w.show();
  const io::Project before = w.document()->project();
  const QString bad = tests::scratch_qdir("import-bad").filePath(QStringLiteral("bad.saildef"));
  QFile in(kMain), out(bad);
  ASSERT_TRUE(in.open(QIODevice::ReadOnly));
  QByteArray text = in.readAll();
  text.replace("value=\"0.1\" name=\"depth\"", "value=\"0.9\" name=\"depth\"");
  ASSERT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(text);
  out.close();
  QString error;
  EXPECT_FALSE(w.import_sailcut(bad, true, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("mould.profile[2].depth = 0.9"))) << error.toStdString();
  EXPECT_EQ(w.document()->project().analysis.sails.size(), before.analysis.sails.size());
}

}  // namespace
}  // namespace telltale::app
