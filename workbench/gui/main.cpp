// bifa-workbench: the Qt face of Bifa. Usage:
//   bifa-workbench [--open project.bifa | --pack yan] [--char 永] [--set-cell ROW.COLUMN=TEXT]...
//                  [--state-name N=NAME]... [--row ID] [--explain K] [--finding K] [--panel NAME] [--screenshot out.png]
//                  [--result-png result.png] [--export-grid grid.csv] [--label K=CODE]...
// (--pack, not --style: Qt itself reads -style.)
#include "main_window.h"
#include "safe_application.h"

#include "bifa/brush/image_io.h"

#include <QCommandLineParser>
#include <QScreen>
#include <QElapsedTimer>
#include <QTimer>

#include "bifa/geometry/file_io.h"
#include "bifa/grids/csv.h"
#include "character_panel.h"
#include "grid_table_model.h"

#include <QListWidget>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

void addOptions(QCommandLineParser& parser) {
  parser.setApplicationDescription("Bifa workbench: repertory grids, validation and the brush, side by side");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption({"pack", "start from this style pack (name or folder), without a project", "pack", "yan"});
  parser.addOption({"open", "open this .bifa project (every edit is saved to it at once)", "project"});
  parser.addOption({"set-cell", "edit a cell as the grid table does, e.g. r5.HEADX='>=10 <60'; repeatable",
                    "ROW.COLUMN=TEXT"});
  parser.addOption({"add-code", "add a style code to the pack's list, as the Codes panel does, e.g. A1x='wedge head'; repeatable",
                    "CODE=NAME"});
  parser.addOption({"panel", "raise a panel: grid, result, gallery, tracing, profile, codes, validation, charts, ask, log or history", "name"});
  parser.addOption({"label", "label segment K (1-based) of the character shown with CODE, as the label bar does (empty CODE "
                             "clears it); repeatable", "K=CODE"});
  parser.addOption({"explain", "explain segment K (1-based) of the character shown, as a click on it does", "K"});
  parser.addOption({"finding", "select finding K (1-based) of the validation list, and draw its witness", "K"});
  parser.addOption({"row", "select this row of the grid (the gallery shows its strokes)", "id"});
  parser.addOption({"export-grid", "save the grid as edited as CSV and quit", "file"});
  parser.addOption({"char", "character to show", "char", QString::fromUtf8("永")});
  parser.addOption({"screenshot", "save a screenshot and quit", "file"});
  parser.addOption({"screenshot-width", "scale the screenshot to this width (px)", "px"});
  parser.addOption({"result-png", "save the result pane's image (400 x 400, as bifa render draws it) and quit", "file"});
  parser.addOption({"state-name", "state stroke N's standard name (1-based), as the strokes table does; repeatable",
                    "N=NAME"});
}

// The options that act as a click does (--add-code, --set-cell, --state-name, --row,
// --panel, --finding, --explain, --label) and --export-grid, in that order. Returns
// an exit code to stop with, or -1 to go on to the pictures and the loop.
int actAsAsked(bifa::workbench::MainWindow& window, const QCommandLineParser& parser, bool scripted) {
  for (const QString& spec : parser.values("add-code")) {
    const qsizetype eq = spec.indexOf('=');
    bifa::codes::StyleCode entry;
    entry.code = spec.left(eq).toStdString();
    entry.input = entry.code.substr(0, std::min<std::size_t>(2, entry.code.size()));
    entry.name = spec.mid(eq + 1).toStdString();
    QString error;
    if (eq <= 0 || !window.addCode(entry, &error)) {
      std::fprintf(stderr, "bifa-workbench: error: --add-code wants CODE=NAME with a new code of the pack, got '%s'%s%s\n",
                   spec.toLocal8Bit().constData(), error.isEmpty() ? "" : ": ", error.toLocal8Bit().constData());
      return 2;
    }
  }
  for (const QString& spec : parser.values("set-cell")) {
    const qsizetype dot = spec.indexOf('.'), eq = spec.indexOf('=');
    if (dot <= 0 || eq <= dot || !window.setCell(spec.left(dot), spec.mid(dot + 1, eq - dot - 1), spec.mid(eq + 1))) {
      std::fprintf(stderr, "bifa-workbench: error: --set-cell wants ROW.COLUMN=TEXT with a row id and column of the grid, got '%s'\n",
                   spec.toLocal8Bit().constData());
      return 2;
    }
  }
  for (const QString& spec : parser.values("state-name")) {
    const qsizetype eq = spec.indexOf('=');
    bool ok = false;
    const int stroke = spec.left(eq).toInt(&ok);
    const std::optional<bifa::engine::StrokeClass> name =
        eq > 0 ? bifa::engine::strokeClassFromName(spec.mid(eq + 1).toStdString()) : std::nullopt;
    if (!ok || !name) {
      std::fprintf(stderr, "bifa-workbench: error: --state-name wants N=NAME with a standard name, got '%s'\n",
                   spec.toLocal8Bit().constData());
      return 2;
    }
    window.stateStrokeName(stroke - 1, int(*name));
  }
  if (parser.isSet("row") && !window.selectRow(parser.value("row"))) {
    std::fprintf(stderr, "bifa-workbench: error: --row: the grid has no row '%s'\n", parser.value("row").toLocal8Bit().constData());
    return 2;
  }
  if (parser.isSet("panel") && !window.showPanel(parser.value("panel"))) {
    std::fprintf(stderr, "bifa-workbench: error: --panel wants grid, result, gallery, tracing, profile, codes, validation, charts, ask, log or history, got '%s'\n",
                 parser.value("panel").toLocal8Bit().constData());
    return 2;
  }
  if (scripted && !window.settle()) {
    std::fputs("bifa-workbench: error: the refresh did not finish within 20 s\n", stderr);
    return 1;
  }
  if (parser.isSet("finding")) {
    bool ok = false;
    const int k = parser.value("finding").toInt(&ok);
    if (!ok || k < 1 || k > window.findings()->count()) {
      std::fprintf(stderr, "bifa-workbench: error: --finding wants 1 to %d, the findings listed\n", window.findings()->count());
      return 2;
    }
    window.findings()->setCurrentRow(k - 1);
    window.settle();
  }
  if (parser.isSet("explain")) {
    bool ok = false;
    const int k = parser.value("explain").toInt(&ok);
    if (!ok || k < 1 || window.characterPanel()->segmentAt({0, 0}, 1e9) < 0) {
      std::fprintf(stderr, "bifa-workbench: error: --explain wants a segment number of the character shown\n");
      return 2;
    }
    window.characterPanel()->chooseSegment(k - 1);
  }
  if (!parser.values("label").isEmpty() && scripted) window.settle();
  for (const QString& spec : parser.values("label")) {
    const qsizetype eq = spec.indexOf('=');
    bool ok = false;
    const int k = spec.left(eq).toInt(&ok);
    const QString code = spec.mid(eq + 1);
    if (eq <= 0 || !ok || k < 1 || k > int(window.characterPanel()->segments().size())) {
      std::fprintf(stderr, "bifa-workbench: error: --label wants K=CODE with a segment number of the character shown, got '%s'\n",
                   spec.toLocal8Bit().constData());
      return 2;
    }
    window.labelShownSegment(k, code);
  }
  if (!parser.values("label").isEmpty() && scripted) window.settle();
  if (parser.isSet("export-grid")) {
    const bifa::Diagnostics ds = bifa::geometry::writeFileAtomic(parser.value("export-grid").toStdString(),
                                                                 bifa::grids::exportCsv(window.model()->grid()));
    for (const bifa::Diagnostic& d : ds) std::fprintf(stderr, "bifa-workbench: %s\n", bifa::format(d).c_str());
    if (bifa::hasErrors(ds)) return 1;
    if (!parser.isSet("screenshot") && !parser.isSet("result-png")) return 0;
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication::setOrganizationName("bifa");
  QCoreApplication::setApplicationName("bifa-workbench");
  QCoreApplication::setApplicationVersion("0.1.0");
  // --help and --version answer before the GUI starts, so they work
  // without a display.
  for (int i = 1; i < argc; ++i) {
    const bool help = !std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h");
    if (help || !std::strcmp(argv[i], "--version") || !std::strcmp(argv[i], "-v")) {
      QCommandLineParser parser;
      addOptions(parser);
      QString text = help ? parser.helpText() : QStringLiteral("bifa-workbench 0.1.0\n");
      text.replace(QStringLiteral("<executable_name>"), QStringLiteral("bifa-workbench"));
      std::fputs(text.toLocal8Bit().constData(), stdout);
      return 0;
    }
  }
  bifa::workbench::SafeApplication app(argc, argv);
  QCommandLineParser parser;
  addOptions(parser);
  parser.process(app);

  bifa::workbench::WorkbenchPaths paths;
  const char* data = std::getenv("BIFA_DATA");
  paths.dataDir = data ? data : BIFA_DEFAULT_DATA_DIR;
  const char* styles = std::getenv("BIFA_STYLES");
  paths.stylesDir = styles ? styles : BIFA_DEFAULT_STYLES_DIR;
  const char* model = std::getenv("BIFA_MODEL");
  paths.modelPath = model ? model : BIFA_DEFAULT_MODEL;

  bifa::workbench::MainWindow window(paths);
  // An escaped exception is a bug: say so, keep the grid open, autosave it.
  app.setErrorHandler([&window](const QString& what) { window.recoverFromError(what); });
  const bool scripted = parser.isSet("screenshot") || parser.isSet("result-png") || parser.isSet("export-grid");
  window.resize(1600, 1000);
  // A scripted run draws the default layout, so its pictures do not depend
  // on the last session's.
  if (!scripted) window.restoreLayout();
  window.show();
  QString error;
  const bool opened = parser.isSet("open") ? window.openProject(parser.value("open"), &error)
                                           : window.openPack(parser.value("pack"), &error);
  if (!opened) {
    std::fprintf(stderr, "bifa-workbench: error: %s\n", error.toLocal8Bit().constData());
    return 1;
  }
  window.showCharacter(parser.value("char"));
  if (const int exit = actAsAsked(window, parser, scripted); exit >= 0) return exit;
  if (parser.isSet("result-png")) {
    const bifa::Diagnostics ds = bifa::brush::writePng(parser.value("result-png").toStdString(), window.resultImage());
    for (const bifa::Diagnostic& d : ds) std::fprintf(stderr, "bifa-workbench: %s\n", bifa::format(d).c_str());
    if (!parser.isSet("screenshot")) return bifa::hasErrors(ds) ? 1 : 0;
  }
  if (parser.isSet("screenshot")) {
    const QString file = parser.value("screenshot");
    const QString panel = parser.value("panel");
    const int width = parser.value("screenshot-width").toInt();
    QTimer::singleShot(300, &window, [&window, file, panel, width] {
      window.settle();
      // Raised again once the window is laid out: a tabbed dock raised
      // before that keeps its tab hidden.
      if (!panel.isEmpty()) window.showPanel(panel);
      QCoreApplication::processEvents();
      window.settle();  // the gallery asks for its page once it is raised
      // Charts lay out their scene on the events that follow a raise.
      QElapsedTimer laidOut;
      laidOut.start();
      while (laidOut.elapsed() < 200) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
      const QPixmap shot = window.grab();
      const bool saved = (width > 0 ? shot.scaledToWidth(width, Qt::SmoothTransformation) : shot).save(file);
      if (!saved) std::fprintf(stderr, "bifa-workbench: error: cannot write %s\n", file.toLocal8Bit().constData());
      QApplication::quit();
    });
  }
  return app.exec();
}
