// The workbench window in-process, offscreen (issue 14, "Tests and proof"):
// each test drives the window as a user does — an edit, an undo and a redo,
// row commands, a validation jump, a fix proposal, the log filter, a project
// saved and opened — and asserts on what the window shows: the model's
// cells, the selected rows, the findings and the result pane's pixels.
#include "character_panel.h"
#include "charts_panel.h"
#include "validation_panel.h"
#include "gallery_panel.h"
#include "grid_table_model.h"
#include "profile_panel.h"
#include "tracing_panel.h"
#include "log_panel.h"
#include "main_window.h"
#include "ask_panel.h"
#include "label_bar.h"

#include "bifa/brush/image_io.h"
#include "bifa/grids/csv.h"
#include "bifa/inference/style_pack.h"
#include "bifa/project/grid_rows.h"
#include "bifa/project/project.h"
#include "test_files.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QItemSelectionModel>
#include <QListWidget>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableView>
#include <QPointingDevice>
#include <QTabletEvent>
#include <QTest>
#include <QToolButton>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace bifa;
using workbench::MainWindow;

namespace {

workbench::WorkbenchPaths paths() {
  return {BIFA_DATA_DIR, std::string(BIFA_SOURCE_DIR) + "/styles",
          std::string(BIFA_SOURCE_DIR) + "/engine/models/phase1_mlp.txt"};
}

int columnOf(const workbench::GridTableModel& model, const QString& name) {
  for (int c = 0; c < model.columnCount(); ++c)
    if (model.headerData(c, Qt::Horizontal).toString() == name) return c;
  return -1;
}

QString cell(const MainWindow& w, const std::string& row, const QString& column) {
  const workbench::GridTableModel& m = *w.model();
  return m.data(m.index(m.rowOf(row), columnOf(m, column))).toString();
}

std::size_t gapCount(const MainWindow& w) {
  std::size_t n = 0;
  for (int i = 0; i < w.findings()->count(); ++i) n += w.findings()->item(i)->text().contains("[validation.gap]");
  return n;
}

}  // namespace

class WindowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QStandardPaths::setTestModeEnabled(true);  // settings and autosaves in a test folder
    QCoreApplication::setOrganizationName("bifa-test");
    s_app = new QApplication(s_argc, s_argv);
  }
  static void TearDownTestSuite() { delete s_app; }
  void SetUp() override {
    window = std::make_unique<MainWindow>(paths());
    window->resize(1600, 1000);
    window->show();
    QString error;
    ASSERT_TRUE(window->openPack("yan", &error)) << error.toStdString();
    window->showCharacter(QStringLiteral("永"));
    ASSERT_TRUE(window->settle());
  }
  std::unique_ptr<MainWindow> window;
  static inline int s_argc = 1;
  static inline char s_name[] = "window_test";
  static inline char* s_argv[] = {s_name, nullptr};
  static inline QApplication* s_app = nullptr;
};

// 永's first stroke (a dot, E1) takes E1c by r74. Restyling r74 changes the
// result pane; undo brings back the very pixels, redo the edited ones.
TEST_F(WindowTest, AnEditRedrawsTheResultAndUndoRedoReplayIt) {
  QAbstractItemModelTester tester(window->model(), QAbstractItemModelTester::FailureReportingMode::Fatal);
  const geometry::GreyImage before = window->resultImage();
  ASSERT_EQ(before.width, 400);
  ASSERT_EQ(cell(*window, "r74", "STYLE"), "E1c");
  ASSERT_TRUE(window->setCell("r74", "STYLE", "E1a"));
  ASSERT_TRUE(window->settle());
  const geometry::GreyImage edited = window->resultImage();
  EXPECT_EQ(cell(*window, "r74", "STYLE"), "E1a");
  EXPECT_NE(edited.pixels, before.pixels);
  window->undoStack()->undo();
  ASSERT_TRUE(window->settle());
  EXPECT_EQ(cell(*window, "r74", "STYLE"), "E1c");
  EXPECT_EQ(window->resultImage().pixels, before.pixels);
  window->undoStack()->redo();
  ASSERT_TRUE(window->settle());
  EXPECT_EQ(cell(*window, "r74", "STYLE"), "E1a");
  EXPECT_EQ(window->resultImage().pixels, edited.pixels);
}

// Typing in one cell is one step of undo; another cell starts a new one.
TEST_F(WindowTest, TypingInOneCellMergesIntoOneUndoStep) {
  ASSERT_TRUE(window->setCell("r2", "STRKN", "<5"));
  ASSERT_TRUE(window->setCell("r2", "STRKN", "<6"));
  ASSERT_TRUE(window->setCell("r3", "HEADX", ">=10"));
  EXPECT_EQ(window->undoStack()->count(), 2);
  window->undoStack()->undo();
  window->undoStack()->undo();
  EXPECT_EQ(cell(*window, "r2", "STRKN"), "<4");
  EXPECT_EQ(cell(*window, "r3", "HEADX"), "");
  // A row's comment is a cell like the others: undoable, and no rule changes.
  ASSERT_TRUE(window->setCell("r2", "COMMENT", "short bars"));
  EXPECT_EQ(window->model()->grid().rows[1].comment, "short bars");
  window->undoStack()->undo();
  EXPECT_EQ(window->model()->grid().rows[1].comment, "");
  EXPECT_FALSE(window->setCell("r999", "STRKN", "<5"));
  EXPECT_FALSE(window->setCell("r2", "NOSUCH", "<5"));
}

TEST_F(WindowTest, RowCommandsUndoToTheGridAsItWas) {
  workbench::GridTableModel& model = *window->model();
  QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
  const grids::Grid original = model.grid();
  ASSERT_TRUE(model.duplicateRow(1));
  EXPECT_EQ(model.rowCount(), int(original.rows.size()) + 1);
  EXPECT_EQ(model.grid().rows[2].cells, original.rows[1].cells);  // the copy follows its row
  EXPECT_NE(model.grid().rows[2].id, original.rows[1].id);        // with an id of its own
  ASSERT_TRUE(model.moveRow(0, 3));
  EXPECT_EQ(model.grid().rows[3].id, original.rows[0].id);
  ASSERT_TRUE(model.removeRows(5, 2));
  ASSERT_TRUE(model.insertRows(0, 1));
  EXPECT_FALSE(model.moveRow(0, model.rowCount()));
  EXPECT_EQ(window->undoStack()->count(), 4);
  while (window->undoStack()->canUndo()) window->undoStack()->undo();
  EXPECT_EQ(model.grid(), original);
  while (window->undoStack()->canRedo()) window->undoStack()->redo();
  EXPECT_EQ(model.rowCount(), int(original.rows.size()));  // +1 +1 -2
  EXPECT_EQ(model.grid().rows[4].id, original.rows[0].id);
}

// Selecting a finding selects the rows it names in the grid table.
TEST_F(WindowTest, SelectingAFindingSelectsItsRows) {
  ASSERT_TRUE(window->setCell("r2", "STRKN", "<5"));  // r2 <5, r3 >=4 <15: they overlap at STRKN 4
  ASSERT_TRUE(window->settle());
  QListWidget* findings = window->findings();
  int withRows = -1;
  for (int i = 0; i < findings->count() && withRows < 0; ++i)
    if (findings->item(i)->data(Qt::UserRole).toStringList().size() >= 2) withRows = i;
  ASSERT_GE(withRows, 0);
  findings->setCurrentRow(withRows);
  const QStringList ids = findings->item(withRows)->data(Qt::UserRole).toStringList();
  QStringList selected;
  for (const QModelIndex& row : window->table()->selectionModel()->selectedRows())
    selected << QString::fromStdString(window->model()->grid().rows[std::size_t(row.row())].id);
  selected.sort();
  // The row context menu's "show its overlaps" finds the same finding by row.
  window->findings()->setCurrentRow(-1);
  ASSERT_TRUE(window->validation()->selectFindingOf(ids.front()));
  EXPECT_GE(window->validation()->currentFinding(), 0);
  EXPECT_FALSE(window->validation()->selectFindingOf("r999"));
  QStringList expected = ids;
  expected.sort();
  EXPECT_EQ(selected, expected);
}

// A gap made by an edit, fixed by one proposal applied as one command.
TEST_F(WindowTest, AFixProposalIsOneUndoableCommand) {
  const std::size_t gapsBefore = gapCount(*window);
  ASSERT_TRUE(window->setCell("r2", "STRKN", "<3"));
  ASSERT_TRUE(window->settle());
  ASSERT_GT(gapCount(*window), gapsBefore);
  const grids::Grid gapped = window->model()->grid();
  const int commands = window->undoStack()->count();
  QListWidget* findings = window->findings();
  for (int i = 0; i < findings->count(); ++i)
    if (findings->item(i)->text().contains("[validation.gap]") && findings->item(i)->text().contains("A1 ")) {
      findings->setCurrentRow(i);
      break;
    }
  ASSERT_GE(findings->currentRow(), 0);
  auto* fix = window->findChild<QPushButton*>(QStringLiteral("fix-selected"));
  ASSERT_NE(fix, nullptr);
  fix->click();
  ASSERT_TRUE(window->settle());
  EXPECT_EQ(window->undoStack()->count(), commands + 1);
  EXPECT_EQ(gapCount(*window), gapsBefore);
  window->undoStack()->undo();
  ASSERT_TRUE(window->settle());
  EXPECT_EQ(window->model()->grid(), gapped);
}

TEST_F(WindowTest, TheLogFiltersBySeverity) {
  workbench::LogPanel& log = *window->log();
  const int before = log.entryCount();
  log.add({{Severity::Info, "test.info", "an info", {}},
           {Severity::Warning, "test.warning", "a warning", {}},
           {Severity::Error, "test.error", "an error", {}}},
          "test");
  EXPECT_EQ(log.entryCount(), before + 3);
  log.setMinimumSeverity(Severity::Error);
  const int errors = log.visibleCount();
  EXPECT_GE(errors, 1);
  EXPECT_LT(errors, log.entryCount());
  log.setMinimumSeverity(Severity::Warning);
  EXPECT_GE(log.visibleCount(), errors + 1);  // the warning, and any earlier ones
  EXPECT_LT(log.visibleCount(), log.entryCount());  // not the info
  log.setMinimumSeverity(Severity::Info);
  EXPECT_EQ(log.visibleCount(), log.entryCount());
}

// Saved as a project, every edit after that is in the file at once; a new
// window opening the file shows it.
TEST_F(WindowTest, AProjectKeepsEveryCommittedEdit) {
  const std::string path = ::testing::TempDir() + "/window_test.bifa";
  std::filesystem::remove(path);
  QString error;
  ASSERT_TRUE(window->saveProjectAs(QString::fromStdString(path), &error)) << error.toStdString();
  ASSERT_TRUE(window->setCell("r74", "STYLE", "E1a"));
  ASSERT_TRUE(window->setCell("r3", "HEADX", ">=10"));
  window->undoStack()->undo();  // an undo is committed too
  brush::ProfileSet profiles = window->profiles();
  profiles.profiles.at("B1g").ranges[0].major = 20;
  window->editProfiles(profiles, "B1g wider");
  MainWindow other(paths());
  ASSERT_TRUE(other.openProject(QString::fromStdString(path), &error)) << error.toStdString();
  EXPECT_EQ(cell(other, "r74", "STYLE"), "E1a");
  EXPECT_EQ(cell(other, "r3", "HEADX"), "");
  EXPECT_EQ(other.model()->grid(), window->model()->grid());
  EXPECT_EQ(other.profiles().find("B1g")->ranges[0].major, 20);  // the profiles, too
  // Starting from another pack leaves the project as it was.
  const grids::Grid saved = other.model()->grid();
  ASSERT_TRUE(window->openPack("liu", &error)) << error.toStdString();
  ASSERT_NE(window->model()->grid(), saved);
  ASSERT_TRUE(window->setCell("r1", "STYLE", "A1b"));
  MainWindow third(paths());
  ASSERT_TRUE(third.openProject(QString::fromStdString(path), &error)) << error.toStdString();
  EXPECT_EQ(third.model()->grid(), saved);
}

// A file that is not a project, or one from a newer Bifa, is refused with
// a message naming it, and is left byte for byte as it was.
TEST_F(WindowTest, AnUnreadableOrNewerProjectIsRefusedAndNotWritten) {
  const std::string junk = ::testing::TempDir() + "/junk.bifa";
  std::ofstream(junk) << "not a project at all\n";
  const std::string newer = ::testing::TempDir() + "/newer.bifa";
  std::filesystem::remove(newer);
  {
    Diagnostics d;
    std::optional<project::Project> p = project::Project::open(newer, d);
    ASSERT_TRUE(p);
  }
  ASSERT_EQ(std::system(("sqlite3 " + newer + " 'PRAGMA user_version = 99'").c_str()), 0);
  for (const std::string& path : {junk, newer}) {
    const std::string bytes = test::readBytes(path);
    QString error;
    EXPECT_FALSE(window->openProject(QString::fromStdString(path), &error));
    EXPECT_TRUE(error.contains(QString::fromStdString(path))) << error.toStdString();
    EXPECT_EQ(test::readBytes(path), bytes);
  }
  EXPECT_EQ(window->projectPath(), QString());  // still the pack it had
  EXPECT_EQ(cell(*window, "r74", "STYLE"), "E1c");
}

// Selecting a row with the gallery on screen shows its first page; choosing
// a tile shows that character in the result pane.
TEST_F(WindowTest, TheGalleryFollowsTheSelectedRow) {
  ASSERT_TRUE(window->showPanel("gallery"));
  QCoreApplication::processEvents();
  ASSERT_TRUE(window->selectRow("r74"));
  ASSERT_TRUE(window->settle());
  workbench::GalleryPanel& gallery = *window->gallery();
  EXPECT_EQ(gallery.tileCount(), 12);
  EXPECT_TRUE(gallery.headline().startsWith(QString::fromUtf8("r74 → E1c fires on "))) << gallery.headline().toStdString();
  QListWidgetItem* tile = gallery.tiles()->item(3);
  ASSERT_NE(tile, nullptr);
  const QString text = tile->data(Qt::UserRole).toString();
  ASSERT_FALSE(text.isEmpty());
  emit const_cast<QListWidget*>(gallery.tiles())->itemActivated(tile);
  ASSERT_TRUE(window->settle());
  EXPECT_EQ(window->shownCharacter(), text);
  ASSERT_TRUE(window->selectRow("r2"));
  ASSERT_TRUE(window->showPanel("gallery"));
  ASSERT_TRUE(window->settle());
  EXPECT_TRUE(gallery.headline().startsWith(QStringLiteral("r2 "))) << gallery.headline().toStdString();
}

// Clicking a segment's line under the result selects the rule that styled it.
TEST_F(WindowTest, ClickingASegmentSelectsItsRule) {
  ASSERT_TRUE(window->showPanel("result"));
  QCoreApplication::processEvents();
  auto* panel = window->findChild<workbench::CharacterPanel*>();
  ASSERT_NE(panel, nullptr);
  auto* segments = panel->findChild<QListWidget*>();
  ASSERT_NE(segments, nullptr);
  ASSERT_GT(segments->count(), 0);
  ASSERT_TRUE(segments->item(0)->text().contains("rules r74")) << segments->item(0)->text().toStdString();
  QTest::mouseClick(segments->viewport(), Qt::LeftButton, {}, segments->visualItemRect(segments->item(0)).center());
  EXPECT_EQ(window->table()->currentIndex().row(), window->model()->rowOf("r74"));
}

// A stroke traced with the mouse on the canvas joins the traces as the next
// stroke and reaches the result pane; one traced with a tablet keeps the
// pressure of every point; strokes reorder and delete; a traces file saved
// opens back the same.
TEST_F(WindowTest, TracedStrokesReachTheResultPane) {
  ASSERT_TRUE(window->showPanel("tracing"));
  QCoreApplication::processEvents();
  workbench::TracingPanel& tracing = *window->tracing();
  const std::size_t strokes = tracing.traces().strokes.size();
  ASSERT_EQ(strokes, 5u);  // 永
  const geometry::GreyImage before = window->resultImage();
  QWidget* canvas = tracing.canvas();
  QTest::mousePress(canvas, Qt::LeftButton, {}, QPoint(60, 380));
  for (int x = 70; x <= 340; x += 30) QTest::mouseMove(canvas, QPoint(x, 380 - (x - 60) / 20));
  QTest::mouseRelease(canvas, Qt::LeftButton, {}, QPoint(340, 366));
  ASSERT_EQ(tracing.traces().strokes.size(), strokes + 1);
  const engine::Trajectory& traced = tracing.traces().strokes.back();
  EXPECT_GE(traced.points.size(), 5u);
  EXPECT_NEAR(traced.points.front().x, 60, 1.0);
  EXPECT_NEAR(traced.points.front().y, 380, 1.0);
  EXPECT_TRUE(traced.pressure.empty());  // a mouse has none
  ASSERT_TRUE(window->settle());
  EXPECT_NE(window->resultImage().pixels, before.pixels);  // a sixth stroke, a bar along the bottom
  long bottomInk = 0;
  for (int x = 100; x < 300; ++x) bottomInk += window->resultImage().at(x, 376) > 128;
  EXPECT_GT(bottomInk, 150);

  // A tablet stroke down the left edge, pressure rising.
  const QPointingDevice* pen = QPointingDevice::primaryPointingDevice();
  const auto send = [&](QEvent::Type type, QPointF at, double pressure) {
    QTabletEvent e(type, pen, at, canvas->mapToGlobal(at), pressure, 0, 0, 0, 0, 0, {}, Qt::LeftButton, Qt::LeftButton);
    QCoreApplication::sendEvent(canvas, &e);
  };
  send(QEvent::TabletPress, {30, 60}, 0.2);
  for (int i = 1; i <= 6; ++i) send(QEvent::TabletMove, {30, 60.0 + 40 * i}, 0.2 + 0.1 * i);
  send(QEvent::TabletRelease, {30, 300}, 0.0);
  ASSERT_EQ(tracing.traces().strokes.size(), strokes + 2);
  const engine::Trajectory& pressed = tracing.traces().strokes.back();
  ASSERT_EQ(pressed.pressure.size(), pressed.points.size());
  EXPECT_NEAR(pressed.pressure.front(), 0.2, 1e-6);
  EXPECT_NEAR(pressed.pressure.back(), 0.8, 1e-6);

  const geometry::Polyline first = tracing.traces().strokes[0].points;
  ASSERT_TRUE(tracing.moveStroke(0, 2));
  EXPECT_EQ(tracing.traces().strokes[2].points, first);
  ASSERT_TRUE(tracing.removeStroke(2));
  EXPECT_EQ(tracing.traces().strokes.size(), strokes + 1);
  EXPECT_FALSE(tracing.removeStroke(99));

  const QString file = QString::fromStdString(::testing::TempDir() + "/traced.json");
  ASSERT_FALSE(hasErrors(tracing.saveTraces(file)));
  const engine::CharacterTraces saved = tracing.traces();
  window->showCharacter(QStringLiteral("心"));
  ASSERT_NE(tracing.traces().strokes.size(), saved.strokes.size());
  ASSERT_FALSE(hasErrors(tracing.openTraces(file)));
  ASSERT_EQ(tracing.traces().strokes.size(), saved.strokes.size());
  for (std::size_t i = 0; i < saved.strokes.size(); ++i) {
    ASSERT_EQ(tracing.traces().strokes[i].points.size(), saved.strokes[i].points.size());
    EXPECT_EQ(tracing.traces().strokes[i].pressure.size(), saved.strokes[i].pressure.size());
  }
  // A broken file changes nothing and says where it broke.
  const QString broken = QString::fromStdString(::testing::TempDir() + "/broken.json");
  std::ofstream(broken.toStdString()) << "{\"format\": \"bifa-traces/1\", \"characters\": [";
  const Diagnostics d = tracing.openTraces(broken);
  ASSERT_TRUE(hasErrors(d));
  EXPECT_EQ(d[0].where.file, broken.toStdString());
  EXPECT_EQ(tracing.traces().strokes.size(), saved.strokes.size());
}

// Hovering a segment highlights it in all three panes; choosing it explains
// it: its attributes, the rule that fired with each cell and the value that
// met it, and the near misses.
TEST_F(WindowTest, ASegmentChosenIsHighlightedAndExplained) {
  workbench::CharacterPanel& panel = *window->characterPanel();
  const auto redPixels = [&](int pane) {
    const QImage image = panel.paneImage(pane);
    long n = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QRgb p = image.pixel(x, y);
        n += qRed(p) > 180 && qGreen(p) < 100 && qBlue(p) < 100;
      }
    return n;
  };
  panel.highlight(-1);
  for (int pane = 0; pane < 3; ++pane) EXPECT_EQ(redPixels(pane), 0) << pane;
  // 永's third segment is the 竖 of stroke 2 (B1, by r29), x about 200.
  const int k = panel.segmentAt({200, 250});
  ASSERT_EQ(k, 2);
  panel.chooseSegment(k);
  EXPECT_EQ(panel.highlighted(), 2);
  for (int pane = 0; pane < 3; ++pane) EXPECT_GT(redPixels(pane), 300) << pane;
  const QString text = panel.explanation();
  EXPECT_TRUE(text.contains("Segment 3")) << text.toStdString();
  EXPECT_TRUE(text.contains("Attributes: INPUT B1 · HEADX ")) << text.toStdString();
  EXPECT_TRUE(text.contains(QString::fromUtf8("Fired r29 → B1g: ✓ INPUT B1 B1"))) << text.toStdString();
  EXPECT_TRUE(text.contains("Why not:")) << text.toStdString();
  EXPECT_EQ(window->table()->currentIndex().row(), window->model()->rowOf("r29"));
  EXPECT_EQ(panel.segmentAt({5, 5}), -1);  // far from every stroke
  // The row context menu's "why not": a near miss, the rule that fired, a rule of another code.
  EXPECT_TRUE(panel.whyNot("r30").startsWith(QString::fromUtf8("Why not r30 → B1f for segment 3: ✗ LENGY"))) << panel.whyNot("r30").toStdString();
  EXPECT_EQ(panel.whyNot("r29"), "r29 fires on segment 3.");
  EXPECT_TRUE(panel.whyNot("r74").contains("another phase-1 code")) << panel.whyNot("r74").toStdString();
}

// Once the corpus report is in, the findings carry their corpus counts, the
// charts show every rule, every stroke type and their styles, and a selected
// finding draws its witness beside a real example.
TEST_F(WindowTest, TheCorpusReportRanksFindingsAndFillsTheCharts) {
  ASSERT_TRUE(window->setCell("r2", "STRKN", "<3"));  // a gap at STRKN 3 of A1
  ASSERT_TRUE(window->settle(60000));
  workbench::ValidationPanel& validation = *window->validation();
  ASSERT_TRUE(validation.report().ranked);
  const validation::Finding& top = validation.report().findings.front();
  EXPECT_EQ(top.severity, Severity::Error);
  EXPECT_GT(top.corpus.count, 0u);
  EXPECT_TRUE(window->findings()->item(0)->text().contains(QStringLiteral("%1 corpus strokes").arg(top.corpus.count)));
  workbench::ChartsPanel& charts = *window->charts();
  EXPECT_EQ(charts.categories(0), window->model()->rowCount());  // every rule, 0 where it fires nowhere
  EXPECT_EQ(charts.categories(1), 18);  // every phase-1 code
  EXPECT_EQ(charts.categories(2), 18);
  window->findings()->setCurrentRow(0);
  ASSERT_TRUE(window->settle());
  const QImage picture = validation.picture();
  ASSERT_FALSE(picture.isNull());
  EXPECT_GE(picture.width(), 160 + 6 + 326);  // a witness pane and an example tile
  long dark = 0;
  for (int y = 0; y < picture.height(); ++y)
    for (int x = 0; x < 160; ++x) dark += qGray(picture.pixel(x, y)) < 60;
  EXPECT_GT(dark, 100);  // the witness stroke is drawn
}

// Dragging a point of the profile editor up widens that range of the code;
// the edit is one undoable command, reaches the result pane (永's 竖 takes
// B1g) and the fidelity figure, and undo brings back the very pixels.
TEST_F(WindowTest, DraggingAProfilePointIsAnUndoableEdit) {
  ASSERT_TRUE(window->showPanel("profile"));
  QCoreApplication::processEvents();
  workbench::ProfilePanel& editor = *window->profileEditor();
  ASSERT_TRUE(editor.showCode("B1g"));
  ASSERT_TRUE(window->settle(60000));
  EXPECT_TRUE(editor.fidelityText().contains("B1g fidelity over")) << editor.fidelityText().toStdString();
  EXPECT_FALSE(editor.previewImage().isNull());
  const geometry::GreyImage before = window->resultImage();
  const brush::ProfileSet shipped = window->profiles();
  const double major = shipped.find("B1g")->ranges[3].major;
  workbench::ProfileChart& widths = *editor.chart(0);
  const QPoint at = widths.pointPosition(workbench::ProfileField::Major, 3).toPoint();
  ASSERT_GT(at.x(), 0);
  const int commands = window->undoStack()->count();
  QTest::mousePress(widths.surface(), Qt::LeftButton, {}, at);
  QTest::mouseMove(widths.surface(), at - QPoint(0, 20));
  QTest::mouseRelease(widths.surface(), Qt::LeftButton, {}, at - QPoint(0, 20));
  EXPECT_EQ(window->undoStack()->count(), commands + 1);
  const double widened = window->profiles().find("B1g")->ranges[3].major;
  EXPECT_GT(widened, major + 0.5);
  EXPECT_NEAR(widths.value(workbench::ProfileField::Major, 3), widened, 1e-9);
  ASSERT_TRUE(window->settle(60000));
  EXPECT_NE(window->resultImage().pixels, before.pixels);
  EXPECT_TRUE(editor.fidelityText().contains("as edited")) << editor.fidelityText().toStdString();
  window->undoStack()->undo();
  ASSERT_TRUE(window->settle(60000));
  EXPECT_EQ(window->profiles().find("B1g")->ranges[3].major, major);
  EXPECT_EQ(window->resultImage().pixels, before.pixels);
}

// The result as PNG (the very pixels), SVG (a path per segment) and PDF; the
// sheet; and the rule pack as a folder that loads back with the grid and the
// profiles as edited.
TEST_F(WindowTest, ExportsTheResultTheSheetAndTheRulePack) {
  const std::string dir = ::testing::TempDir() + "/window_exports";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  QString error;
  ASSERT_TRUE(window->exportResult(QString::fromStdString(dir + "/r.png"), &error)) << error.toStdString();
  geometry::GreyImage png;
  ASSERT_FALSE(hasErrors(brush::readPng(dir + "/r.png", png)));
  EXPECT_EQ(png.pixels, window->resultImage().pixels);
  ASSERT_TRUE(window->exportResult(QString::fromStdString(dir + "/r.svg"), &error)) << error.toStdString();
  const std::string svg = test::readBytes(dir + "/r.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  std::size_t paths = 0;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  EXPECT_EQ(paths, 8u);  // 永: 8 segments
  ASSERT_TRUE(window->exportResult(QString::fromStdString(dir + "/r.pdf"), &error)) << error.toStdString();
  EXPECT_EQ(test::readBytes(dir + "/r.pdf").rfind("%PDF", 0), 0u);
  ASSERT_TRUE(window->exportSheet(QString::fromStdString(dir + "/sheet.png"), &error)) << error.toStdString();
  geometry::GreyImage sheet;
  ASSERT_FALSE(hasErrors(brush::readPng(dir + "/sheet.png", sheet)));
  EXPECT_GE(sheet.width, 1200);  // three 400 px panes

  // A page: four characters in two columns, beside their copybook.
  ASSERT_TRUE(window->exportPage(QString::fromUtf8("永字八法"), QString::fromStdString(dir + "/page.png"), 2, true, &error))
      << error.toStdString();
  geometry::GreyImage page;
  ASSERT_FALSE(hasErrors(brush::readPng(dir + "/page.png", page)));
  EXPECT_EQ(page.width, 1832);  // as `bifa page 永字八法 --columns 2 --with-copybook` draws it
  EXPECT_EQ(page.height, 896);
  EXPECT_FALSE(window->exportPage(QString::fromUtf8("永A"), QString::fromStdString(dir + "/bad.png"), 2, false, &error));
  EXPECT_TRUE(error.contains("A")) << error.toStdString();

  ASSERT_TRUE(window->setCell("r74", "STYLE", "E1a"));
  brush::ProfileSet profiles = window->profiles();
  profiles.profiles.at("E1a").ranges[0].major = 17;
  window->editProfiles(profiles, "E1a");
  ASSERT_TRUE(window->exportPack(QString::fromStdString(dir + "/pack"), &error)) << error.toStdString();
  const inference::StylePackLoad load = inference::loadStylePack(dir + "/pack");
  ASSERT_TRUE(load.ok());
  EXPECT_EQ(grids::exportCsv(load.pack.grid), grids::exportCsv(window->model()->grid()));  // the grid as edited
  const brush::StylePackParseResult exported = brush::loadStylePack(load.pack.profilesPath.string());
  ASSERT_TRUE(exported.ok());
  EXPECT_EQ(exported.pack.find("E1a")->ranges[0].major, 17);
}

namespace {

// The label bar's button for `code` (nullptr when it offers none).
QToolButton* codeButton(workbench::LabelBar& bar, const QString& code) {
  for (QToolButton* b : bar.findChildren<QToolButton*>())
    if (b->property("code").toString() == code) return b;
  return nullptr;
}

std::vector<project::StoredLabel> storedLabels(const std::string& path) {
  Diagnostics d;
  std::optional<project::Project> p = project::Project::open(path, d, project::OpenMode::ReadOnly);
  EXPECT_TRUE(p);
  return p ? p->labels() : std::vector<project::StoredLabel>{};
}

}  // namespace

// Issue 19: the segment chosen in the result pane is labelled with one key
// (or one click); the label is one undoable edit, saved to the project at
// once, shown in the segment's line, and read back by another window.
TEST_F(WindowTest, LabellingASegmentIsOneUndoableEditSavedToTheProject) {
  const std::string path = ::testing::TempDir() + "/labels_window_test.bifa";
  std::filesystem::remove(path);
  QString error;
  ASSERT_TRUE(window->saveProjectAs(QString::fromStdString(path), &error)) << error.toStdString();
  ASSERT_TRUE(window->showPanel("result"));
  QCoreApplication::processEvents();
  workbench::LabelBar& bar = *window->resultLabelBar();
  EXPECT_FALSE(bar.hasTarget());
  window->characterPanel()->chooseSegment(0);  // 永's first stroke: a dot, E1
  ASSERT_TRUE(bar.hasTarget());
  EXPECT_EQ(bar.segment(), QString::fromUtf8("永#1"));
  const QStringList codes = bar.codes();
  ASSERT_GE(codes.size(), 2);
  for (const QString& c : codes) EXPECT_TRUE(c.startsWith("E1")) << c.toStdString();

  // One key: the second code.
  window->activateWindow();
  auto* legend = window->characterPanel()->findChild<QListWidget*>();
  ASSERT_NE(legend, nullptr);
  legend->setFocus();
  QTest::keyClick(legend, Qt::Key_2);
  ASSERT_EQ(window->labelCount(), 1u);
  EXPECT_EQ(window->labelOf("永", 1), codes[1]);
  EXPECT_TRUE(legend->item(0)->text().contains("labelled " + codes[1])) << legend->item(0)->text().toStdString();
  EXPECT_TRUE(window->undoStack()->text(window->undoStack()->index() - 1).contains(QString::fromUtf8("label 永#1")));
  std::vector<project::StoredLabel> stored = storedLabels(path);
  ASSERT_EQ(stored.size(), 1u);
  EXPECT_EQ(stored[0].character, "永");
  EXPECT_EQ(stored[0].segment, 1);
  EXPECT_EQ(stored[0].stroke, 1);
  EXPECT_EQ(stored[0].style, codes[1].toStdString());
  EXPECT_NE(stored[0].attributes.find(R"("INPUT":"E1")"), std::string::npos) << stored[0].attributes;

  // One click relabels; undo goes back to the key's label, then to none; redo replays.
  QToolButton* first = codeButton(bar, codes[0]);
  ASSERT_NE(first, nullptr);
  QTest::mouseClick(first, Qt::LeftButton);
  EXPECT_EQ(window->labelOf("永", 1), codes[0]);
  window->undoStack()->undo();
  EXPECT_EQ(window->labelOf("永", 1), codes[1]);
  window->undoStack()->undo();
  EXPECT_EQ(window->labelCount(), 0u);
  EXPECT_TRUE(storedLabels(path).empty());
  EXPECT_FALSE(legend->item(0)->text().contains("labelled"));
  window->undoStack()->redo();
  window->undoStack()->redo();
  EXPECT_EQ(storedLabels(path).at(0).style, codes[0].toStdString());
  // A code that is not a variant of the segment's INPUT is not a label.
  EXPECT_FALSE(window->labelShownSegment(1, "A1a"));

  MainWindow other(paths());
  ASSERT_TRUE(other.openProject(QString::fromStdString(path), &error)) << error.toStdString();
  other.showCharacter(QStringLiteral("永"));
  ASSERT_TRUE(other.settle());
  EXPECT_EQ(other.labelCount(), 1u);
  EXPECT_EQ(other.labelOf("永", 1), codes[0]);
  // Delete clears it, as one more edit.
  legend->setFocus();
  QTest::keyClick(legend, Qt::Key_Delete);
  EXPECT_EQ(window->labelCount(), 0u);
  EXPECT_TRUE(storedLabels(path).empty());
}

// A labels CSV imports as one undoable edit and exports back the same.
TEST_F(WindowTest, LabelsImportAsOneEditAndExportTheSame) {
  const std::string path = ::testing::TempDir() + "/labels_import_test.bifa";
  std::filesystem::remove(path);
  QString error;
  ASSERT_TRUE(window->saveProjectAs(QString::fromStdString(path), &error)) << error.toStdString();
  const std::string good = std::string(BIFA_TEST_DATA) + "/induction/bad/good.csv";
  const int before = window->undoStack()->count();
  ASSERT_TRUE(window->importLabels(QString::fromStdString(good), &error)) << error.toStdString();
  EXPECT_EQ(window->undoStack()->count(), before + 1);
  EXPECT_EQ(window->labelCount(), 1u);  // good.csv's two examples are both 永#1: the later wins
  EXPECT_EQ(storedLabels(path).size(), 1u);
  const std::string out = ::testing::TempDir() + "/labels_export_test.csv";
  ASSERT_TRUE(window->exportLabels(QString::fromStdString(out), &error)) << error.toStdString();
  EXPECT_NE(test::readBytes(out).find("永,1,1,A1,100,100,300,100,5,200,300,1,40,"), std::string::npos) << test::readBytes(out);
  window->undoStack()->undo();
  EXPECT_EQ(window->labelCount(), 0u);
  EXPECT_TRUE(storedLabels(path).empty());
  // Contradictions are refused whole, listed.
  const std::string bad = std::string(BIFA_TEST_DATA) + "/induction/bad/contradiction.csv";
  EXPECT_FALSE(window->importLabels(QString::fromStdString(bad), &error));
  EXPECT_TRUE(error.contains("labels.contradiction")) << error.toStdString();
  EXPECT_EQ(window->labelCount(), 0u);
}

// A gallery tile is labelled from the gallery's own label bar, and marked.
TEST_F(WindowTest, AGalleryTileIsLabelledWithOneClick) {
  ASSERT_TRUE(window->showPanel("gallery"));
  QCoreApplication::processEvents();
  ASSERT_TRUE(window->selectRow("r74"));
  ASSERT_TRUE(window->settle());
  workbench::GalleryPanel& gallery = *window->gallery();
  ASSERT_EQ(gallery.tileCount(), 12);
  gallery.tiles()->setCurrentRow(2);
  workbench::LabelBar& bar = *gallery.labelBar();
  ASSERT_TRUE(bar.hasTarget());
  const workbench::GalleryTile* tile = gallery.tile(2);
  ASSERT_NE(tile, nullptr);
  EXPECT_EQ(bar.segment(), QString::fromStdString(tile->character + "#" + std::to_string(tile->segment + 1)));
  QToolButton* e1c = codeButton(bar, "E1c");
  ASSERT_NE(e1c, nullptr);
  QTest::mouseClick(e1c, Qt::LeftButton);
  EXPECT_EQ(window->labelOf(tile->character, tile->segment + 1), "E1c");
  EXPECT_TRUE(gallery.tiles()->item(2)->text().contains("labelled E1c")) << gallery.tiles()->item(2)->text().toStdString();
  EXPECT_FALSE(gallery.tiles()->item(3)->text().contains("labelled"));
}

// The ask queue (issue 19, "Active learning"): 20 unlabelled TRAIN segments
// to label next, on the worker; labelling one from the queue's own bar moves
// to the next and asks again, and the labelled segment leaves the queue.
TEST_F(WindowTest, TheAskQueueIsLabelledFromAndRefreshesAfterALabel) {
  ASSERT_TRUE(window->showPanel("ask"));
  QCoreApplication::processEvents();
  ASSERT_TRUE(window->settle(180000));
  workbench::AskPanel& ask = *window->askPanel();
  ASSERT_EQ(ask.count(), 20) << ask.headline().toStdString();
  EXPECT_TRUE(ask.headline().contains("from 0 labels")) << ask.headline().toStdString();
  ask.setCurrentRow(0);
  const workbench::AskItem first = *ask.item(0);
  workbench::LabelBar& bar = *ask.labelBar();
  ASSERT_EQ(bar.segment(), QString::fromStdString(first.label));
  ASSERT_FALSE(bar.codes().isEmpty());
  const QString code = bar.codes().front();
  QTest::mouseClick(codeButton(bar, code), Qt::LeftButton);
  std::string character = first.label.substr(0, first.label.rfind('#'));
  const int segment = std::stoi(first.label.substr(first.label.rfind('#') + 1));
  EXPECT_EQ(window->labelOf(character, segment), code);
  EXPECT_EQ(ask.currentRow(), 1);  // on to the next
  ASSERT_TRUE(window->settle(60000));
  EXPECT_TRUE(ask.headline().contains("from 1 label (")) << ask.headline().toStdString();
  for (int r = 0; r < ask.count(); ++r) EXPECT_NE(ask.item(r)->label, first.label);
  // Opening an item shows its character with that segment chosen.
  const workbench::AskItem open = *ask.item(0);
  emit ask.list()->itemActivated(ask.list()->item(0));
  ASSERT_TRUE(window->settle());
  EXPECT_EQ(window->resultLabelBar()->segment(), QString::fromStdString(open.label));
  EXPECT_EQ(window->characterPanel()->highlighted(), open.segment);
}
