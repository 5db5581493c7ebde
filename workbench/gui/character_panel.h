#pragma once
// The three panes of seed 000 Figure 5.1 for one character: the copybook
// glyph, the synthesised result, and the traced trajectories. Under them,
// phase 1's name of every stroke with its probability, the learned namer's
// alternatives and the hand rules' name, where the expert can state a
// stroke's name (issue 12); then each segment's style code and fired rule,
// and for the segment chosen, its attributes, each fired rule's cells with
// the values that met them, and the near misses (issue 14, "Result and
// explanation"). Hovering a segment in any pane highlights it in all three;
// clicking it (or its line) selects its rule in the grid.
#include "bifa/pipeline/pipeline.h"
#include "bifa/workbench/edit_session.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QTableWidget;
class QTextBrowser;

namespace bifa::workbench {

class CharacterPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CharacterPanel(QWidget* parent = nullptr);

  // Shows one character as the pipeline styled and rendered it
  // (EditSession::refresh: pipeline::Pipeline::style, then
  // pipeline::renderStyled at 400 px, as `bifa render` draws it).
  // `copybook` may be empty (no glyph); `traces` are in the 400 frame.
  // Precondition: refresh.styled is set.
  void show(const geometry::GreyImage& copybook, const engine::CharacterTraces& traces, const Refresh& refresh);
  // Highlights segment `k` in the three panes (-1: none).
  void highlight(int k);
  // Highlights segment `k`, explains it, and emits ruleChosen for its rule.
  void chooseSegment(int k);
  [[nodiscard]] int highlighted() const { return m_highlight; }
  // The segment nearest to `at` (400 frame) within `reach` px, or -1.
  [[nodiscard]] int segmentAt(geometry::Point at, double reach = 12) const;
  // Why row `rowId` does (or does not) fire on the segment chosen: its
  // failing cell and distance, from the segment's near misses; empty when
  // no segment is chosen. Shown in the explanation pane as well.
  QString whyNot(const QString& rowId);
  // Each segment's label ("" = none), shown as a tick in its line (issue 19).
  void setLabels(std::vector<QString> labels);
  // The segments as styled, and their explanations (attributes), as shown.
  [[nodiscard]] const std::vector<pipeline::StyledSegment>& segments() const { return m_segments; }
  [[nodiscard]] const std::vector<SegmentExplanation>& explanations() const { return m_explanations; }
  // The explanation shown (plain text).
  [[nodiscard]] QString explanation() const;
  // The three panes as shown (with any highlight), 400 x 400 each.
  [[nodiscard]] QImage paneImage(int pane) const;
  // The result pane's image as last shown (400 x 400 ink); empty before.
  const geometry::GreyImage& resultImage() const { return m_resultImage; }

 signals:
  // The expert stated stroke `stroke`'s name (an engine::StrokeClass), or
  // gave it back to the namer (`strokeClass` < 0).
  void strokeNameStated(int stroke, int strokeClass);
  // The user chose a segment's line: its rule (the first, if several fired).
  void ruleChosen(const QString& rowId);
  // The user chose segment `k` (0-based): the label bar's target.
  void segmentChosen(int k);

 private:
  void showStrokes(const pipeline::StyledCharacter& styled);
  void applyLabels();
  void drawPanes();
  bool eventFilter(QObject* watched, QEvent* event) override;
  QTableWidget* m_strokes;
  geometry::GreyImage m_resultImage;
  QLabel* m_copybook;
  QLabel* m_result;
  QLabel* m_trajectories;
  QListWidget* m_legend;  // one line per segment: its type, style and rule
  QTextBrowser* m_details;
  QImage m_copybookImage, m_resultQImage, m_trajectoryImage;
  std::vector<pipeline::StyledSegment> m_segments;
  std::vector<SegmentExplanation> m_explanations;
  std::vector<QString> m_labels;
  int m_highlight = -1;
};

// Grey ink (255 = black) to a white-paper QImage.
class QImage toQImage(const geometry::GreyImage& image);

}  // namespace bifa::workbench
