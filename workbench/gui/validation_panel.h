#pragma once
// Validation (issue 14): the findings of the grid — overlaps and gaps first,
// ranked by the corpus strokes they touch once the corpus report is in —
// and the cells that do not parse. Selecting a finding asks for its rows to
// be selected and for its picture: the witness drawn as a stroke in each
// style in dispute, beside a real corpus example. Fix proposals apply as
// one undoable command (the window does that).
#include "bifa/validation/validate.h"
#include "bifa/workbench/corpus_report.h"

#include <QWidget>

class QLabel;
class QListWidget;

namespace bifa::workbench {

class ValidationPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ValidationPanel(QWidget* parent = nullptr);

  // Shows `report`'s findings, then one line per cell problem (row id,
  // column, text). Each item carries its rule ids (Qt::UserRole).
  struct CellProblem {
    QString rowId, column, text;
  };
  void showReport(const validation::ValidationReport& report, const std::vector<CellProblem>& problems);
  [[nodiscard]] const validation::ValidationReport& report() const { return m_report; }
  // The finding selected, or -1 (a cell problem or nothing).
  [[nodiscard]] int currentFinding() const;
  // Selects the first finding that names row `rowId`; false if none does.
  bool selectFindingOf(const QString& rowId);
  void showPicture(const FindingPicture& picture);
  [[nodiscard]] QImage picture() const;
  QListWidget* list() const { return m_list; }

 signals:
  void findingSelected(int finding);
  void rowsSelected(const QStringList& rowIds);
  void fixRequested(bool selectedOnly);

 private:
  QListWidget* m_list;
  QLabel* m_picture;
  QLabel* m_caption;
  validation::ValidationReport m_report;
};

}  // namespace bifa::workbench
