#pragma once
// The log: every diagnostic since the project was opened, newest last, as
// seed 000 Figure 5.1's inference log, filterable by severity.
#include "bifa/geometry/diagnostic.h"

#include <QWidget>

class QComboBox;
class QTableWidget;

namespace bifa::workbench {

class LogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit LogPanel(QWidget* parent = nullptr);

  // Appends `diagnostics`, each with the time and `source` (e.g. "compile").
  void add(const Diagnostics& diagnostics, const QString& source);
  // Shows only entries at `least` or worse.
  void setMinimumSeverity(Severity least);
  [[nodiscard]] int entryCount() const;
  [[nodiscard]] int visibleCount() const;

 private:
  void applyFilter();
  QComboBox* m_filter;
  QTableWidget* m_table;
  std::vector<Severity> m_severities;  // per row
};

}  // namespace bifa::workbench
