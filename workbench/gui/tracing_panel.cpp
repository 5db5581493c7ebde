#include "tracing_panel.h"

#include "character_panel.h"

#include "bifa/brush/copybook.h"
#include "bifa/engine/traces_io.h"
#include "bifa/geometry/file_io.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QTabletEvent>
#include <QVBoxLayout>

namespace bifa::workbench {

// The 400 x 400 drawing surface: widget pixels are the traces' 400 frame.
class TraceCanvas : public QWidget {
 public:
  explicit TraceCanvas(TracingPanel* panel) : m_panel(panel) {
    setFixedSize(400, 400);
    setAttribute(Qt::WA_TabletTracking, false);
    setCursor(Qt::CrossCursor);
  }
  void setCopybook(QImage image) {
    m_copybook = std::move(image);
    update();
  }
  void setGuide(brush::Guide guide) {
    m_guide = guide;
    update();
  }
  void setCopybookVisible(bool visible) {
    m_showCopybook = visible;
    update();
  }

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override { begin(e->position(), std::nullopt); }
  void mouseMoveEvent(QMouseEvent* e) override {
    if (e->buttons() & Qt::LeftButton) extend(e->position(), std::nullopt);
  }
  void mouseReleaseEvent(QMouseEvent*) override { finish(); }
  // A tablet's events come first; accepting them stops Qt from making the
  // mouse events it would synthesise, so the pressure is not lost.
  void tabletEvent(QTabletEvent* e) override {
    if (e->type() == QEvent::TabletPress) begin(e->position(), e->pressure());
    else if (e->type() == QEvent::TabletMove && m_drawing) extend(e->position(), e->pressure());
    else if (e->type() == QEvent::TabletRelease) finish();
    e->accept();
  }

 private:
  void begin(QPointF at, std::optional<double> pressure) {
    m_drawing = true;
    m_points = {{at.x(), at.y()}};
    m_pressure.clear();
    if (pressure) m_pressure.push_back(*pressure);
    update();
  }
  void extend(QPointF at, std::optional<double> pressure) {
    if (!m_drawing) return;
    m_points.push_back({std::clamp(at.x(), 0.0, 400.0), std::clamp(at.y(), 0.0, 400.0)});
    if (pressure && m_pressure.size() + 1 == m_points.size()) m_pressure.push_back(*pressure);
    update();
  }
  void finish() {
    if (!m_drawing) return;
    m_drawing = false;
    if (m_pressure.size() != m_points.size()) m_pressure.clear();
    m_panel->addStroke(std::move(m_points), std::move(m_pressure));
    m_points.clear();
    m_pressure.clear();
    update();
  }
  TracingPanel* m_panel;
  QImage m_copybook;
  brush::Guide m_guide = brush::Guide::Mi;
  bool m_showCopybook = true;
  bool m_drawing = false;
  geometry::Polyline m_points;
  std::vector<double> m_pressure;
};

namespace {

void drawGuide(QPainter& p, brush::Guide guide) {
  if (guide == brush::Guide::None) return;
  p.setPen(QPen(QColor(200, 120, 120), 1.5));
  p.drawRect(QRectF(1, 1, 398, 398));
  QPen thin(QColor(220, 150, 150), 1, Qt::DashLine);
  p.setPen(thin);
  if (guide == brush::Guide::Jiu) {
    for (double t : {400.0 / 3, 800.0 / 3}) {
      p.drawLine(QPointF(t, 0), QPointF(t, 400));
      p.drawLine(QPointF(0, t), QPointF(400, t));
    }
    return;
  }
  p.drawLine(QPointF(200, 0), QPointF(200, 400));
  p.drawLine(QPointF(0, 200), QPointF(400, 200));
  if (guide == brush::Guide::Mi) {
    p.drawLine(QPointF(0, 0), QPointF(400, 400));
    p.drawLine(QPointF(400, 0), QPointF(0, 400));
  }
}

QPainterPath pathOf(const geometry::Polyline& points) {
  QPainterPath path;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i == 0) path.moveTo(points[i].x, points[i].y);
    else path.lineTo(points[i].x, points[i].y);
  }
  return path;
}

}  // namespace

void TraceCanvas::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), Qt::white);
  if (m_showCopybook && !m_copybook.isNull()) {
    p.setOpacity(0.35);
    p.drawImage(QRect(0, 0, 400, 400), m_copybook);
    p.setOpacity(1.0);
  }
  drawGuide(p, m_guide);
  p.setRenderHint(QPainter::Antialiasing);
  const std::vector<engine::Trajectory>& strokes = m_panel->traces().strokes;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    const geometry::Polyline& line = strokes[i].points;
    if (line.empty()) continue;
    p.setPen(QPen(QColor(30, 60, 160), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPath(pathOf(line));
    p.setBrush(QColor(30, 60, 160));
    p.drawEllipse(QPointF(line.front().x, line.front().y), 3.5, 3.5);
    p.setBrush(Qt::NoBrush);
    p.setPen(QColor(200, 40, 40));
    p.drawText(QPointF(line.front().x + 6, line.front().y - 6), QString::number(i + 1));
  }
  if (m_drawing) {
    p.setPen(QPen(QColor(200, 40, 40), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    p.drawPath(pathOf(m_points));
  }
}

TracingPanel::TracingPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  m_canvas = new TraceCanvas(this);
  layout->addWidget(m_canvas, 0, Qt::AlignTop);
  auto* side = new QVBoxLayout;
  auto* guideRow = new QHBoxLayout;
  guideRow->addWidget(new QLabel(tr("Guide:")));
  m_guide = new QComboBox;
  m_guide->addItem(tr("米字格 (mi)"), int(brush::Guide::Mi));
  m_guide->addItem(tr("田字格 (tian)"), int(brush::Guide::Tian));
  m_guide->addItem(tr("九宮格 (jiu)"), int(brush::Guide::Jiu));
  m_guide->addItem(tr("none"), int(brush::Guide::None));
  guideRow->addWidget(m_guide);
  side->addLayout(guideRow);
  m_showCopybook = new QCheckBox(tr("Show the copybook"));
  m_showCopybook->setChecked(true);
  side->addWidget(m_showCopybook);
  side->addWidget(new QLabel(tr("Strokes, in writing order:")));
  m_strokes = new QListWidget;
  side->addWidget(m_strokes, 1);
  auto* edit = new QHBoxLayout;
  auto* up = new QPushButton(tr("Up"));
  auto* down = new QPushButton(tr("Down"));
  auto* remove = new QPushButton(tr("Delete"));
  auto* redraw = new QPushButton(tr("Redraw"));
  for (QPushButton* b : {up, down, remove, redraw}) edit->addWidget(b);
  side->addLayout(edit);
  auto* files = new QHBoxLayout;
  auto* open = new QPushButton(tr("Open traces…"));
  auto* save = new QPushButton(tr("Save traces…"));
  auto* scan = new QPushButton(tr("Load scan…"));
  auto* clear = new QPushButton(tr("Clear"));
  for (QPushButton* b : {open, save, scan, clear}) files->addWidget(b);
  side->addLayout(files);
  layout->addLayout(side, 1);

  connect(m_guide, &QComboBox::currentIndexChanged, this,
          [this] { m_canvas->setGuide(brush::Guide(m_guide->currentData().toInt())); });
  connect(m_showCopybook, &QCheckBox::toggled, this, [this](bool on) { m_canvas->setCopybookVisible(on); });
  connect(up, &QPushButton::clicked, this, [this] {
    const int r = m_strokes->currentRow();
    if (moveStroke(r, r - 1)) m_strokes->setCurrentRow(r - 1);
  });
  connect(down, &QPushButton::clicked, this, [this] {
    const int r = m_strokes->currentRow();
    if (moveStroke(r, r + 1)) m_strokes->setCurrentRow(r + 1);
  });
  connect(remove, &QPushButton::clicked, this, [this] { removeStroke(m_strokes->currentRow()); });
  connect(redraw, &QPushButton::clicked, this, [this] { redrawStroke(m_strokes->currentRow()); });
  connect(clear, &QPushButton::clicked, this, [this] {
    m_traces.strokes.clear();
    m_redraw = -1;
    changed();
  });
  const auto report = [this](const QString& title, const Diagnostics& d) {
    if (!hasErrors(d)) return;
    QStringList lines;
    for (const Diagnostic& x : d) lines << QString::fromStdString(format(x));
    QMessageBox::warning(this, title, lines.join('\n'));
  };
  connect(open, &QPushButton::clicked, this, [this, report] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open traces"), QString(), tr("Traces (*.json)"));
    if (!path.isEmpty()) report(tr("Open traces"), openTraces(path));
  });
  connect(save, &QPushButton::clicked, this, [this, report] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save traces"), QString(), tr("Traces (*.json)"));
    if (!path.isEmpty()) report(tr("Save traces"), saveTraces(path));
  });
  connect(scan, &QPushButton::clicked, this, [this, report] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load scan"), QString(), tr("Images (*.png *.jpg *.jpeg *.pgm)"));
    if (!path.isEmpty()) report(tr("Load scan"), loadScan(path));
  });
}

QWidget* TracingPanel::canvas() const { return m_canvas; }

void TracingPanel::setTraces(engine::CharacterTraces traces) {
  m_traces = std::move(traces);
  m_redraw = -1;
  refreshList();
  m_canvas->update();
}

void TracingPanel::setCopybook(const geometry::GreyImage& copybook) {
  m_copybook = copybook;
  m_canvas->setCopybook(copybook.width > 0 ? toQImage(copybook) : QImage());
}

void TracingPanel::setGuide(brush::Guide guide) {
  const int at = m_guide->findData(int(guide));
  if (at >= 0) m_guide->setCurrentIndex(at);
}

void TracingPanel::setCopybookVisible(bool visible) { m_showCopybook->setChecked(visible); }

void TracingPanel::addStroke(geometry::Polyline points, std::vector<double> pressure) {
  points = geometry::dedupe(points);
  if (points.size() < 2) return;
  if (pressure.size() != points.size()) pressure.clear();
  engine::Trajectory t;
  t.points = std::move(points);
  t.pressure = std::move(pressure);
  if (m_redraw >= 0 && m_redraw < int(m_traces.strokes.size())) m_traces.strokes[std::size_t(m_redraw)] = std::move(t);
  else m_traces.strokes.push_back(std::move(t));
  m_redraw = -1;
  changed();
}

bool TracingPanel::removeStroke(int index) {
  if (index < 0 || index >= int(m_traces.strokes.size())) return false;
  m_traces.strokes.erase(m_traces.strokes.begin() + index);
  m_redraw = -1;
  changed();
  return true;
}

bool TracingPanel::moveStroke(int from, int to) {
  const int n = int(m_traces.strokes.size());
  if (from < 0 || from >= n || to < 0 || to >= n || from == to) return false;
  engine::Trajectory t = std::move(m_traces.strokes[std::size_t(from)]);
  m_traces.strokes.erase(m_traces.strokes.begin() + from);
  m_traces.strokes.insert(m_traces.strokes.begin() + to, std::move(t));
  changed();
  return true;
}

void TracingPanel::redrawStroke(int index) {
  m_redraw = index >= 0 && index < int(m_traces.strokes.size()) ? index : -1;
  refreshList();
}

Diagnostics TracingPanel::openTraces(const QString& path) {
  engine::TracesLoad load = engine::readTraces(path.toStdString());
  if (load.ok() && load.document.characters.empty()) {
    Location where;
    where.file = path.toStdString();
    load.diagnostics.push_back({Severity::Error, "traces.empty", "the file holds no character", where});
  }
  if (!load.ok()) return load.diagnostics;
  setTraces(load.document.characters.front());
  emit tracesChanged(m_traces);
  return load.diagnostics;
}

Diagnostics TracingPanel::saveTraces(const QString& path) const {
  return geometry::writeFileAtomic(path.toStdString(), engine::writeTraces({m_traces}));
}

Diagnostics TracingPanel::loadScan(const QString& path) {
  geometry::GreyImage scan;
  Diagnostics d = brush::loadScan(path.toStdString(), scan, 400);
  if (hasErrors(d)) return d;
  setCopybook(scan);
  emit copybookChanged(m_copybook);
  return d;
}

void TracingPanel::changed() {
  refreshList();
  m_canvas->update();
  emit tracesChanged(m_traces);
}

void TracingPanel::refreshList() {
  const int current = m_strokes->currentRow();
  m_strokes->clear();
  for (std::size_t i = 0; i < m_traces.strokes.size(); ++i) {
    const engine::Trajectory& t = m_traces.strokes[i];
    QString text = tr("%1. %2 points, %3 px").arg(i + 1).arg(t.points.size()).arg(geometry::length(t.points), 0, 'f', 0);
    if (!t.pressure.empty()) text += tr(", pressure");
    if (int(i) == m_redraw) text += tr("  — the next stroke replaces it");
    m_strokes->addItem(text);
  }
  if (current >= 0 && current < m_strokes->count()) m_strokes->setCurrentRow(current);
}

}  // namespace bifa::workbench
