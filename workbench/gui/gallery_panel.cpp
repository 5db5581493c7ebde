#include "gallery_panel.h"

#include "label_bar.h"

#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPainterPath>
#include <QPushButton>
#include <QVBoxLayout>

namespace bifa::workbench {

QImage tileImage(const GalleryTile& tile) {
  const int size = tile.copybook.width > 0 ? tile.copybook.width : tile.rendered.width;
  QImage image(2 * size + 6, size, QImage::Format_RGB32);
  image.fill(Qt::white);
  // Ink on paper: grey for the context, black for the stroke itself.
  for (int y = 0; y < size; ++y) {
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < size; ++x) {
      if (tile.copybook.width == size) {
        const int ink = tile.copybook.at(x, y);
        const int v = 255 - ink * 2 / 5;
        line[x] = qRgb(v, v, v);
      }
      if (tile.rendered.width == size) {
        const int context = tile.rendered.at(x, y);
        const int own = tile.segmentInk.width == size ? tile.segmentInk.at(x, y) : 0;
        const int v = std::min(255 - context * 2 / 5, 255 - own);
        line[size + 6 + x] = qRgb(v, v, v);
      }
    }
  }
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  painter.setPen(QPen(QColor(200, 30, 30), 2.5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  QPainterPath path;
  for (std::size_t i = 0; i < tile.trajectory.size(); ++i) {
    const QPointF p(tile.trajectory[i].x, tile.trajectory[i].y);
    if (i == 0) path.moveTo(p);
    else path.lineTo(p);
  }
  painter.drawPath(path);
  painter.setPen(QColor(180, 180, 180));
  painter.drawRect(0, 0, size - 1, size - 1);
  painter.setPen(tile.firing.styles.size() > 1 ? QPen(QColor(200, 30, 30), 3) : QPen(QColor(180, 180, 180)));
  painter.drawRect(size + 6, 0, size - 1, size - 1);
  return image;
}

GalleryPanel::GalleryPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  m_headline = new QLabel(tr("Select a row of the grid to see the corpus strokes that fire it."));
  m_headline->setWordWrap(true);
  m_previous = new QPushButton(tr("◀ Previous"));
  m_next = new QPushButton(tr("Next ▶"));
  m_previous->setEnabled(false);
  m_next->setEnabled(false);
  bar->addWidget(m_headline, 1);
  bar->addWidget(m_previous);
  bar->addWidget(m_next);
  layout->addLayout(bar);
  m_tiles = new QListWidget;
  m_tiles->setViewMode(QListView::IconMode);
  m_tiles->setIconSize(QSize(326, 160));
  m_tiles->setGridSize(QSize(340, 200));
  m_tiles->setResizeMode(QListView::Adjust);
  m_tiles->setMovement(QListView::Static);
  m_tiles->setWordWrap(true);
  layout->addWidget(m_tiles);
  m_bar = new LabelBar;
  layout->addWidget(m_bar);
  m_bar->installShortcuts(this);
  connect(m_tiles, &QListWidget::currentRowChanged, this, [this](int k) {
    if (k >= 0 && k < int(m_shownTiles.size())) emit tileChosen(k);
  });
  connect(m_previous, &QPushButton::clicked, this, [this] { emit pageRequested(m_rowId, m_page - 1); });
  connect(m_next, &QPushButton::clicked, this, [this] { emit pageRequested(m_rowId, m_page + 1); });
  connect(m_tiles, &QListWidget::itemActivated, this,
          [this](QListWidgetItem* item) { emit characterChosen(item->data(Qt::UserRole).toString()); });
}

void GalleryPanel::showPending(const QString& rowId) {
  m_headline->setText(tr("%1: finding the corpus strokes that fire it…").arg(rowId));
}

void GalleryPanel::show(const GalleryPage& page) {
  const QSignalBlocker block(m_tiles);
  m_tiles->clear();
  m_shownTiles.clear();
  m_bar->clearTarget(tr("Choose a tile to label its segment"));
  m_rowId = QString::fromStdString(page.rowId);
  m_page = page.page;
  if (!page.rowFound) {
    m_headline->setText(tr("%1 is not a row of the grid.").arg(m_rowId));
  } else if (page.total == 0) {
    m_headline->setText(tr("%1 → %2 fires on no corpus stroke.").arg(m_rowId, QString::fromStdString(page.style)));
  } else {
    m_headline->setText(tr("%1 → %2 fires on %3 corpus strokes (%4 in conflict with another style); page %5 of %6, most typical first")
                            .arg(m_rowId, QString::fromStdString(page.style))
                            .arg(page.total)
                            .arg(page.conflicting)
                            .arg(page.page + 1)
                            .arg(page.pages));
  }
  m_previous->setEnabled(page.page > 0);
  m_next->setEnabled(page.page + 1 < page.pages);
  for (const GalleryTile& tile : page.tiles) {
    QStringList rules;
    for (const std::string& r : tile.firing.rules) rules << QString::fromStdString(r);
    QString text = tr("%1 · stroke %2 · %3").arg(QString::fromStdString(tile.character)).arg(tile.stroke + 1)
                       .arg(QString::fromStdString(tile.type));
    if (tile.firing.styles.size() > 1) {
      QStringList styles;
      for (const std::string& s : tile.firing.styles) styles << QString::fromStdString(s);
      text += tr("\nconflict: %1 (%2)").arg(rules.join(' '), styles.join(' '));
    }
    auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(tileImage(tile))), text);
    item->setData(Qt::UserRole, QString::fromStdString(tile.character));
    item->setData(Qt::UserRole + 1, text);
    GalleryTile identity = tile;  // what labelling needs, not the pictures
    identity.copybook = identity.rendered = identity.segmentInk = {};
    m_shownTiles.push_back(std::move(identity));
    item->setToolTip(tr("typicality %1 (0 = the row's median stroke); rules fired: %2; double-click to show the character")
                         .arg(tile.firing.typicality, 0, 'f', 2)
                         .arg(rules.join(' ')));
    m_tiles->addItem(item);
  }
}

int GalleryPanel::tileCount() const { return m_tiles->count(); }

const GalleryTile* GalleryPanel::tile(int k) const {
  return k >= 0 && k < int(m_shownTiles.size()) ? &m_shownTiles[std::size_t(k)] : nullptr;
}

void GalleryPanel::markLabels(const std::function<QString(const std::string&, int)>& labelOf) {
  for (int k = 0; k < m_tiles->count() && k < int(m_shownTiles.size()); ++k) {
    QListWidgetItem* item = m_tiles->item(k);
    const GalleryTile& t = m_shownTiles[std::size_t(k)];
    const QString label = labelOf(t.character, t.segment + 1);
    const QString base = item->data(Qt::UserRole + 1).toString();
    item->setText(label.isEmpty() ? base : tr("✓ %1 · labelled %2").arg(base, label));
    item->setForeground(label.isEmpty() ? QBrush() : QBrush(QColor(20, 120, 40)));
  }
}

QString GalleryPanel::headline() const { return m_headline->text(); }

}  // namespace bifa::workbench
