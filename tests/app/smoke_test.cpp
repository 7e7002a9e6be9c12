// SPDX-License-Identifier: GPL-3.0-or-later
// Starts the real `telltale` executable (under Xvfb), waits for its first frame and
// checks that the 3-D view it saved is not blank.
#include <gtest/gtest.h>

#include <QProcess>
#include <QStringList>
#include <filesystem>

#include "tests/common/qt_scratch.h"
#include "viz/image.h"

namespace {

TEST(AppSmoke, FirstFrameIsNotBlank) {
  const std::filesystem::path png = telltale::tests::scratch_dir("files") / "smoke_first_frame.png";
  telltale::tests::use_scratch_user_folders();  // the app's settings and autosave: this test's own
  QProcess app;
  app.setProcessChannelMode(QProcess::ForwardedChannels);
  app.start(QString::fromUtf8(TELLTALE_GUI_BINARY),
            {QStringLiteral("--screenshot"), QString::fromStdString(png.string()),
             QStringLiteral("--quit-after-first-frame")});
  ASSERT_TRUE(app.waitForStarted()) << "could not start " << TELLTALE_GUI_BINARY;
  // -1: no test-side time limit (common.md); the app's own watchdog exits with 2 on a hang.
  ASSERT_TRUE(app.waitForFinished(-1));
  ASSERT_EQ(app.exitStatus(), QProcess::NormalExit);
  ASSERT_EQ(app.exitCode(), 0) << "telltale exit code (2 = no frame within its watchdog)";
  const auto img = telltale::viz::read_png(png.string());
  ASSERT_TRUE(img.has_value()) << "no PNG at " << png;
  EXPECT_GE(img->width, 200);
  EXPECT_GE(img->height, 150);
  // A blank (single-colour, e.g. black) view has a luminance spread of 0; the gradient
  // sky alone gives ~20 and the sail and scalar bar add to it. 10 separates the two.
  const double spread = telltale::viz::luminance_stddev(*img);
  EXPECT_GT(spread, 10.0) << "view looks blank: " << png;
  // The black-widget trap gives an all-black view: require some bright sky pixels.
  std::size_t bright = 0;
  for (std::size_t k = 0; k + 2 < img->rgb.size(); k += 3) bright += (img->rgb[k + 2] > 150) ? 1 : 0;
  EXPECT_GT(bright, img->rgb.size() / 3 / 4) << "fewer than a quarter of the pixels are sky-bright";
  std::cout << "first frame " << img->width << "x" << img->height << ", luminance spread " << spread << "\n";
}

// A project on the command line that cannot be read: the reason on stderr (and a dialog,
// tests/app/project_life_test.cpp), not the built-in project shown in its place silently.
TEST(AppSmoke, AMissingProjectIsReportedOnStderr) {
  telltale::tests::use_scratch_user_folders();
  const std::string missing = (telltale::tests::scratch_dir("files") / "no-such-boat.json").string();
  QProcess app;
  app.start(QString::fromUtf8(TELLTALE_GUI_BINARY),
            {QString::fromStdString(missing), QStringLiteral("--quit-after-first-frame")});
  ASSERT_TRUE(app.waitForStarted());
  ASSERT_TRUE(app.waitForFinished(-1));
  const QByteArray err = app.readAllStandardError();
  EXPECT_TRUE(err.contains(QByteArray("Could not open ") + QByteArray::fromStdString(missing)))
      << err.toStdString();
}

TEST(AppSmoke, VersionOption) {
  telltale::tests::use_scratch_user_folders();
  QProcess app;
  app.start(QString::fromUtf8(TELLTALE_GUI_BINARY), {QStringLiteral("--version")});
  ASSERT_TRUE(app.waitForFinished(-1));
  EXPECT_EQ(app.exitCode(), 0);
  EXPECT_TRUE(app.readAllStandardOutput().contains("Telltale"));
}

}  // namespace
