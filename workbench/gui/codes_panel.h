#pragma once
// The code editor (issue 19): the pack's style codes as a table, one row a
// code, with its phase-1 INPUT, short name, description, example, the grid
// rows that conclude it and whether the brush has its profile. The panel
// holds no list of its own: the window shows its state here and turns the
// buttons and cell edits into undoable commands (MainWindow::addCode,
// renameCode, retireCode, editCode), so every change is on the grid's undo
// stack.
#include "bifa/brush/profile.h"
#include "bifa/codes/style_code_list.h"
#include "bifa/grids/grid.h"

#include <QWidget>

class QLabel;
class QPushButton;
class QTableWidget;

namespace bifa::workbench {

class CodesPanel : public QWidget {
  Q_OBJECT

 public:
  // The table's columns.
  enum Column { kCode, kInput, kName, kRows, kProfile, kDescription, kExample, kColumnCount };

  explicit CodesPanel(QWidget* parent = nullptr);

  // Shows `codes` with, per code, the rows of `grid` that conclude it and
  // whether `profiles` has its own profile. Keeps the selected code.
  void show(const codes::StyleCodeList& codes, const grids::Grid& grid, const brush::ProfileSet& profiles);
  // The selected code, or "".
  [[nodiscard]] QString currentCode() const;
  // Selects `code` (false if it is not listed).
  bool selectCode(const QString& code);
  QTableWidget* table() const { return m_table; }

 signals:
  void addRequested();
  void renameRequested(const QString& code);
  void retireRequested(const QString& code);
  // A NAME, DESCRIPTION or EXAMPLE cell edited in place.
  void fieldEdited(const QString& code, int column, const QString& text);

 private:
  QTableWidget* m_table;
  QLabel* m_summary;
  QPushButton* m_rename;
  QPushButton* m_retire;
  bool m_filling = false;
};

}  // namespace bifa::workbench
