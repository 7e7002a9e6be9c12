// SPDX-License-Identifier: GPL-3.0-or-later
// The Trim editor's refusals (app/gui/editors/trim_editor.cpp), driven as a user would.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QTest>
#include <QUndoStack>

#include "app/gui/document/document.h"
#include "app/gui/editors/property_fields.h"
#include "app/gui/editors/trim_editor.h"
#include "document_test_support.h"

namespace telltale::gui {
namespace {

using test::qt_app;
using test::type_into;

// Requirement: a camber scale that takes a station's camber over the camber lines' 30 % limit
// (geometry::kMaxCamberRatio) is refused in the Trim editor, worded as the other refusals:
// the field's label, value and path, the limit, and the station that sets it in its shown
// unit (%). The new project's stations are all at 12.5 %, so the scale may reach
// 0.3 / 0.125 = 2.4 (exact in binary) and no further.
TEST(TrimEditorTest, ACamberScaleOverTheCamberLimitIsRefused) {
  qt_app();
  Document doc;
  for (const auto& st : doc.project().analysis.sails[0].plan.stations)
    ASSERT_DOUBLE_EQ(st.camber_ratio, 0.125);
  TrimEditor trim(&doc);
  trim.show();
  QDoubleSpinBox* camber = trim.value_box(QStringLiteral("camber"));
  ASSERT_NE(camber, nullptr);
  type_into(camber, QStringLiteral("2.5"));
  EXPECT_EQ(
      trim.message(),
      QStringLiteral("Refused: Camber scale = 2.5 (trim.sails[0].camber_scale): violated constraint: "
                     "Camber scale <= 2.4 (Station 1 camber = 12.5 %; scaled it is 31.25 % of the chord, "
                     "over the 30 % camber limit)"))
      << trim.message().toStdString();
  EXPECT_DOUBLE_EQ(trim_of(doc.project(), 0).camber_scale, 1.0);  // refused: unchanged
  EXPECT_DOUBLE_EQ(camber->value(), 1.0);                         // and shown as it is
  EXPECT_EQ(doc.undo_stack()->count(), 0);

  type_into(camber, QStringLiteral("2.4"));  // at the limit: taken
  EXPECT_TRUE(trim.message().isEmpty()) << trim.message().toStdString();
  EXPECT_DOUBLE_EQ(trim_of(doc.project(), 0).camber_scale, 2.4);
  EXPECT_EQ(doc.undo_stack()->count(), 1);
}

}  // namespace
}  // namespace telltale::gui
