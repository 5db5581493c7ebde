#pragma once
// The charts (Qt Charts; issue 14, "Validation"): firings per rule, coverage
// per stroke type (one style, none, several) and the styles each stroke type
// takes across the corpus, from the corpus report; and the styles of the
// character shown.
#include "bifa/pipeline/pipeline.h"
#include "bifa/workbench/corpus_report.h"

#include <QWidget>

class QChartView;
class QTabWidget;

namespace bifa::workbench {

class ChartsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ChartsPanel(QWidget* parent = nullptr);

  void showCorpus(const CorpusReport& report);
  void showCharacter(const pipeline::StyledCharacter& styled, const QString& text);
  // Tabs: 0 firings, 1 coverage, 2 styles per type, 3 this character.
  void showTab(int tab);
  // The number of bars (categories) in each chart, for the tests.
  [[nodiscard]] int categories(int tab) const;

 private:
  QTabWidget* m_tabs;
  QChartView* m_firings;
  QChartView* m_coverage;
  QChartView* m_styles;
  QChartView* m_character;
};

}  // namespace bifa::workbench
