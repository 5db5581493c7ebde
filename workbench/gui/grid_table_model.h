#pragma once
// A repertory grid as an editable Qt table: rows are rules, columns the
// attribute schema plus STYLE (seed 000 §2.3, Appendix). Every edit is
// parsed with the grids module's condition parser; a cell that does not
// parse keeps its text, is shown in red and carries the diagnostic as its
// tool tip, so no input is lost.
//
// Undo: with an undo stack attached (setUndoStack), every change a user can
// make — a cell, a row added, removed, duplicated or moved, a whole grid
// replaced (a fix proposal) — is pushed as one QUndoCommand, and undo/redo
// replay them through the same primitive edits. Consecutive edits of one
// cell merge into one command ("merged typing"). Without a stack the edits
// apply directly.
#include "bifa/grids/grid.h"

#include <QAbstractTableModel>

#include <vector>

class QUndoStack;

namespace bifa::workbench {

class GridTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  // The table's columns: the grid's (attributes, STYLE), then the row's
  // comment (grids::kCommentColumnName), free text.
  static constexpr int kCommentColumn = grids::kColumnCount;
  static constexpr int kColumns = grids::kColumnCount + 1;

  explicit GridTableModel(QObject* parent = nullptr);

  // Replaces the grid and clears nothing on the undo stack: opening a new
  // grid is the caller's to record (the window clears its stack).
  void setGrid(grids::Grid grid);
  const grids::Grid& grid() const { return m_grid; }
  // Diagnostics of the last edit of each cell, by (row, column); empty if fine.
  QString cellProblem(int row, int column) const;
  // The row whose id is `id`, or -1.
  [[nodiscard]] int rowOf(const std::string& id) const;

  // The style codes STYLE may name: the pack's list (issue 19; Figure 4.5
  // until a pack is opened). Rechecks every row's STYLE; not an undoable
  // edit by itself (the code editor's commands call it).
  void setCodes(codes::StyleCodeList codes);
  const codes::StyleCodeList& codes() const { return m_codes; }
  // The ids of the rows whose STYLE is `code`, in row order.
  [[nodiscard]] std::vector<std::string> rowsConcluding(const std::string& code) const;

  void setUndoStack(QUndoStack* stack) { m_undo = stack; }
  QUndoStack* undoStack() const { return m_undo; }

  // The user's edits (through the undo stack when there is one). Each
  // returns false, changing nothing, on a bad index.
  bool duplicateRow(int row);
  bool moveRow(int from, int to);  // `to` is the row's index after the move
  // The whole grid replaced by `grid` as one undoable command named `what`.
  void replaceGrid(grids::Grid grid, const QString& what);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  // Horizontal: the column name; its tool tip gives the schema's type,
  // domain, unit and description. Vertical: the row id.
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  bool insertRows(int row, int count, const QModelIndex& parent = {}) override;
  bool removeRows(int row, int count, const QModelIndex& parent = {}) override;

  // --- the primitive edits, without the undo stack (the commands call them).
  void applyCell(int row, int column, const QString& text);
  void applyInsert(int row, const std::vector<grids::Row>& rows);
  std::vector<grids::Row> applyRemove(int row, int count);
  void applyMove(int from, int to);
  void applyGrid(grids::Grid grid);

 signals:
  // Emitted after every change of the grid's content (edits, undo, redo).
  void gridEdited();

 private:
  void reparseRow(int row);
  [[nodiscard]] std::vector<grids::Row> freshRows(int row, int count) const;
  grids::Grid m_grid;
  codes::StyleCodeList m_codes;
  std::vector<std::vector<QString>> m_problems;  // [row][column]
  QUndoStack* m_undo = nullptr;
};

}  // namespace bifa::workbench
