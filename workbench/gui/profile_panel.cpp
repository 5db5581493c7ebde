#include "profile_panel.h"

#include "gallery_panel.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QScatterSeries>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace bifa::workbench {
namespace {

double fieldValue(const brush::ProfileRange& r, ProfileField f) {
  switch (f) {
    case ProfileField::Major: return r.major;
    case ProfileField::Minor: return r.minor;
    case ProfileField::Deviation: return r.deviation;
    case ProfileField::Angle: return r.angle;
  }
  return 0;
}

}  // namespace

ProfileChart::ProfileChart(const QString& title, std::vector<std::pair<ProfileField, QString>> fields, QWidget* parent)
    : QWidget(parent), m_fields(std::move(fields)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->setMargins(QMargins(2, 0, 2, 0));
  QFont small = chart->titleFont();
  small.setPointSizeF(9);
  chart->setTitleFont(small);
  m_x = new QValueAxis;
  m_x->setRange(0, 100);
  m_x->setTickCount(6);
  m_x->setLabelFormat("%d%%");
  m_y = new QValueAxis;
  chart->addAxis(m_x, Qt::AlignBottom);
  chart->addAxis(m_y, Qt::AlignLeft);
  for (const auto& [field, name] : m_fields) {
    auto* line = new QLineSeries;
    line->setName(name);
    auto* points = new QScatterSeries;
    points->setMarkerSize(9);
    points->setColor(line->color());
    chart->addSeries(line);
    chart->addSeries(points);
    for (QAbstractSeries* s : {static_cast<QAbstractSeries*>(line), static_cast<QAbstractSeries*>(points)}) {
      s->attachAxis(m_x);
      s->attachAxis(m_y);
    }
    m_lines.push_back(line);
    m_points.push_back(points);
  }
  chart->legend()->setVisible(m_fields.size() > 1);
  for (QScatterSeries* p : m_points) chart->legend()->markers(p).front()->setVisible(false);
  m_view = new QChartView(chart);
  m_view->setRenderHint(QPainter::Antialiasing);
  m_view->setMinimumHeight(150);
  m_view->viewport()->installEventFilter(this);
  layout->addWidget(m_view);
}

void ProfileChart::show(const brush::StrokeProfile& profile) {
  double lo = 1e9, hi = -1e9;
  for (std::size_t f = 0; f < m_fields.size(); ++f) {
    QList<QPointF> points;
    for (const brush::ProfileRange& r : profile.ranges) {
      const double v = fieldValue(r, m_fields[f].first);
      points.append({(r.from + r.to) / 2, v});
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    m_lines[f]->replace(points);
    m_points[f]->replace(points);
  }
  // Room to drag: the values' span plus a half on each side, at least 4.
  const double pad = std::max(2.0, (hi - lo) * 0.5);
  m_y->setRange(std::floor(lo - pad), std::ceil(hi + pad));
  m_y->applyNiceNumbers();
}

QPointF ProfileChart::pointPosition(ProfileField field, int range) const {
  for (std::size_t f = 0; f < m_fields.size(); ++f)
    if (m_fields[f].first == field && range >= 0 && range < m_points[f]->count()) {
      const QPointF scene = m_view->chart()->mapToPosition(m_points[f]->at(range), m_points[f]);
      return m_view->mapFromScene(scene);
    }
  return {-1, -1};
}

QWidget* ProfileChart::surface() const { return m_view->viewport(); }

double ProfileChart::value(ProfileField field, int range) const {
  for (std::size_t f = 0; f < m_fields.size(); ++f)
    if (m_fields[f].first == field && range >= 0 && range < m_points[f]->count()) return m_points[f]->at(range).y();
  return 0;
}

bool ProfileChart::eventFilter(QObject* watched, QEvent* event) {
  if (watched != m_view->viewport()) return QWidget::eventFilter(watched, event);
  const auto* mouse = static_cast<QMouseEvent*>(event);
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      // The nearest point within 10 px starts a drag.
      double best = 10;
      for (std::size_t f = 0; f < m_points.size(); ++f)
        for (int i = 0; i < m_points[f]->count(); ++i) {
          const QPointF at = pointPosition(m_fields[f].first, i);
          const double d = std::hypot(at.x() - mouse->position().x(), at.y() - mouse->position().y());
          if (d < best) {
            best = d;
            m_dragField = int(f);
            m_dragRange = i;
          }
        }
      return m_dragField >= 0;
    }
    case QEvent::MouseMove:
      if (m_dragField >= 0) {
        QScatterSeries* points = m_points[std::size_t(m_dragField)];
        const QPointF value = m_view->chart()->mapToValue(m_view->mapToScene(mouse->position().toPoint()), points);
        const double y = std::clamp(value.y(), m_y->min(), m_y->max());
        const QPointF moved(points->at(m_dragRange).x(), y);
        points->replace(m_dragRange, moved);
        m_lines[std::size_t(m_dragField)]->replace(m_dragRange, moved);
        return true;
      }
      break;
    case QEvent::MouseButtonRelease:
      if (m_dragField >= 0) {
        const int f = m_dragField, range = m_dragRange;
        m_dragField = m_dragRange = -1;
        emit pointDropped(range, m_fields[std::size_t(f)].first, m_points[std::size_t(f)]->at(range).y());
        return true;
      }
      break;
    default:
      break;
  }
  return QWidget::eventFilter(watched, event);
}

ProfilePanel::ProfilePanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Style code:")));
  m_codes = new QComboBox;
  m_codes->setMinimumWidth(90);
  bar->addWidget(m_codes);
  m_fidelity = new QLabel;
  m_fidelity->setWordWrap(true);
  bar->addWidget(m_fidelity, 1);
  layout->addLayout(bar);
  auto* body = new QHBoxLayout;
  auto* charts = new QVBoxLayout;
  m_widths = new ProfileChart(tr("Ellipse semi-axes (px)"),
                              {{ProfileField::Major, tr("major")}, {ProfileField::Minor, tr("minor")}});
  m_offset = new ProfileChart(tr("Offset from the trajectory, writer's right + (px)"), {{ProfileField::Deviation, tr("offset")}});
  m_angle = new ProfileChart(tr("Orientation (degrees)"), {{ProfileField::Angle, tr("angle")}});
  for (ProfileChart* c : {m_widths, m_offset, m_angle}) {
    charts->addWidget(c);
    connect(c, &ProfileChart::pointDropped, this,
            [this](int range, ProfileField field, double value) { emit rangeEdited(code(), range, field, value); });
  }
  body->addLayout(charts, 3);
  auto* right = new QVBoxLayout;
  right->addWidget(new QLabel(tr("On a corpus example (TEST):")));
  m_preview = new QLabel;
  m_preview->setMinimumSize(406, 200);
  m_preview->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  right->addWidget(m_preview);
  right->addStretch();
  body->addLayout(right, 2);
  layout->addLayout(body, 1);
  connect(m_codes, &QComboBox::currentTextChanged, this, [this](const QString& c) {
    redraw();
    emit codeShown(c);
  });
}

void ProfilePanel::setProfiles(const brush::ProfileSet& profiles) {
  m_profiles = profiles;
  const QString current = m_codes->currentText();
  {
    const QSignalBlocker quiet(m_codes);
    m_codes->clear();
    for (const auto& [c, profile] : m_profiles.profiles) m_codes->addItem(QString::fromStdString(c));
    const int at = m_codes->findText(current);
    m_codes->setCurrentIndex(at >= 0 ? at : 0);
  }
  redraw();
  if (m_codes->currentText() != current) emit codeShown(m_codes->currentText());
}

bool ProfilePanel::showCode(const QString& c) {
  const int at = m_codes->findText(c);
  if (at < 0) return false;
  if (at != m_codes->currentIndex()) m_codes->setCurrentIndex(at);
  return true;
}

QString ProfilePanel::code() const { return m_codes->currentText(); }

void ProfilePanel::redraw() {
  const brush::StrokeProfile* profile = m_profiles.find(code().toStdString());
  if (!profile) return;
  for (ProfileChart* c : {m_widths, m_offset, m_angle}) c->show(*profile);
}

void ProfilePanel::showPreview(const ProfilePreview& preview) {
  if (QString::fromStdString(preview.code) != code()) return;
  if (!preview.found) {
    m_preview->setText(tr("No TEST stroke takes %1 under this grid.").arg(code()));
    return;
  }
  m_preview->setPixmap(QPixmap::fromImage(tileImage(preview.tile)));
  m_preview->setToolTip(tr("%1, stroke %2").arg(QString::fromStdString(preview.tile.character)).arg(preview.tile.stroke + 1));
}

void ProfilePanel::showFidelity(const CodeFidelity& f) {
  if (QString::fromStdString(f.code) != code()) return;
  m_fidelity->setText(f.strokes == 0 ? tr("%1: no TEST stroke takes it under this grid, so no fidelity to show").arg(code())
                                     : tr("%1 fidelity over %2 TEST strokes (IoU against their reference outlines): "
                                          "shipped %3, as edited %4")
                                           .arg(code())
                                           .arg(f.strokes)
                                           .arg(f.shipped, 0, 'f', 3)
                                           .arg(f.edited, 0, 'f', 3));
}

QString ProfilePanel::fidelityText() const { return m_fidelity->text(); }

QImage ProfilePanel::previewImage() const { return m_preview->pixmap().toImage(); }

ProfileChart* ProfilePanel::chart(int which) const { return which == 0 ? m_widths : which == 1 ? m_offset : m_angle; }

}  // namespace bifa::workbench
