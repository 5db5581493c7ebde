#include <QGuiApplication>
#include <QImage>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

// Runs bifa-workbench as a user would (offscreen), and checks the window it
// saved: the right size, and the three character panes actually drawn.
TEST(WorkbenchSmoke, OpensThePackInfersAndDraws) {
  const std::string shot = ::testing::TempDir() + "/workbench_smoke.png";
  std::filesystem::remove(shot);
  const std::string cmd = "QT_QPA_PLATFORM=offscreen " + std::string(BIFA_BIN_DIR) +
                          "/bifa-workbench --pack yan --char 永 --screenshot " + shot + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const QImage image(QString::fromStdString(shot));
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.width(), 1600);
  EXPECT_EQ(image.height(), 1000);
  // Ink: a fair share of dark pixels where the copybook, result and
  // trajectory panes sit (the right part of the window).
  long dark = 0, total = 0;
  for (int y = 110; y < 400; ++y)
    for (int x = 680; x < 1570; ++x, ++total) dark += qGray(image.pixel(x, y)) < 80;
  EXPECT_GT(double(dark) / double(total), 0.02);
}
