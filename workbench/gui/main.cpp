// bifa-workbench: the Qt face of Bifa. Usage:
//   bifa-workbench [--pack yan] [--char 永] [--screenshot out.png]
// (--pack, not --style: Qt itself reads -style.)
#include "main_window.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QScreen>
#include <QTimer>

#include <cstdlib>

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("bifa-workbench");
  QCommandLineParser parser;
  parser.addHelpOption();
  parser.addOption({"pack", "style pack name or folder", "pack", "yan"});
  parser.addOption({"char", "character to show", "char", QString::fromUtf8("永")});
  parser.addOption({"screenshot", "save a screenshot and quit", "file"});
  parser.process(app);

  bifa::workbench::WorkbenchPaths paths;
  const char* data = std::getenv("BIFA_DATA");
  paths.dataDir = data ? data : BIFA_DEFAULT_DATA_DIR;
  const char* styles = std::getenv("BIFA_STYLES");
  paths.stylesDir = styles ? styles : BIFA_DEFAULT_STYLES_DIR;
  const char* model = std::getenv("BIFA_MODEL");
  paths.modelPath = model ? model : BIFA_DEFAULT_MODEL;

  bifa::workbench::MainWindow window(paths);
  window.resize(1500, 900);
  window.show();
  if (!window.openPack(parser.value("pack"))) return 1;
  window.showCharacter(parser.value("char"));
  if (parser.isSet("screenshot")) {
    const QString file = parser.value("screenshot");
    QTimer::singleShot(300, &window, [&window, file] {
      window.grab().save(file);
      QApplication::quit();
    });
  }
  return app.exec();
}
