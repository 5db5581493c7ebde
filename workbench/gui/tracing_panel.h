#pragma once
// Copybook and tracing (issue 14): a 400 x 400 copybook — the Kai glyph of
// the character shown, or a loaded scan — under a 九宮格, 米字格 or 田字格
// guide, on which the expert traces strokes in writing order with a tablet
// (QTabletEvent; the pressure of every point is kept) or a mouse. The
// strokes list reorders, deletes and redraws strokes; a bifa-traces/1 file
// opens and saves. The copybook can be hidden to see the traces alone, as
// seed 000 §5 shows them. Every change emits tracesChanged.
#include "bifa/brush/layout.h"
#include "bifa/engine/analysis.h"
#include "bifa/geometry/raster.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QListWidget;

namespace bifa::workbench {

class TraceCanvas;

class TracingPanel : public QWidget {
  Q_OBJECT

 public:
  explicit TracingPanel(QWidget* parent = nullptr);

  // Replaces the traces shown (e.g. a corpus character's), without emitting.
  void setTraces(engine::CharacterTraces traces);
  [[nodiscard]] const engine::CharacterTraces& traces() const { return m_traces; }
  // The copybook under the traces: ink, any size (scaled to 400 x 400).
  void setCopybook(const geometry::GreyImage& copybook);
  [[nodiscard]] const geometry::GreyImage& copybook() const { return m_copybook; }
  void setGuide(brush::Guide guide);
  void setCopybookVisible(bool visible);

  // Adds a traced stroke (400 frame) as the next one, or in place of the
  // stroke chosen for redrawing. `pressure` is empty or one per point.
  // Strokes of fewer than two distinct points are ignored.
  void addStroke(geometry::Polyline points, std::vector<double> pressure = {});
  // Stroke edits; false on a bad index.
  bool removeStroke(int index);
  bool moveStroke(int from, int to);
  // The next stroke traced replaces stroke `index` (-1: none).
  void redrawStroke(int index);

  // bifa-traces/1 files: the first character of a file is opened. The
  // diagnostics name the file, line and column; nothing changes on error.
  Diagnostics openTraces(const QString& path);
  Diagnostics saveTraces(const QString& path) const;
  // A scan (PNG, JPEG or PGM) becomes the copybook.
  Diagnostics loadScan(const QString& path);

  // The drawing surface (400 x 400; its pixels are the traces' frame).
  [[nodiscard]] QWidget* canvas() const;

 signals:
  void tracesChanged(const engine::CharacterTraces& traces);
  // A scan was loaded: the copybook of the result pane, too.
  void copybookChanged(const geometry::GreyImage& copybook);

 private:
  void changed();
  void refreshList();
  TraceCanvas* m_canvas;
  QListWidget* m_strokes;
  QComboBox* m_guide;
  QCheckBox* m_showCopybook;
  engine::CharacterTraces m_traces;
  geometry::GreyImage m_copybook;
  int m_redraw = -1;
};

}  // namespace bifa::workbench
