#include "character_panel.h"

#include "bifa/brush/layout.h"
#include "bifa/brush/render.h"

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

std::vector<inference::SegmentStyle> CharacterPanel::show(const geometry::GreyImage& copybook,
                                                          const engine::CharacterTraces& traces,
                                                          inference::Inferencer& inferencer,
                                                          const brush::StylePack& profiles) {
  const inference::CharacterInference result = inferencer.infer(traces);
  brush::CharacterInput input;
  input.meta.id = traces.id;
  QStringList legend;
  for (std::size_t k = 0; k < result.analysis.segments.size(); ++k) {
    const engine::Segment& seg = result.analysis.segments[k];
    const inference::SegmentStyle& st = result.segments[k];
    brush::StrokeInput s;
    s.trajectory = seg.points;
    s.meta.type = std::string(engine::name(seg.code));
    s.meta.style = st.style.value_or("");
    s.meta.rule = st.rules.empty() ? "" : st.rules.front();
    input.strokes.push_back(s);
    legend << QStringLiteral("%1. stroke %2  %3 → %4  %5")
                  .arg(k + 1)
                  .arg(seg.stroke + 1)
                  .arg(QString::fromStdString(s.meta.type))
                  .arg(st.style ? QString::fromStdString(*st.style) : tr("(no style)"))
                  .arg(QString::fromStdString(st.rules.empty() ? std::string() : "rules " + [&] {
                         std::string r;
                         for (const auto& id : st.rules) r += (r.empty() ? "" : " ") + id;
                         return r;
                       }()));
  }
  for (const Diagnostic& d : result.diagnostics) legend << QString::fromStdString(format(d));
  const brush::RasterResult raster = brush::renderRaster(input, profiles);
  std::vector<geometry::Polyline> lines;
  for (const engine::Trajectory& t : traces.strokes) lines.push_back(t.points);
  m_copybook->setPixmap(copybook.width > 0 ? QPixmap::fromImage(toQImage(copybook)) : QPixmap());
  m_result->setPixmap(QPixmap::fromImage(toQImage(raster.image)));
  m_trajectories->setPixmap(QPixmap::fromImage(toQImage(brush::drawTrajectories(lines, 400))));
  m_legend->setPlainText(legend.join('\n'));
  return result.segments;
}

}  // namespace bifa::workbench
