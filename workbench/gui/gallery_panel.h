#pragma once
// The rule gallery panel: the corpus strokes that fire the selected row,
// paged, most typical first. Each tile shows the copybook glyph with the
// stroke's trajectory in red beside the character rendered with that
// stroke in the row's style (black) and the rest in grey. A conflicting
// stroke is marked and lists every rule that fired on it.
#include "bifa/workbench/gallery.h"

#include <QWidget>

class QLabel;
class QListWidget;
class QPushButton;

namespace bifa::workbench {

class GalleryPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GalleryPanel(QWidget* parent = nullptr);

  // Shows a page; replaces the previous one.
  void show(const GalleryPage& page);
  // Says the page is being prepared (the first one analyses the corpus).
  void showPending(const QString& rowId);
  [[nodiscard]] int tileCount() const;
  [[nodiscard]] QString headline() const;
  [[nodiscard]] const QListWidget* tiles() const { return m_tiles; }

 signals:
  void pageRequested(const QString& rowId, int page);
  // The user chose a tile: show that character.
  void characterChosen(const QString& text);

 private:
  QLabel* m_headline;
  QPushButton* m_previous;
  QPushButton* m_next;
  QListWidget* m_tiles;
  QString m_rowId;
  int m_page = 0;
};

// The picture of one tile: copybook | rendered, each tile.copybook.width px.
class QImage tileImage(const GalleryTile& tile);

}  // namespace bifa::workbench
