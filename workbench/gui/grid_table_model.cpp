#include "grid_table_model.h"

#include <QBrush>
#include <QColor>

namespace bifa::workbench {
namespace {

QString problemText(const Diagnostics& diagnostics) {
  QStringList lines;
  for (const Diagnostic& d : diagnostics) lines << QString::fromStdString(format(d));
  return lines.join('\n');
}

}  // namespace

GridTableModel::GridTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void GridTableModel::setGrid(grids::Grid grid) {
  beginResetModel();
  m_grid = std::move(grid);
  reparseAll();
  endResetModel();
}

void GridTableModel::reparseAll() {
  m_problems.assign(m_grid.rows.size(), std::vector<QString>(grids::kColumnCount));
  for (std::size_t r = 0; r < m_grid.rows.size(); ++r) {
    grids::Row& row = m_grid.rows[r];
    for (int c = 0; c < engine::kAttributeCount; ++c) {
      Diagnostics d;
      row.cells[c] = grids::makeCell(row.cells[c].text, engine::Attr(c), {int(r) + 1, c + 1, row.id}, d);
      m_problems[r][c] = problemText(d);
    }
    m_problems[r][grids::kStyleColumn] =
        grids::isStyleCode(row.style) ? QString() : QStringLiteral("not a style code of seed Figure 4.5");
  }
}

QString GridTableModel::cellProblem(int row, int column) const {
  if (row < 0 || row >= int(m_problems.size()) || column < 0 || column >= grids::kColumnCount) return {};
  return m_problems[row][column];
}

int GridTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(m_grid.rows.size());
}

int GridTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : grids::kColumnCount; }

QVariant GridTableModel::data(const QModelIndex& index, int role) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid)) return {};
  const grids::Row& row = m_grid.rows[index.row()];
  const int c = index.column();
  const bool isStyle = c == grids::kStyleColumn;
  switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
      return QString::fromStdString(isStyle ? row.style : row.cells[c].text);
    case Qt::ToolTipRole: {
      const QString p = m_problems[index.row()][c];
      return p.isEmpty() ? QVariant() : QVariant(p);
    }
    case Qt::BackgroundRole:
      return m_problems[index.row()][c].isEmpty() ? QVariant() : QVariant(QBrush(QColor(255, 205, 205)));
    default:
      return {};
  }
}

QVariant GridTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Horizontal) {
    if (section < 0 || section >= grids::kColumnCount) return {};
    return QString::fromUtf8(grids::columnName(section).data(), qsizetype(grids::columnName(section).size()));
  }
  if (section < 0 || section >= int(m_grid.rows.size())) return {};
  return QString::fromStdString(m_grid.rows[section].id);
}

Qt::ItemFlags GridTableModel::flags(const QModelIndex& index) const {
  if (!checkIndex(index, CheckIndexOption::IndexIsValid)) return Qt::NoItemFlags;
  return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable;
}

bool GridTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !checkIndex(index, CheckIndexOption::IndexIsValid)) return false;
  grids::Row& row = m_grid.rows[index.row()];
  const int c = index.column();
  const std::string text = value.toString().toStdString();
  if (c == grids::kStyleColumn) {
    row.style = text;
    m_problems[index.row()][c] = grids::isStyleCode(text) ? QString() : QStringLiteral("not a style code of seed Figure 4.5");
  } else {
    Diagnostics d;
    row.cells[c] = grids::makeCell(text, engine::Attr(c), {index.row() + 1, c + 1, row.id}, d);
    m_problems[index.row()][c] = problemText(d);
  }
  emit dataChanged(index, index, {Qt::DisplayRole, Qt::EditRole, Qt::ToolTipRole, Qt::BackgroundRole});
  emit gridEdited();
  return true;
}

bool GridTableModel::insertRows(int row, int count, const QModelIndex& parent) {
  if (parent.isValid() || row < 0 || row > rowCount() || count <= 0) return false;
  beginInsertRows({}, row, row + count - 1);
  // New rows get ids past every existing one, so ids stay unique and stable.
  int next = 1;
  for (const grids::Row& r : m_grid.rows)
    if (r.id.size() > 1 && r.id[0] == 'r') next = std::max(next, std::atoi(r.id.c_str() + 1) + 1);
  for (int i = 0; i < count; ++i) {
    grids::Row fresh;
    fresh.id = grids::rowIdFor(next + i);
    fresh.style = "A1a";
    Diagnostics ignored;
    for (int c = 0; c < engine::kAttributeCount; ++c)
      fresh.cells[c] = grids::makeCell(c == 0 ? "A1" : "", engine::Attr(c), {row + i + 1, c + 1, fresh.id}, ignored);
    m_grid.rows.insert(m_grid.rows.begin() + row + i, fresh);
    m_problems.insert(m_problems.begin() + row + i, std::vector<QString>(grids::kColumnCount));
  }
  endInsertRows();
  emit gridEdited();
  return true;
}

bool GridTableModel::removeRows(int row, int count, const QModelIndex& parent) {
  if (parent.isValid() || row < 0 || count <= 0 || row + count > rowCount()) return false;
  beginRemoveRows({}, row, row + count - 1);
  m_grid.rows.erase(m_grid.rows.begin() + row, m_grid.rows.begin() + row + count);
  m_problems.erase(m_problems.begin() + row, m_problems.begin() + row + count);
  endRemoveRows();
  emit gridEdited();
  return true;
}

}  // namespace bifa::workbench
