#pragma once
// The rule gallery panel: the corpus strokes that fire the selected row,
// paged, most typical first. Each tile shows the copybook glyph with the
// stroke's trajectory in red beside the character rendered with that
// stroke in the row's style (black) and the rest in grey. A conflicting
// stroke is marked and lists every rule that fired on it.
#include "bifa/workbench/gallery.h"

#include <QWidget>

#include <functional>

class QLabel;
class QListWidget;
class QPushButton;

namespace bifa::workbench {

class LabelBar;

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
  [[nodiscard]] QListWidget* tiles() { return m_tiles; }
  // Tile `k` of the page shown (nullptr outside it).
  [[nodiscard]] const GalleryTile* tile(int k) const;
  // The label bar under the tiles: it labels the tile chosen.
  [[nodiscard]] LabelBar* labelBar() const { return m_bar; }
  // Marks each tile with its segment's label (labelOf(character, 1-based
  // segment), "" = none): a tick and a green caption.
  void markLabels(const std::function<QString(const std::string&, int)>& labelOf);

 signals:
  void pageRequested(const QString& rowId, int page);
  // The user chose a tile: show that character.
  void characterChosen(const QString& text);
  // The user chose tile `k` (its segment is the label bar's target).
  void tileChosen(int k);

 private:
  QLabel* m_headline;
  QPushButton* m_previous;
  QPushButton* m_next;
  QListWidget* m_tiles;
  LabelBar* m_bar;
  std::vector<GalleryTile> m_shownTiles;  // the page's tiles, without their pictures
  QString m_rowId;
  int m_page = 0;
};

// The picture of one tile: copybook | rendered, each tile.copybook.width px.
class QImage tileImage(const GalleryTile& tile);

}  // namespace bifa::workbench
