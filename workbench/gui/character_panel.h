#pragma once
// The three panes of seed 000 Figure 5.1 for one character: the copybook
// glyph, the synthesised result, and the traced trajectories, with each
// segment's style code and fired rule listed under them.
#include "bifa/pipeline/pipeline.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;

namespace bifa::workbench {

class CharacterPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CharacterPanel(QWidget* parent = nullptr);

  // Shows one character. `copybook` may be empty (no glyph); `traces` are in
  // the 400 frame. The result is the pipeline's, drawn as `bifa render`
  // draws it (pipeline::Pipeline::style, then pipeline::renderStyled at
  // 400 px): the same pixels. Returns the styled character for the
  // caller's charts.
  pipeline::StyledCharacter show(const geometry::GreyImage& copybook, const engine::CharacterTraces& traces,
                                 pipeline::Pipeline& pipeline);
  // The result pane's image as last shown (400 x 400 ink); empty before.
  const geometry::GreyImage& resultImage() const { return m_resultImage; }

 private:
  geometry::GreyImage m_resultImage;
  QLabel* m_copybook;
  QLabel* m_result;
  QLabel* m_trajectories;
  QPlainTextEdit* m_legend;
};

// Grey ink (255 = black) to a white-paper QImage.
class QImage toQImage(const geometry::GreyImage& image);

}  // namespace bifa::workbench
