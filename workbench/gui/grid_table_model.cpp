#include "grid_table_model.h"

#include <QBrush>
#include <QColor>
#include <QUndoCommand>
#include <QUndoStack>

namespace bifa::workbench {
namespace {

QString problemText(const Diagnostics& diagnostics) {
  QStringList lines;
  for (const Diagnostic& d : diagnostics) lines << QString::fromStdString(format(d));
  return lines.join('\n');
}

QString styleProblem(const std::string& style, const codes::StyleCodeList& codes) {
  return codes.contains(style) ? QString()
                               : QStringLiteral("not a style code of %1").arg(QString::fromStdString(codes.source()));
}

QString columnText(int column) {
  const std::string_view name =
      column == GridTableModel::kCommentColumn ? grids::kCommentColumnName : grids::columnName(column);
  return QString::fromUtf8(name.data(), qsizetype(name.size()));
}

// The schema's description of a column, for its header's tool tip.
QString columnHelp(int column) {
  if (column == GridTableModel::kCommentColumn)
    return QStringLiteral("COMMENT: the expert's note on the row, free text; the compiled rules carry it as a comment");
  if (column == grids::kStyleColumn)
    return QStringLiteral("STYLE: the conclusion, a style code of the pack's list (the Codes panel; Figure 4.5 when the pack declares none)");
  const engine::AttributeSpec& s = engine::spec(engine::Attr(column));
  const auto text = [](std::string_view v) { return QString::fromUtf8(v.data(), qsizetype(v.size())); };
  QString domain;
  switch (s.type) {
    case engine::AttrType::Code: domain = QStringLiteral("a segment code A1 … H1"); break;
    case engine::AttrType::Real: domain = QStringLiteral("a real in [%1, %2] %3").arg(s.min).arg(s.max).arg(text(s.unit)); break;
    case engine::AttrType::Integer: domain = QStringLiteral("an integer in [%1, %2]").arg(s.min).arg(s.max); break;
    case engine::AttrType::Touch: domain = QStringLiteral("a touched segment code and part (e.g. A1H), or NULL"); break;
    case engine::AttrType::Neighbour: domain = QStringLiteral("a segment code A1 … H1, or NULL"); break;
  }
  return QStringLiteral("%1: %2\nDomain: %3").arg(text(s.name), text(s.description), domain);
}

// --- the undo commands (issue 14, "Every change goes through a QUndoStack").

enum CommandId { kCellCommand = 1 };

class CellCommand : public QUndoCommand {
 public:
  CellCommand(GridTableModel* model, int row, int column, QString before, QString after)
      : m_model(model), m_row(row), m_column(column), m_before(std::move(before)), m_after(std::move(after)) {
    setText(QStringLiteral("%1.%2 = %3")
                .arg(QString::fromStdString(model->grid().rows[std::size_t(row)].id), columnText(column), m_after));
  }
  void redo() override { m_model->applyCell(m_row, m_column, m_after); }
  void undo() override { m_model->applyCell(m_row, m_column, m_before); }
  int id() const override { return kCellCommand; }
  // Typing in one cell, edit after edit, is one step to undo.
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = static_cast<const CellCommand*>(other);
    if (next->m_row != m_row || next->m_column != m_column) return false;
    m_after = next->m_after;
    setText(next->text());
    return true;
  }

 private:
  GridTableModel* m_model;
  int m_row, m_column;
  QString m_before, m_after;
};

class InsertCommand : public QUndoCommand {
 public:
  InsertCommand(GridTableModel* model, int row, std::vector<grids::Row> rows, const QString& what)
      : m_model(model), m_row(row), m_rows(std::move(rows)) { setText(what); }
  void redo() override { m_model->applyInsert(m_row, m_rows); }
  void undo() override { (void)m_model->applyRemove(m_row, int(m_rows.size())); }

 private:
  GridTableModel* m_model;
  int m_row;
  std::vector<grids::Row> m_rows;
};

class RemoveCommand : public QUndoCommand {
 public:
  RemoveCommand(GridTableModel* model, int row, int count) : m_model(model), m_row(row), m_count(count) {
    setText(count == 1 ? QStringLiteral("remove %1").arg(QString::fromStdString(model->grid().rows[std::size_t(row)].id))
                       : QStringLiteral("remove %1 rows").arg(count));
  }
  void redo() override { m_removed = m_model->applyRemove(m_row, m_count); }
  void undo() override { m_model->applyInsert(m_row, m_removed); }

 private:
  GridTableModel* m_model;
  int m_row, m_count;
  std::vector<grids::Row> m_removed;
};

class MoveCommand : public QUndoCommand {
 public:
  MoveCommand(GridTableModel* model, int from, int to) : m_model(model), m_from(from), m_to(to) {
    setText(QStringLiteral("move %1 to %2").arg(QString::fromStdString(model->grid().rows[std::size_t(from)].id)).arg(to + 1));
  }
  void redo() override { m_model->applyMove(m_from, m_to); }
  void undo() override { m_model->applyMove(m_to, m_from); }

 private:
  GridTableModel* m_model;
  int m_from, m_to;
};

class GridCommand : public QUndoCommand {
 public:
  GridCommand(GridTableModel* model, grids::Grid after, const QString& what)
      : m_model(model), m_before(model->grid()), m_after(std::move(after)) { setText(what); }
  void redo() override { m_model->applyGrid(m_after); }
  void undo() override { m_model->applyGrid(m_before); }

 private:
  GridTableModel* m_model;
  grids::Grid m_before, m_after;
};

}  // namespace

GridTableModel::GridTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void GridTableModel::setGrid(grids::Grid grid) { applyGrid(std::move(grid)); }

void GridTableModel::setCodes(codes::StyleCodeList codes) {
  m_codes = std::move(codes);
  for (std::size_t r = 0; r < m_grid.rows.size(); ++r)
    m_problems[r][grids::kStyleColumn] = styleProblem(m_grid.rows[r].style, m_codes);
  if (!m_grid.rows.empty())
    emit dataChanged(index(0, grids::kStyleColumn), index(rowCount() - 1, grids::kStyleColumn));
}

std::vector<std::string> GridTableModel::rowsConcluding(const std::string& code) const {
  std::vector<std::string> out;
  for (const grids::Row& row : m_grid.rows)
    if (row.style == code) out.push_back(row.id);
  return out;
}

void GridTableModel::reparseRow(int r) {
  grids::Row& row = m_grid.rows[std::size_t(r)];
  std::vector<QString>& problems = m_problems[std::size_t(r)];
  for (int c = 0; c < engine::kAttributeCount; ++c) {
    Diagnostics d;
    row.cells[std::size_t(c)] = grids::makeCell(row.cells[std::size_t(c)].text, engine::Attr(c), {r + 1, c + 1, row.id}, d);
    problems[std::size_t(c)] = problemText(d);
  }
  problems[grids::kStyleColumn] = styleProblem(row.style, m_codes);
}

QString GridTableModel::cellProblem(int row, int column) const {
  if (row < 0 || row >= int(m_problems.size()) || column < 0 || column >= kColumns) return {};
  return m_problems[std::size_t(row)][std::size_t(column)];
}

int GridTableModel::rowOf(const std::string& id) const {
  for (std::size_t r = 0; r < m_grid.rows.size(); ++r)
    if (m_grid.rows[r].id == id) return int(r);
  return -1;
}

int GridTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : int(m_grid.rows.size());
}

int GridTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

QVariant GridTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid)) return {};
  const grids::Row& row = m_grid.rows[std::size_t(index.row())];
  const int c = index.column();
  const bool isStyle = c == grids::kStyleColumn;
  const QString& problem = m_problems[std::size_t(index.row())][std::size_t(c)];
  switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
      return QString::fromStdString(c == kCommentColumn ? row.comment
                                    : isStyle           ? row.style
                                                        : row.cells[std::size_t(c)].text);
    case Qt::ToolTipRole:
      return problem.isEmpty() ? QVariant() : QVariant(problem);
    case Qt::BackgroundRole:
      return problem.isEmpty() ? QVariant() : QVariant(QBrush(QColor(255, 205, 205)));
    default:
      return {};
  }
}

QVariant GridTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole && role != Qt::ToolTipRole) return {};
  if (orientation == Qt::Horizontal) {
    if (section < 0 || section >= kColumns) return {};
    return role == Qt::DisplayRole ? columnText(section) : columnHelp(section);
  }
  if (section < 0 || section >= int(m_grid.rows.size()) || role != Qt::DisplayRole) return {};
  return QString::fromStdString(m_grid.rows[std::size_t(section)].id);
}

Qt::ItemFlags GridTableModel::flags(const QModelIndex& index) const {
  if (!index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid)) return Qt::NoItemFlags;
  return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable;
}

bool GridTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !index.isValid() || !checkIndex(index, CheckIndexOption::IndexIsValid)) return false;
  const QString before = data(index, Qt::EditRole).toString();
  const QString after = value.toString();
  if (before == after) return true;
  if (m_undo) m_undo->push(new CellCommand(this, index.row(), index.column(), before, after));
  else applyCell(index.row(), index.column(), after);
  return true;
}

std::vector<grids::Row> GridTableModel::freshRows(int row, int count) const {
  // New rows get ids past every existing one, so ids stay unique and stable.
  int next = 1;
  for (const grids::Row& r : m_grid.rows)
    if (r.id.size() > 1 && r.id[0] == 'r') next = std::max(next, std::atoi(r.id.c_str() + 1) + 1);
  std::vector<grids::Row> rows;
  for (int i = 0; i < count; ++i) {
    grids::Row fresh;
    fresh.id = grids::rowIdFor(next + i);
    fresh.style = "A1a";
    Diagnostics ignored;
    for (int c = 0; c < engine::kAttributeCount; ++c)
      fresh.cells[std::size_t(c)] = grids::makeCell(c == 0 ? "A1" : "", engine::Attr(c), {row + i + 1, c + 1, fresh.id}, ignored);
    rows.push_back(std::move(fresh));
  }
  return rows;
}

bool GridTableModel::insertRows(int row, int count, const QModelIndex& parent) {
  if (parent.isValid() || row < 0 || row > rowCount() || count <= 0) return false;
  std::vector<grids::Row> rows = freshRows(row, count);
  const QString what = count == 1 ? QStringLiteral("add %1").arg(QString::fromStdString(rows[0].id))
                                  : QStringLiteral("add %1 rows").arg(count);
  if (m_undo) m_undo->push(new InsertCommand(this, row, std::move(rows), what));
  else applyInsert(row, rows);
  return true;
}

bool GridTableModel::removeRows(int row, int count, const QModelIndex& parent) {
  if (parent.isValid() || row < 0 || count <= 0 || row + count > rowCount()) return false;
  if (m_undo) m_undo->push(new RemoveCommand(this, row, count));
  else (void)applyRemove(row, count);
  return true;
}

bool GridTableModel::duplicateRow(int row) {
  if (row < 0 || row >= rowCount()) return false;
  grids::Row copy = m_grid.rows[std::size_t(row)];
  copy.id = freshRows(row + 1, 1)[0].id;
  const QString what = QStringLiteral("duplicate %1 as %2").arg(QString::fromStdString(m_grid.rows[std::size_t(row)].id),
                                                               QString::fromStdString(copy.id));
  if (m_undo) m_undo->push(new InsertCommand(this, row + 1, {copy}, what));
  else applyInsert(row + 1, {copy});
  return true;
}

bool GridTableModel::moveRow(int from, int to) {
  if (from < 0 || from >= rowCount() || to < 0 || to >= rowCount() || from == to) return false;
  if (m_undo) m_undo->push(new MoveCommand(this, from, to));
  else applyMove(from, to);
  return true;
}

void GridTableModel::replaceGrid(grids::Grid grid, const QString& what) {
  if (grid == m_grid) return;
  if (m_undo) m_undo->push(new GridCommand(this, std::move(grid), what));
  else applyGrid(std::move(grid));
}

void GridTableModel::applyCell(int row, int column, const QString& text) {
  grids::Row& r = m_grid.rows[std::size_t(row)];
  const std::string value = text.toStdString();
  if (column == kCommentColumn) {
    r.comment = value;
  } else if (column == grids::kStyleColumn) {
    r.style = value;
    m_problems[std::size_t(row)][std::size_t(column)] = styleProblem(value, m_codes);
  } else {
    Diagnostics d;
    r.cells[std::size_t(column)] = grids::makeCell(value, engine::Attr(column), {row + 1, column + 1, r.id}, d);
    m_problems[std::size_t(row)][std::size_t(column)] = problemText(d);
  }
  const QModelIndex at = index(row, column);
  emit dataChanged(at, at, {Qt::DisplayRole, Qt::EditRole, Qt::ToolTipRole, Qt::BackgroundRole});
  emit gridEdited();
}

void GridTableModel::applyInsert(int row, const std::vector<grids::Row>& rows) {
  if (rows.empty()) return;
  beginInsertRows({}, row, row + int(rows.size()) - 1);
  m_grid.rows.insert(m_grid.rows.begin() + row, rows.begin(), rows.end());
  m_problems.insert(m_problems.begin() + row, rows.size(), std::vector<QString>(kColumns));
  for (int r = row; r < row + int(rows.size()); ++r) reparseRow(r);
  endInsertRows();
  emit gridEdited();
}

std::vector<grids::Row> GridTableModel::applyRemove(int row, int count) {
  beginRemoveRows({}, row, row + count - 1);
  std::vector<grids::Row> removed(m_grid.rows.begin() + row, m_grid.rows.begin() + row + count);
  m_grid.rows.erase(m_grid.rows.begin() + row, m_grid.rows.begin() + row + count);
  m_problems.erase(m_problems.begin() + row, m_problems.begin() + row + count);
  endRemoveRows();
  emit gridEdited();
  return removed;
}

void GridTableModel::applyMove(int from, int to) {
  // beginMoveRows names the destination as the row before which it lands,
  // counted before the move.
  const int destination = to > from ? to + 1 : to;
  if (!beginMoveRows({}, from, from, {}, destination)) return;
  grids::Row moved = std::move(m_grid.rows[std::size_t(from)]);
  std::vector<QString> problems = std::move(m_problems[std::size_t(from)]);
  m_grid.rows.erase(m_grid.rows.begin() + from);
  m_problems.erase(m_problems.begin() + from);
  m_grid.rows.insert(m_grid.rows.begin() + to, std::move(moved));
  m_problems.insert(m_problems.begin() + to, std::move(problems));
  endMoveRows();
  emit gridEdited();
}

void GridTableModel::applyGrid(grids::Grid grid) {
  beginResetModel();
  m_grid = std::move(grid);
  m_problems.assign(m_grid.rows.size(), std::vector<QString>(kColumns));
  for (int r = 0; r < int(m_grid.rows.size()); ++r) reparseRow(r);
  endResetModel();
  emit gridEdited();
}

}  // namespace bifa::workbench
