#pragma once
// The profile editor (issue 14): the selected style code's stroke profile
// (seed 000 §4.1) as Qt Charts line series over percent of length — the
// ellipse's semi-axes (major, minor: the brush's half-widths), its offset
// from the trajectory (deviation) and its orientation (angle), one point per
// range at the range's middle. A point dragged vertically changes that
// range's value; the window records it as one undoable edit. Beside the
// charts: the code drawn on a corpus example, and its fidelity over TEST
// strokes with the shipped profile and as edited.
#include "bifa/brush/profile.h"
#include "bifa/workbench/edit_session.h"

#include <QWidget>

class QChartView;
class QComboBox;
class QLabel;
class QLineSeries;
class QScatterSeries;
class QValueAxis;

namespace bifa::workbench {

class ProfileChart;

// Which value of a range a point edits.
enum class ProfileField { Major, Minor, Deviation, Angle };

class ProfilePanel : public QWidget {
  Q_OBJECT

 public:
  explicit ProfilePanel(QWidget* parent = nullptr);

  // The profiles as edited; keeps the code shown when it is still there.
  void setProfiles(const brush::ProfileSet& profiles);
  // Shows code `code` (false when the profiles have none).
  bool showCode(const QString& code);
  [[nodiscard]] QString code() const;
  void showPreview(const ProfilePreview& preview);
  void showFidelity(const CodeFidelity& fidelity);
  [[nodiscard]] QString fidelityText() const;
  [[nodiscard]] QImage previewImage() const;
  // Chart 0 half-widths, 1 offset, 2 orientation.
  [[nodiscard]] ProfileChart* chart(int which) const;

 signals:
  // A dragged point was dropped: range `range` of `code` gets `value`.
  void rangeEdited(const QString& code, int range, ProfileField field, double value);
  // The code shown changed (the window asks for its preview and fidelity).
  void codeShown(const QString& code);

 private:
  void redraw();
  QComboBox* m_codes;
  QLabel* m_fidelity;
  QLabel* m_preview;
  ProfileChart* m_widths;
  ProfileChart* m_offset;
  ProfileChart* m_angle;
  brush::ProfileSet m_profiles;
};

// One chart of the editor: its series' points can be dragged vertically.
class ProfileChart : public QWidget {
  Q_OBJECT

 public:
  ProfileChart(const QString& title, std::vector<std::pair<ProfileField, QString>> fields, QWidget* parent = nullptr);
  // Shows the ranges' values of `profile`.
  void show(const brush::StrokeProfile& profile);
  // The point of `field` at range `range` in widget pixels (for the tests).
  [[nodiscard]] QPointF pointPosition(ProfileField field, int range) const;
  [[nodiscard]] double value(ProfileField field, int range) const;
  // The widget that takes the mouse (the chart view's viewport).
  [[nodiscard]] QWidget* surface() const;

 signals:
  void pointDropped(int range, ProfileField field, double value);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QChartView* m_view;
  std::vector<std::pair<ProfileField, QString>> m_fields;
  std::vector<QLineSeries*> m_lines;
  std::vector<QScatterSeries*> m_points;
  QValueAxis* m_x;
  QValueAxis* m_y;
  int m_dragField = -1, m_dragRange = -1;
};

}  // namespace bifa::workbench
