// SPDX-License-Identifier: GPL-3.0-or-later
// The document model: open, undoable edits with merging, dirty state across
// saves, refusal of out-of-range values with the limit, corrupt files, autosave and
// the recovery prompt after a crash.
#include <gtest/gtest.h>

#include <QDateTime>
#include <QFile>
#include <QSignalSpy>
#include <QUndoStack>

#include "app/gui/document/autosave.h"
#include "app/gui/document/document.h"
#include "document_test_support.h"
#include "tests/common/qt_scratch.h"

namespace telltale::gui {
namespace {

using test::qt_app;

double sheeting(const Document& d) {
  return d.project().analysis.sails[0].plan.sheeting_angle_deg;
}

bool set_sheeting(Document& d, double deg, const QString& key = {}, QString* error = nullptr) {
  return d.edit(
      QStringLiteral("Sheeting"),
      [deg](io::Project& p) { p.analysis.sails[0].plan.sheeting_angle_deg = deg; }, key, error);
}

TEST(DocumentTest, OpensAProjectFileAndListsItInRecentFiles) {
  qt_app();
  const QDir dir = tests::scratch_qdir("files");
  io::Project p = default_project();
  p.analysis.sails[0].plan.foot_chord_m = 6.25;
  const QString path = dir.filePath(QStringLiteral("open.json"));
  io::save_project(path.toStdString(), p);
  Document doc;
  QSignalSpy changed(&doc, &Document::project_changed);
  QString error;
  ASSERT_TRUE(doc.open(path, &error)) << error.toStdString();
  EXPECT_DOUBLE_EQ(doc.project().analysis.sails[0].plan.foot_chord_m,
                   6.25);  // exact: written and read as text
  EXPECT_FALSE(doc.is_dirty());
  EXPECT_EQ(doc.file_path(), QFileInfo(path).absoluteFilePath());
  EXPECT_EQ(changed.count(), 1);
  ASSERT_FALSE(Document::recent_files().isEmpty());
  EXPECT_EQ(Document::recent_files().front(), QFileInfo(path).absoluteFilePath());
}

TEST(DocumentTest, EditUndoRedoAndDirtyStateFollowTheCleanIndex) {
  qt_app();
  Document doc;
  const double before = sheeting(doc);  // 13.5 deg: paper Test 2 (validation A3)
  ASSERT_TRUE(set_sheeting(doc, 16.0));
  EXPECT_DOUBLE_EQ(sheeting(doc), 16.0);
  EXPECT_TRUE(doc.is_dirty());
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(sheeting(doc), before);
  EXPECT_FALSE(doc.is_dirty());
  doc.undo_stack()->redo();
  EXPECT_DOUBLE_EQ(sheeting(doc), 16.0);
  EXPECT_TRUE(doc.is_dirty());
}

TEST(DocumentTest, ASliderDragMergesIntoOneUndoStepUntilEndMerge) {
  qt_app();
  Document doc;
  const double before = sheeting(doc);
  for (double deg : {14.0, 15.0, 16.0, 17.0}) ASSERT_TRUE(set_sheeting(doc, deg, QStringLiteral("sheeting")));
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.end_merge();
  ASSERT_TRUE(set_sheeting(doc, 18.0, QStringLiteral("sheeting")));
  EXPECT_EQ(doc.undo_stack()->count(), 2);
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(sheeting(doc), 17.0);
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(sheeting(doc), before);
}

TEST(DocumentTest, SavingKeepsTheUndoHistory) {
  qt_app();
  const QDir dir = tests::scratch_qdir("files");
  Document doc;
  ASSERT_TRUE(doc.open(test::write_default_project(dir)));
  ASSERT_TRUE(set_sheeting(doc, 20.0));
  QString error;
  ASSERT_TRUE(doc.save(&error)) << error.toStdString();
  EXPECT_FALSE(doc.is_dirty());
  EXPECT_EQ(doc.undo_stack()->count(), 1);
  doc.undo_stack()->undo();  // past the save
  EXPECT_TRUE(doc.is_dirty());
  EXPECT_DOUBLE_EQ(sheeting(doc), 13.5);
  EXPECT_DOUBLE_EQ(
      io::load_project(doc.file_path().toStdString()).project.analysis.sails[0].plan.sheeting_angle_deg,
      20.0);
}

TEST(DocumentTest, AnOutOfRangeValueIsRefusedWithTheLimit) {
  qt_app();
  Document doc;
  QSignalSpy refused(&doc, &Document::edit_refused);
  QString error;
  // geometry/sail_table.cpp: -45 deg <= sheeting_angle_deg <= 60 deg (the one range of the field)
  EXPECT_FALSE(set_sheeting(doc, 120.0, {}, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("sails[0].plan.sheeting_angle_deg"))) << error.toStdString();
  EXPECT_TRUE(error.contains(QStringLiteral("<= 60 deg"))) << error.toStdString();
  EXPECT_EQ(refused.count(), 1);
  EXPECT_DOUBLE_EQ(sheeting(doc), 13.5);
  EXPECT_EQ(doc.undo_stack()->count(), 0);
  EXPECT_FALSE(doc.is_dirty());
}

TEST(DocumentTest, ACorruptFileLeavesTheCurrentDocumentUntouched) {
  qt_app();
  const QDir dir = tests::scratch_qdir("files");
  Document doc;
  ASSERT_TRUE(doc.open(test::write_default_project(dir)));
  ASSERT_TRUE(set_sheeting(doc, 17.0));
  const QString path = doc.file_path();

  const QString truncated = dir.filePath(QStringLiteral("truncated.json"));
  test::write_text(truncated, "{\n  \"format\": \"telltale-project\",\n  \"version\": 2,\n  \"sails\": [\n");
  QString error;
  EXPECT_FALSE(doc.open(truncated, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("truncated.json:5:")))
      << error.toStdString();  // line 5: end of file

  auto json = io::project_to_json(default_project());
  json["sails"][0]["plan"]["foot_chord_m"] = -2.0;
  const QString invalid = dir.filePath(QStringLiteral("invalid.json"));
  test::write_text(invalid, json.dump(2));
  EXPECT_FALSE(doc.open(invalid, &error));
  EXPECT_TRUE(error.contains(QStringLiteral("foot_chord_m"))) << error.toStdString();
  EXPECT_TRUE(error.contains(QStringLiteral("0.01"))) << error.toStdString();  // sail.h lower limit

  EXPECT_EQ(doc.file_path(), path);
  EXPECT_DOUBLE_EQ(sheeting(doc), 17.0);
  EXPECT_TRUE(doc.is_dirty());
  EXPECT_EQ(doc.undo_stack()->count(), 1);
}

/// Leaves an autosave copy behind as a crash would: doc's orderly exit removes it, so it
/// is copied away and put back, and the project file is made older than it.
QString crash_with_unsaved_sheeting(const QDir& dir, double deg) {
  const QString path = test::write_default_project(dir);
  QString copy;
  {
    Document doc;
    EXPECT_TRUE(doc.open(path));
    EXPECT_TRUE(set_sheeting(doc, deg));
    doc.autosaver().save_now();
    EXPECT_TRUE(doc.autosaver().wait(10000));  // only a bound on a hung write
    copy = doc.autosave_path();
    EXPECT_TRUE(QFile::exists(copy));
    EXPECT_TRUE(QFile::copy(copy, copy + QStringLiteral(".kept")));
  }
  EXPECT_FALSE(QFile::exists(copy));  // the orderly exit removed it
  EXPECT_TRUE(QFile::rename(copy + QStringLiteral(".kept"), copy));
  QFile file(path);
  EXPECT_TRUE(file.open(QIODevice::ReadWrite));
  EXPECT_TRUE(
      file.setFileTime(QDateTime::currentDateTime().addSecs(-120), QFileDevice::FileModificationTime));
  return path;
}

TEST(DocumentTest, TheRecoveryPromptRestoresTheAutosaveAsAnUndoableEdit) {
  qt_app();
  const QDir dir = tests::scratch_qdir("files");
  const QString path = crash_with_unsaved_sheeting(dir, 19.0);
  Document doc;
  QStringList asked;
  doc.set_recovery_prompt([&](const QString& file, const QString& copy) {
    asked << file << copy;
    return true;
  });
  ASSERT_TRUE(doc.open(path));
  ASSERT_EQ(asked.size(), 2);
  EXPECT_EQ(asked[0], QFileInfo(path).absoluteFilePath());
  EXPECT_EQ(asked[1], QFileInfo(path).absoluteFilePath() + QStringLiteral(".autosave"));
  EXPECT_DOUBLE_EQ(sheeting(doc), 19.0);
  EXPECT_TRUE(doc.is_dirty());
  doc.undo_stack()->undo();  // back to what is on disk
  EXPECT_DOUBLE_EQ(sheeting(doc), 13.5);
}

TEST(DocumentTest, DecliningRecoveryOpensTheFileAndDropsTheCopy) {
  qt_app();
  const QDir dir = tests::scratch_qdir("files");
  const QString path = crash_with_unsaved_sheeting(dir, 19.0);
  Document doc;
  int asked = 0;
  doc.set_recovery_prompt([&](const QString&, const QString&) { return ++asked, false; });
  ASSERT_TRUE(doc.open(path));
  EXPECT_EQ(asked, 1);
  EXPECT_DOUBLE_EQ(sheeting(doc), 13.5);
  EXPECT_FALSE(doc.is_dirty());
  EXPECT_FALSE(QFile::exists(path + QStringLiteral(".autosave")));
}

TEST(DocumentTest, NoPromptWhenTheFileIsNewerThanTheAutosave) {
  qt_app();
  const QDir dir = tests::scratch_qdir("files");
  const QString path = crash_with_unsaved_sheeting(dir, 19.0);
  QFile copy(path + QStringLiteral(".autosave"));
  ASSERT_TRUE(copy.open(QIODevice::ReadWrite));
  ASSERT_TRUE(
      copy.setFileTime(QDateTime::currentDateTime().addSecs(-600), QFileDevice::FileModificationTime));
  Document doc;
  int asked = 0;
  doc.set_recovery_prompt([&](const QString&, const QString&) { return ++asked, true; });
  ASSERT_TRUE(doc.open(path));
  EXPECT_EQ(asked, 0);
  EXPECT_DOUBLE_EQ(sheeting(doc), 13.5);
}

TEST(DocumentTest, AutosaveOnlyWritesUnsavedChanges) {
  qt_app();
  const QDir dir = tests::scratch_qdir("files");
  Document doc;
  ASSERT_TRUE(doc.open(test::write_default_project(dir)));
  doc.autosaver().save_now();  // clean: nothing to write
  ASSERT_TRUE(doc.autosaver().wait(10000));
  EXPECT_FALSE(QFile::exists(doc.autosave_path()));
  ASSERT_TRUE(set_sheeting(doc, 15.0));
  QSignalSpy written(&doc.autosaver(), &Autosaver::written);
  doc.autosaver().save_now();
  ASSERT_TRUE(doc.autosaver().wait(10000));
  ASSERT_TRUE(written.wait(5000) || written.count() == 1);
  EXPECT_DOUBLE_EQ(
      io::load_project(doc.autosave_path().toStdString()).project.analysis.sails[0].plan.sheeting_angle_deg,
      15.0);
  ASSERT_TRUE(doc.save());
  EXPECT_FALSE(QFile::exists(doc.autosave_path()));  // a save makes the copy obsolete
}

}  // namespace
}  // namespace telltale::gui
