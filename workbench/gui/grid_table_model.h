#pragma once
// A repertory grid as an editable Qt table: rows are rules, columns the
// attribute schema plus STYLE (seed 000 §2.3, Appendix). Every edit is
// parsed with the grids module's condition parser; a cell that does not
// parse keeps its text, is shown in red and carries the diagnostic as its
// tool tip, so no input is lost.
#include "bifa/grids/grid.h"

#include <QAbstractTableModel>

namespace bifa::workbench {

class GridTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  explicit GridTableModel(QObject* parent = nullptr);

  void setGrid(grids::Grid grid);
  const grids::Grid& grid() const { return m_grid; }
  // Diagnostics of the last edit of each cell, by (row, column); empty if fine.
  QString cellProblem(int row, int column) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  bool insertRows(int row, int count, const QModelIndex& parent = {}) override;
  bool removeRows(int row, int count, const QModelIndex& parent = {}) override;

 signals:
  // Emitted after every successful structural or cell change.
  void gridEdited();

 private:
  void reparseAll();
  grids::Grid m_grid;
  std::vector<std::vector<QString>> m_problems;  // [row][column]
};

}  // namespace bifa::workbench
