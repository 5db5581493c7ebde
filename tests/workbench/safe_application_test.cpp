// Issue 18 for the workbench: an exception in an event handler does not end
// the program; the handler is told, and the grid can be autosaved.
#include "autosave.h"
#include "safe_application.h"

#include "bifa/grids/csv.h"

#include <QEvent>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

using namespace bifa;

namespace {

// Throws from its event handler, as a bug in a panel would.
class Thrower : public QObject {
 public:
  int handled = 0;
  bool event(QEvent* e) override {
    if (e->type() == QEvent::User) throw std::runtime_error("boom");
    if (e->type() == QEvent::Type(QEvent::User + 1)) {
      ++handled;
      return true;
    }
    return QObject::event(e);
  }
};

grids::Grid yanGrid() {
  std::ifstream in(std::string(BIFA_SOURCE_DIR) + "/styles/yan/grid.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  return grids::importCsv(ss.str(), "grid.csv", "yan").grid;
}

int g_argc = 1;
char g_name[] = "safe_application_test";
char* g_argv[] = {g_name, nullptr};

}  // namespace

TEST(SafeApplication, AnExceptionInAnEventHandlerIsReportedAndTheLoopGoesOn) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  workbench::SafeApplication app(g_argc, g_argv);
  QStringList seen;
  app.setErrorHandler([&](const QString& what) { seen << what; });
  Thrower t;
  QEvent boom(QEvent::User);
  EXPECT_FALSE(QCoreApplication::sendEvent(&t, &boom));
  ASSERT_EQ(seen.size(), 1);
  EXPECT_EQ(seen[0], "boom");
  // Posted events go through the same loop, and the next event is handled.
  QCoreApplication::postEvent(&t, new QEvent(QEvent::User));
  QCoreApplication::postEvent(&t, new QEvent(QEvent::Type(QEvent::User + 1)));
  QCoreApplication::processEvents();
  EXPECT_EQ(seen.size(), 2);
  EXPECT_EQ(t.handled, 1);
  EXPECT_EQ(app.errorCount(), 2);

  // A handler that itself fails is not re-entered.
  app.setErrorHandler([&](const QString& what) {
    seen << what;
    QEvent again(QEvent::User);
    QCoreApplication::sendEvent(&t, &again);
  });
  QCoreApplication::sendEvent(&t, &boom);
  EXPECT_EQ(seen.size(), 3);
  EXPECT_EQ(app.errorCount(), 4);
}

TEST(Autosave, WritesTheCanonicalCsvAndReplacesTheOldOne) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  grids::Grid grid = yanGrid();
  ASSERT_FALSE(grid.rows.empty());
  const QString sub = dir.filePath("a/b");
  QString error;
  const QString path = workbench::writeAutosave(sub, grid, &error);
  ASSERT_FALSE(path.isEmpty()) << error.toStdString();
  EXPECT_EQ(path, workbench::autosavePath(sub, grid));
  EXPECT_TRUE(path.endsWith("/yan.autosave.csv"));
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll().toStdString(), grids::exportCsv(grid));
  f.close();
  // An edit, autosaved again: the file holds the new grid.
  grid.rows.pop_back();
  ASSERT_FALSE(workbench::writeAutosave(sub, grid).isEmpty());
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll().toStdString(), grids::exportCsv(grid));
  f.close();
  // A name that is not a file name.
  grid.name = "../x y";
  EXPECT_TRUE(workbench::autosavePath(sub, grid).endsWith("/___x_y.autosave.csv"));
  // A folder that cannot be made: an error, nothing written.
  const QString blocked = dir.filePath("file");
  { QFile block(blocked); ASSERT_TRUE(block.open(QIODevice::WriteOnly)); }
  EXPECT_TRUE(workbench::writeAutosave(blocked + "/sub", grid, &error).isEmpty());
  EXPECT_FALSE(error.isEmpty());
}
