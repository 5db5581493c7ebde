#include "autosave.h"

#include "bifa/grids/csv.h"

#include <QDir>
#include <QSaveFile>

namespace bifa::workbench {

QString autosavePath(const QString& dir, const grids::Grid& grid) {
  QString name = QString::fromStdString(grid.name);
  for (QChar& c : name)
    if (!(c.isLetterOrNumber() && c.unicode() < 128) && c != '_' && c != '-') c = '_';
  if (name.isEmpty()) name = QStringLiteral("grid");
  return QDir(dir).filePath(name + QStringLiteral(".autosave.csv"));
}

QString writeAutosave(const QString& dir, const grids::Grid& grid, QString* error) {
  if (!QDir().mkpath(dir)) {
    if (error) *error = QStringLiteral("cannot create the folder %1").arg(dir);
    return {};
  }
  const QString path = autosavePath(dir, grid);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) {
    if (error) *error = file.errorString();
    return {};
  }
  const QByteArray bytes = QByteArray::fromStdString(grids::exportCsv(grid));
  if (file.write(bytes) != bytes.size() || !file.commit()) {
    if (error) *error = file.errorString();
    return {};
  }
  return path;
}

}  // namespace bifa::workbench
