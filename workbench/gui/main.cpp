// bifa-workbench: the Qt face of Bifa. Usage:
//   bifa-workbench [--pack yan] [--char 永] [--state-name N=NAME]... [--screenshot out.png] [--result-png result.png]
// (--pack, not --style: Qt itself reads -style.)
#include "main_window.h"
#include "safe_application.h"

#include "bifa/brush/image_io.h"

#include <QCommandLineParser>
#include <QScreen>
#include <QTimer>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

void addOptions(QCommandLineParser& parser) {
  parser.setApplicationDescription("Bifa workbench: repertory grids, validation and the brush, side by side");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addOption({"pack", "style pack name or folder", "pack", "yan"});
  parser.addOption({"char", "character to show", "char", QString::fromUtf8("永")});
  parser.addOption({"screenshot", "save a screenshot and quit", "file"});
  parser.addOption({"result-png", "save the result pane's image (400 x 400, as bifa render draws it) and quit", "file"});
  parser.addOption({"state-name", "state stroke N's standard name (1-based), as the strokes table does; repeatable",
                    "N=NAME"});
}

}  // namespace

int main(int argc, char** argv) {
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
  window.resize(1500, 900);
  window.show();
  if (!window.openPack(parser.value("pack"))) return 1;
  window.showCharacter(parser.value("char"));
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
  if (parser.isSet("result-png")) {
    const bifa::Diagnostics ds = bifa::brush::writePng(parser.value("result-png").toStdString(), window.resultImage());
    for (const bifa::Diagnostic& d : ds) std::fprintf(stderr, "bifa-workbench: %s\n", bifa::format(d).c_str());
    if (!parser.isSet("screenshot")) return bifa::hasErrors(ds) ? 1 : 0;
  }
  if (parser.isSet("screenshot")) {
    const QString file = parser.value("screenshot");
    QTimer::singleShot(300, &window, [&window, file] {
      window.grab().save(file);
      QApplication::quit();
    });
  }
  return app.exec();
}
