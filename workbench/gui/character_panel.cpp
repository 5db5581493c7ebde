#include "character_panel.h"

#include "bifa/brush/layout.h"

#include <QGridLayout>
#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QPlainTextEdit>

namespace bifa::workbench {

QImage toQImage(const geometry::GreyImage& image) {
  QImage out(image.width, image.height, QImage::Format_Grayscale8);
  for (int y = 0; y < image.height; ++y) {
    uchar* line = out.scanLine(y);
    for (int x = 0; x < image.width; ++x) line[x] = uchar(255 - image.at(x, y));
  }
  return out;
}

namespace {

QLabel* pane(const QString& title, QGridLayout* grid, int column) {
  auto* caption = new QLabel(title);
  caption->setAlignment(Qt::AlignCenter);
  auto* image = new QLabel;
  image->setFixedSize(300, 300);
  image->setScaledContents(true);
  image->setFrameShape(QFrame::Box);
  grid->addWidget(caption, 0, column);
  grid->addWidget(image, 1, column);
  return image;
}

}  // namespace

CharacterPanel::CharacterPanel(QWidget* parent) : QWidget(parent) {
  auto* grid = new QGridLayout(this);
  m_copybook = pane(tr("Copybook"), grid, 0);
  m_result = pane(tr("Result"), grid, 1);
  m_trajectories = pane(tr("Trajectories"), grid, 2);
  m_legend = new QPlainTextEdit;
  m_legend->setReadOnly(true);
  m_legend->setMaximumHeight(140);
  grid->addWidget(m_legend, 2, 0, 1, 3);
}

pipeline::StyledCharacter CharacterPanel::show(const geometry::GreyImage& copybook, const engine::CharacterTraces& traces,
                                               pipeline::Pipeline& pipeline) {
  pipeline::StyledCharacter styled = pipeline.style(traces);
  const pipeline::Rendered rendered =
      pipeline::renderStyled(styled, pipeline.styleInfo().profiles, 400, /*withSvg=*/false);
  QStringList legend;
  for (std::size_t k = 0; k < styled.segments.size(); ++k) {
    const pipeline::StyledSegment& seg = styled.segments[k];
    legend << QStringLiteral("%1. stroke %2  %3 → %4  %5%6")
                  .arg(k + 1)
                  .arg(seg.stroke + 1)
                  .arg(QString::fromStdString(seg.type))
                  .arg(seg.fallback ? tr("(no style: %1 drawn)").arg(QString::fromStdString(seg.style))
                                    : QString::fromStdString(seg.style))
                  .arg(seg.rule.empty() ? QString() : tr("rules %1").arg(QString::fromStdString(seg.rule)))
                  .arg(seg.statedName ? tr("  (named by hand)") : QString());
  }
  for (const Diagnostic& d : styled.diagnostics) legend << QString::fromStdString(format(d));
  for (const Diagnostic& d : rendered.diagnostics) legend << QString::fromStdString(format(d));
  std::vector<geometry::Polyline> lines;
  for (const engine::Trajectory& t : traces.strokes) lines.push_back(t.points);
  m_resultImage = rendered.image;
  m_copybook->setPixmap(copybook.width > 0 ? QPixmap::fromImage(toQImage(copybook)) : QPixmap());
  m_result->setPixmap(QPixmap::fromImage(toQImage(m_resultImage)));
  m_trajectories->setPixmap(QPixmap::fromImage(toQImage(brush::drawTrajectories(lines, 400))));
  m_legend->setPlainText(legend.join('\n'));
  return styled;
}

}  // namespace bifa::workbench
