#include "character_panel.h"

#include "bifa/brush/layout.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QTableWidget>
#include <QImage>
#include <QLabel>
#include <QPixmap>
#include <QListWidget>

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
  m_strokes = new QTableWidget(0, 5);
  m_strokes->setHorizontalHeaderLabels({tr("stroke"), tr("name (choose to state it)"), tr("p"), tr("alternatives"),
                                        tr("hand rules")});
  m_strokes->verticalHeader()->hide();
  m_strokes->horizontalHeader()->setStretchLastSection(true);
  m_strokes->setColumnWidth(0, 50);
  m_strokes->setColumnWidth(1, 210);
  m_strokes->setColumnWidth(2, 50);
  m_strokes->setColumnWidth(3, 300);
  m_strokes->setMaximumHeight(170);
  m_strokes->setEditTriggers(QAbstractItemView::NoEditTriggers);
  grid->addWidget(m_strokes, 2, 0, 1, 3);
  m_legend = new QListWidget;
  m_legend->setMaximumHeight(130);
  m_legend->setToolTip(tr("Click a segment to select its rule in the grid"));
  connect(m_legend, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    const QString rule = item->data(Qt::UserRole).toString();
    if (!rule.isEmpty()) emit ruleChosen(rule.section('+', 0, 0));
  });
  grid->addWidget(m_legend, 3, 0, 1, 3);
}

void CharacterPanel::showStrokes(const pipeline::StyledCharacter& styled) {
  m_strokes->setRowCount(int(styled.strokes.size()));
  for (int i = 0; i < int(styled.strokes.size()); ++i) {
    const engine::StrokeResult& r = styled.strokes[std::size_t(i)];
    const auto text = [](engine::StrokeClass c) { return QString::fromUtf8(engine::name(c).data(), int(engine::name(c).size())); };
    const bool learned = r.alternatives[0].probability > 0;
    const bool unsure = r.valid && r.namedBy == engine::NamedBy::Learned &&
                        (r.confidence < kUnsure || r.ruleName != r.name);
    auto* number = new QTableWidgetItem(QString::number(i + 1));
    m_strokes->setItem(i, 0, number);
    // The name: the namer's, or the stated one. The list offers the
    // alternatives first, then every other name.
    auto* names = new QComboBox;
    if (!r.valid) {
      names->addItem(tr("(rejected)"));
      names->setEnabled(false);
    } else {
      const engine::StrokeClass own = learned ? r.alternatives[0].name : r.ruleName;
      names->addItem(r.namedBy == engine::NamedBy::Stated ? tr("%1 (namer)").arg(text(own))
                                                           : tr("%1 (namer)").arg(text(r.name)),
                     -1);
      std::vector<engine::StrokeClass> order;
      if (learned)
        for (const engine::NameAlternative& a : r.alternatives) order.push_back(a.name);
      order.push_back(r.ruleName);
      for (int c = 0; c < engine::kStrokeClassCount; ++c) order.push_back(engine::StrokeClass(c));
      std::vector<bool> listed(engine::kStrokeClassCount, false);
      for (engine::StrokeClass c : order) {
        if (listed[std::size_t(c)]) continue;
        listed[std::size_t(c)] = true;
        names->addItem(tr("%1 (stated)").arg(text(c)), int(c));
      }
      if (r.namedBy == engine::NamedBy::Stated) names->setCurrentIndex(names->findData(int(r.name)));
      connect(names, &QComboBox::activated, this,
              [this, i, names](int index) { emit strokeNameStated(i, names->itemData(index).toInt()); });
    }
    m_strokes->setCellWidget(i, 1, names);
    m_strokes->setItem(i, 2, new QTableWidgetItem(r.valid ? QString::number(r.confidence, 'f', 2) : QString()));
    QStringList alts;
    if (learned)
      for (const engine::NameAlternative& a : r.alternatives)
        alts << QStringLiteral("%1 %2").arg(text(a.name)).arg(double(a.probability), 0, 'f', 2);
    m_strokes->setItem(i, 3, new QTableWidgetItem(alts.join(QStringLiteral(" · "))));
    m_strokes->setItem(i, 4, new QTableWidgetItem(r.valid ? text(r.ruleName) + (r.ruleName != r.name ? tr(" (disagrees)") : QString())
                                                          : QString()));
    const QString why = unsure ? tr("unsure: the namer gave %1 at p = %2%3; choose the name to state it")
                                     .arg(text(r.name))
                                     .arg(r.confidence, 0, 'f', 2)
                                     .arg(r.ruleName != r.name ? tr(", and the hand rules say %1").arg(text(r.ruleName)) : QString())
                               : QString();
    for (int c = 0; c < 5; ++c)
      if (QTableWidgetItem* item = m_strokes->item(i, c)) {
        item->setToolTip(why);
        if (unsure) item->setBackground(QColor(255, 236, 179));
      }
  }
}

void CharacterPanel::show(const geometry::GreyImage& copybook, const engine::CharacterTraces& traces,
                          const pipeline::StyledCharacter& styled, const geometry::GreyImage& result,
                          const Diagnostics& diagnostics) {
  m_legend->clear();
  for (std::size_t k = 0; k < styled.segments.size(); ++k) {
    const pipeline::StyledSegment& seg = styled.segments[k];
    auto* item = new QListWidgetItem(
        QStringLiteral("%1. stroke %2  %3 → %4  %5%6")
            .arg(k + 1)
            .arg(seg.stroke + 1)
            .arg(QString::fromStdString(seg.type))
            .arg(seg.fallback ? tr("(no style: %1 drawn)").arg(QString::fromStdString(seg.style))
                              : QString::fromStdString(seg.style))
            .arg(seg.rule.empty() ? QString() : tr("rules %1").arg(QString::fromStdString(seg.rule)))
            .arg(seg.statedName ? tr("  (named by hand)") : QString()));
    item->setData(Qt::UserRole, QString::fromStdString(seg.rule));
    m_legend->addItem(item);
  }
  for (const Diagnostic& d : diagnostics) m_legend->addItem(QString::fromStdString(format(d)));
  std::vector<geometry::Polyline> lines;
  for (const engine::Trajectory& t : traces.strokes) lines.push_back(t.points);
  m_resultImage = result;
  m_copybook->setPixmap(copybook.width > 0 ? QPixmap::fromImage(toQImage(copybook)) : QPixmap());
  m_result->setPixmap(QPixmap::fromImage(toQImage(m_resultImage)));
  m_trajectories->setPixmap(QPixmap::fromImage(toQImage(brush::drawTrajectories(lines, 400))));
  showStrokes(styled);
}

}  // namespace bifa::workbench
