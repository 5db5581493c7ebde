#pragma once
// The three panes of seed 000 Figure 5.1 for one character: the copybook
// glyph, the synthesised result, and the traced trajectories, with each
// segment's style code and fired rule listed under them.
#include "bifa/brush/copybook.h"
#include "bifa/brush/profile.h"
#include "bifa/inference/inferencer.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;

namespace bifa::workbench {

class CharacterPanel : public QWidget {
  Q_OBJECT

 public:
  explicit CharacterPanel(QWidget* parent = nullptr);

  // Shows one character. `copybook` may be empty (no glyph); `traces` are in
  // the 400 frame; the inferencer and profiles decide the result. Returns
  // the styles per segment for the caller's charts.
  std::vector<inference::SegmentStyle> show(const geometry::GreyImage& copybook, const engine::CharacterTraces& traces,
                                            inference::Inferencer& inferencer, const brush::StylePack& profiles);

 private:
  QLabel* m_copybook;
  QLabel* m_result;
  QLabel* m_trajectories;
  QPlainTextEdit* m_legend;
};

// Grey ink (255 = black) to a white-paper QImage.
class QImage toQImage(const geometry::GreyImage& image);

}  // namespace bifa::workbench
