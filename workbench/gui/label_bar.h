#pragma once
// The label bar (issue 19, "The workbench labels from the gallery and the
// result pane with one click or key per code"): for the segment chosen, one
// button per style code its INPUT may take (workbench::labelCodesFor), keys
// 1 ... 9 for them in order and Delete to clear, the segment's label if it
// has one, and how many segments the project has labelled. It holds no
// labels itself: it emits labelChosen and the window pushes the undoable
// command.
#include "bifa/codes/style_code_list.h"
#include "bifa/engine/codes.h"

#include <QWidget>

#include <vector>

class QHBoxLayout;
class QLabel;
class QToolButton;

namespace bifa::workbench {

class LabelBar : public QWidget {
  Q_OBJECT

 public:
  explicit LabelBar(QWidget* parent = nullptr);

  // The segment the buttons label: its name ("永#3"), its phase-1 code and
  // its current label ("" = none).
  void setTarget(const QString& segment, engine::SegmentCode input, const QString& current,
                 const codes::StyleCodeList& codes);
  void clearTarget(const QString& hint);
  // "N labelled" on the right.
  void setCount(int labelled);
  // Keys 1 ... 9 and Delete act while focus is inside `scope` (its dock).
  void installShortcuts(QWidget* scope);

  [[nodiscard]] bool hasTarget() const { return !m_segment.isEmpty(); }
  [[nodiscard]] const QString& segment() const { return m_segment; }
  [[nodiscard]] QStringList codes() const;  // the buttons' codes, in key order

 signals:
  // A code was chosen for the target segment; "" = clear its label.
  void labelChosen(const QString& code);

 private:
  void choose(int key);  // 1-based key; 0 = clear
  void dropButtons();
  QLabel* m_what;
  QHBoxLayout* m_buttons;
  QToolButton* m_clear;
  QLabel* m_count;
  std::vector<QToolButton*> m_codeButtons;
  QString m_segment;
};

}  // namespace bifa::workbench
