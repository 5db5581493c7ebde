#pragma once
// The ask queue (issue 19, "Active learning: the workbench shows them as a
// queue for the expert to label next"): the unlabelled TRAIN corpus
// segments whose label would most change the rows induced from the
// project's labels (workbench::askQueue, on the worker thread), best first,
// each with the proposal's guess and why it is asked. Choosing one shows its
// character in the result pane; the label bar under the list (keys 1 ... 9)
// labels it and moves to the next. The window asks again after every label.
#include "bifa/workbench/labelling.h"

#include <QWidget>

class QLabel;
class QListWidget;

namespace bifa::workbench {

class LabelBar;

class AskPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AskPanel(QWidget* parent = nullptr);

  void show(const AskQueue& queue);
  void showPending();
  [[nodiscard]] int count() const;
  // The item at `row` (nullptr outside the list).
  [[nodiscard]] const AskItem* item(int row) const;
  [[nodiscard]] int currentRow() const;
  void setCurrentRow(int row);
  [[nodiscard]] QString headline() const;
  [[nodiscard]] LabelBar* labelBar() const { return m_bar; }
  [[nodiscard]] QListWidget* list() const { return m_list; }

 signals:
  // The expert moved to item `row` (its segment is the label bar's target).
  void itemChosen(int row);
  // The expert wants to see item `row` in the result pane (double-click, Enter).
  void itemOpened(int row);

 private:
  QLabel* m_headline;
  QListWidget* m_list;
  LabelBar* m_bar;
  std::vector<AskItem> m_items;
};

}  // namespace bifa::workbench
