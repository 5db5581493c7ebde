#pragma once
// The three panes of seed 000 Figure 5.1 for one character: the copybook
// glyph, the synthesised result, and the traced trajectories. Under them,
// phase 1's name of every stroke with its probability, the learned namer's
// alternatives and the hand rules' name, where the expert can state a
// stroke's name (issue 12); then each segment's style code and fired rule.
#include "bifa/pipeline/pipeline.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QTableWidget;

namespace bifa::workbench {

class CharacterPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CharacterPanel(QWidget* parent = nullptr);

  // Shows one character as the pipeline styled and rendered it
  // (EditSession::refresh: pipeline::Pipeline::style, then
  // pipeline::renderStyled at 400 px, as `bifa render` draws it).
  // `copybook` may be empty (no glyph); `traces` are in the 400 frame;
  // `diagnostics` are listed under the segments.
  void show(const geometry::GreyImage& copybook, const engine::CharacterTraces& traces,
            const pipeline::StyledCharacter& styled, const geometry::GreyImage& result, const Diagnostics& diagnostics);
  // The result pane's image as last shown (400 x 400 ink); empty before.
  const geometry::GreyImage& resultImage() const { return m_resultImage; }

  // A stroke is unsure when the learned namer gave its name less than this
  // probability, or the hand rules name it otherwise: its row is marked and
  // its alternatives are offered first.
  static constexpr double kUnsure = 0.9;

 signals:
  // The expert stated stroke `stroke`'s name (an engine::StrokeClass), or
  // gave it back to the namer (`strokeClass` < 0).
  void strokeNameStated(int stroke, int strokeClass);
  // The user chose a segment's line: its rule (the first, if several fired).
  void ruleChosen(const QString& rowId);

 private:
  void showStrokes(const pipeline::StyledCharacter& styled);
  QTableWidget* m_strokes;
  geometry::GreyImage m_resultImage;
  QLabel* m_copybook;
  QLabel* m_result;
  QLabel* m_trajectories;
  QListWidget* m_legend;  // one line per segment: its type, style and rule
};

// Grey ink (255 = black) to a white-paper QImage.
class QImage toQImage(const geometry::GreyImage& image);

}  // namespace bifa::workbench
