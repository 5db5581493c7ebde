#include "character_panel.h"

#include "bifa/brush/layout.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHeaderView>
#include <QTableWidget>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPixmap>
#include <QTextBrowser>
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
  image->setMouseTracking(true);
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
  m_strokes->setMaximumHeight(150);
  m_strokes->setEditTriggers(QAbstractItemView::NoEditTriggers);
  grid->addWidget(m_strokes, 2, 0, 1, 3);
  m_legend = new QListWidget;
  m_legend->setToolTip(tr("Click a segment to explain it and select its rule in the grid"));
  m_legend->setMouseTracking(true);
  connect(m_legend, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) { chooseSegment(m_legend->row(item)); });
  connect(m_legend, &QListWidget::itemEntered, this, [this](QListWidgetItem* item) {
    const int k = m_legend->row(item);
    highlight(k < int(m_segments.size()) ? k : -1);
  });
  m_details = new QTextBrowser;
  m_details->setPlaceholderText(tr("Click a segment, here or in a pane, to see its attributes, the rule that fired with "
                                   "each cell and the value that met it, and the near misses."));
  auto* below = new QHBoxLayout;
  below->addWidget(m_legend, 2);
  below->addWidget(m_details, 3);
  grid->addLayout(below, 3, 0, 1, 3);
  grid->setRowStretch(3, 1);
  for (QLabel* label : {m_copybook, m_result, m_trajectories}) label->installEventFilter(this);
}

bool CharacterPanel::eventFilter(QObject* watched, QEvent* event) {
  auto* label = qobject_cast<QLabel*>(watched);
  if (label && (event->type() == QEvent::MouseMove || event->type() == QEvent::MouseButtonPress)) {
    const QPointF p = static_cast<QMouseEvent*>(event)->position();
    const double scale = 400.0 / std::max(1, label->width());
    const int k = segmentAt({p.x() * scale, p.y() * scale});
    if (event->type() == QEvent::MouseMove) highlight(k);
    else if (k >= 0) chooseSegment(k);
  } else if (label && event->type() == QEvent::Leave) {
    highlight(-1);
  }
  return QWidget::eventFilter(watched, event);
}

int CharacterPanel::segmentAt(geometry::Point at, double reach) const {
  int best = -1;
  double nearest = reach;
  for (int k = 0; k < int(m_segments.size()); ++k) {
    const double d = geometry::distanceToPolyline(at, m_segments[std::size_t(k)].points);
    if (d <= nearest) {
      nearest = d;
      best = k;
    }
  }
  return best;
}

void CharacterPanel::highlight(int k) {
  if (k >= int(m_segments.size())) k = -1;
  if (k == m_highlight) return;
  m_highlight = k;
  drawPanes();
}

QImage CharacterPanel::paneImage(int pane) const {
  const QImage& base = pane == 0 ? m_copybookImage : pane == 1 ? m_resultQImage : m_trajectoryImage;
  QImage image = base.isNull() ? QImage(400, 400, QImage::Format_RGB32) : base.convertToFormat(QImage::Format_RGB32);
  if (base.isNull()) image.fill(Qt::white);
  if (m_highlight < 0) return image;
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(220, 40, 40, 210), 5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  QPainterPath path;
  const geometry::Polyline& points = m_segments[std::size_t(m_highlight)].points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0) path.moveTo(points[i].x, points[i].y);
    else path.lineTo(points[i].x, points[i].y);
  }
  painter.drawPath(path);
  return image;
}

void CharacterPanel::drawPanes() {
  m_copybook->setPixmap(QPixmap::fromImage(paneImage(0)));
  m_result->setPixmap(QPixmap::fromImage(paneImage(1)));
  m_trajectories->setPixmap(QPixmap::fromImage(paneImage(2)));
  if (m_highlight >= 0 && m_highlight < m_legend->count()) m_legend->setCurrentRow(m_highlight);
}

namespace {

QString attributeText(const engine::SegmentAttributes& a) {
  QStringList parts;
  for (const engine::AttributeSpec& spec : engine::kAttributeSchema) {
    const QString name = QString::fromUtf8(spec.name.data(), qsizetype(spec.name.size()));
    QString value;
    if (spec.type == engine::AttrType::Real) value = QString::number(a.number(spec.id), 'f', 1);
    else if (spec.type == engine::AttrType::Integer) value = QString::number(int(a.number(spec.id)));
    else value = QString::fromStdString(a.symbol(spec.id));
    parts << QStringLiteral("%1 %2").arg(name, value);
  }
  return parts.join(QStringLiteral(" · "));
}

// A value as the expert reads it: reals to 0.1 px, symbols as they are.
QString valueText(const std::string& value) {
  bool number = false;
  const double v = QString::fromStdString(value).toDouble(&number);
  return number && value.find('.') != std::string::npos ? QString::number(v, 'f', 1) : QString::fromStdString(value);
}

QString cellText(const grids::CellExplanation& c) {
  const std::string_view name = engine::spec(c.attribute).name;
  return QStringLiteral("%1 %2 %3 %4%5")
      .arg(c.holds ? QStringLiteral("✓") : QStringLiteral("✗"))
      .arg(QString::fromUtf8(name.data(), qsizetype(name.size())))
      .arg(QString::fromStdString(c.condition))
      .arg(valueText(c.value))
      .arg(c.related.empty() ? QString() : QStringLiteral(" (%1)").arg(QString::fromStdString(c.related)));
}

}  // namespace

void CharacterPanel::chooseSegment(int k) {
  if (k < 0 || k >= int(m_segments.size())) return;
  highlight(k);
  const pipeline::StyledSegment& seg = m_segments[std::size_t(k)];
  QStringList lines;
  lines << tr("Segment %1 — stroke %2, %3 → %4%5")
               .arg(k + 1)
               .arg(seg.stroke + 1)
               .arg(QString::fromStdString(seg.type), QString::fromStdString(seg.style))
               .arg(seg.fallback ? tr(" (no single style: its base code is drawn)") : QString());
  if (k < int(m_explanations.size())) {
    const SegmentExplanation& e = m_explanations[std::size_t(k)];
    lines << tr("Attributes: %1").arg(attributeText(e.attributes));
    if (e.fired.empty()) lines << tr("No rule fired.");
    for (const grids::RowExplanation& row : e.fired) {
      QStringList cells;
      for (const grids::CellExplanation& c : row.cells) cells << cellText(c);
      lines << tr("Fired %1 → %2: %3").arg(QString::fromStdString(row.ruleId), QString::fromStdString(row.style),
                                           cells.isEmpty() ? tr("(no condition)") : cells.join(QStringLiteral("; ")));
    }
    if (!e.nearMisses.empty()) lines << tr("Why not:");
    for (const grids::NearMiss& m : e.nearMisses)
      lines << tr("  %1 → %2: %3%4%5")
                   .arg(QString::fromStdString(m.ruleId), QString::fromStdString(m.style), cellText(m.firstFailure))
                   .arg(m.distance ? tr(", %1 away").arg(*m.distance, 0, 'f', 1) : QString())
                   .arg(m.failingCells > 1 ? tr(" (and %1 more cells fail)").arg(m.failingCells - 1) : QString());
  }
  m_details->setPlainText(lines.join('\n'));
  emit segmentChosen(k);
  if (!seg.rule.empty()) emit ruleChosen(QString::fromStdString(seg.rule).section('+', 0, 0));
}

QString CharacterPanel::whyNot(const QString& rowId) {
  const int k = m_highlight;
  if (k < 0 || k >= int(m_explanations.size())) return {};
  const SegmentExplanation& e = m_explanations[std::size_t(k)];
  const std::string id = rowId.toStdString();
  QString text;
  for (const grids::RowExplanation& row : e.fired)
    if (row.ruleId == id) text = tr("%1 fires on segment %2.").arg(rowId).arg(k + 1);
  for (const grids::NearMiss& m : e.nearMisses)
    if (m.ruleId == id)
      text = tr("Why not %1 → %2 for segment %3: %4%5%6")
                 .arg(rowId, QString::fromStdString(m.style))
                 .arg(k + 1)
                 .arg(cellText(m.firstFailure))
                 .arg(m.distance ? tr(", %1 away").arg(*m.distance, 0, 'f', 1) : QString())
                 .arg(m.failingCells > 1 ? tr(" (and %1 more cells fail)").arg(m.failingCells - 1) : QString());
  if (text.isEmpty())
    text = tr("%1 is a rule for another phase-1 code than segment %2's %3.")
               .arg(rowId)
               .arg(k + 1)
               .arg(QString::fromStdString(m_segments[std::size_t(k)].type));
  m_details->setPlainText(text + QStringLiteral("\n\n") + m_details->toPlainText());
  return text;
}

QString CharacterPanel::explanation() const { return m_details->toPlainText(); }

void CharacterPanel::showStrokes(const pipeline::StyledCharacter& styled) {
  m_strokes->setRowCount(int(styled.strokes.size()));
  for (int i = 0; i < int(styled.strokes.size()); ++i) {
    const engine::StrokeResult& r = styled.strokes[std::size_t(i)];
    const auto text = [](engine::StrokeClass c) { return QString::fromUtf8(engine::name(c).data(), int(engine::name(c).size())); };
    const bool learned = r.alternatives[0].probability > 0;
    // Unsure: the learned namer gave its name less than AnalyzerOptions::
    // unsure, the hand rules name it otherwise, or they broke its doubt. The
    // row is marked and the alternatives are offered first.
    const bool unsure = r.valid && (r.namedBy == engine::NamedBy::RulesTieBreak ||
                                    (r.namedBy == engine::NamedBy::Learned &&
                                     (r.confidence < engine::AnalyzerOptions{}.unsure || r.ruleName != r.name)));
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
                          const Refresh& refresh) {
  const pipeline::StyledCharacter& styled = *refresh.styled;
  const Diagnostics& diagnostics = refresh.diagnostics;
  const bool sameSegments = m_segments.size() == styled.segments.size();
  m_segments = styled.segments;
  m_explanations = refresh.explanations;
  if (!sameSegments) m_highlight = -1;
  m_details->clear();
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
    item->setData(Qt::UserRole + 1, item->text());
    m_legend->addItem(item);
  }
  for (const Diagnostic& d : diagnostics) m_legend->addItem(QString::fromStdString(format(d)));
  std::vector<geometry::Polyline> lines;
  for (const engine::Trajectory& t : traces.strokes) lines.push_back(t.points);
  m_resultImage = refresh.result;
  m_copybookImage = copybook.width > 0 ? toQImage(copybook) : QImage();
  m_resultQImage = toQImage(m_resultImage);
  m_trajectoryImage = toQImage(brush::drawTrajectories(lines, 400));
  drawPanes();
  showStrokes(styled);
  applyLabels();
}

void CharacterPanel::setLabels(std::vector<QString> labels) {
  m_labels = std::move(labels);
  applyLabels();
}

void CharacterPanel::applyLabels() {
  for (int k = 0; k < int(m_segments.size()) && k < m_legend->count(); ++k) {
    QListWidgetItem* item = m_legend->item(k);
    const QString label = k < int(m_labels.size()) ? m_labels[std::size_t(k)] : QString();
    const QString base = item->data(Qt::UserRole + 1).toString();
    item->setText(label.isEmpty() ? base : tr("✓ %1   labelled %2").arg(base, label));
    item->setForeground(label.isEmpty() ? QBrush() : QBrush(QColor(20, 120, 40)));
  }
}

}  // namespace bifa::workbench
