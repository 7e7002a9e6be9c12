// SPDX-License-Identifier: GPL-3.0-or-later
// Closing the window with unsaved edits: the Save / Discard / Cancel question, and no
// crash when the document goes away dirty (it segfaulted in ~Document before).
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QMessageBox>
#include <QTest>
#include <QTimer>
#include <memory>

#include "app/gui/document/document.h"
#include "app/gui/main_window.h"
#include "qt_test_app.h"

namespace telltale::app {
namespace {

// Answers the unsaved-changes question with `button` as soon as it is shown.
void answer_unsaved_question(QMessageBox::StandardButton button, bool* asked) {
  QTimer::singleShot(50, [button, asked] {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(w);
      if (box != nullptr && box->objectName() == QStringLiteral("dialog.unsaved") && box->isVisible()) {
        *asked = true;
        box->button(button)->click();
        return;
      }
    }
    answer_unsaved_question(button, asked);  // not up yet: look again
  });
}

bool make_an_edit(MainWindow& w) {
  return w.document()->edit(QStringLiteral("Sheeting"),
                            [](io::Project& p) { p.analysis.sails[0].plan.sheeting_angle_deg += 1.0; });
}

TEST(Quit, DeletingADirtyWindowDoesNotCrash) {
  test::qt_app();
  auto w = std::make_unique<MainWindow>();
  w->show();
  ASSERT_TRUE(make_an_edit(*w));
  ASSERT_TRUE(w->document()->is_dirty());
  w.reset();  // ~Document deletes a dirty undo stack while the title slot is connected
  SUCCEED();
}

TEST(Quit, CancelKeepsTheWindowAndDiscardCloses) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w));
  ASSERT_TRUE(make_an_edit(w));

  bool asked = false;
  answer_unsaved_question(QMessageBox::Cancel, &asked);
  EXPECT_FALSE(w.close());
  EXPECT_TRUE(asked);
  EXPECT_TRUE(w.isVisible());
  EXPECT_TRUE(w.document()->is_dirty());  // nothing lost

  asked = false;
  answer_unsaved_question(QMessageBox::Discard, &asked);
  EXPECT_TRUE(w.close());
  EXPECT_TRUE(asked);
  EXPECT_FALSE(w.isVisible());
}

TEST(Quit, ACleanDocumentClosesWithoutAsking) {
  test::qt_app();
  MainWindow w;
  w.show();
  ASSERT_FALSE(w.document()->is_dirty());
  EXPECT_TRUE(w.close());
}

}  // namespace
}  // namespace telltale::app
