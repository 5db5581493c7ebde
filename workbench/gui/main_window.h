#pragma once
// The workbench window: the repertory grid as an editable table, the
// validator's findings (re-run on every edit), and the three panes of seed
// 000 Figure 5.1 for a character, with a chart of the styles it received.
#include "bifa/brush/copybook.h"
#include "bifa/brush/profile.h"
#include "bifa/inference/style_pack.h"
#include "bifa/pipeline/pipeline.h"

#include <QMainWindow>

#include <filesystem>
#include <memory>
#include <optional>

class QLineEdit;
class QListWidget;
class QTableView;
class QChartView;

namespace bifa::workbench {

class CharacterPanel;
class GridTableModel;

struct WorkbenchPaths {
  std::filesystem::path dataDir;    // the corpus (.cache/data)
  std::filesystem::path stylesDir;  // shipped packs
  std::filesystem::path modelPath;  // phase-1 model
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(WorkbenchPaths paths, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Loads styles/<name> (or a pack folder); false with a message on failure.
  bool openPack(const QString& nameOrDir);
  // Shows a character of the corpus in the three panes; names stated for the
  // previous character are dropped.
  void showCharacter(const QString& text);
  // States stroke `stroke`'s name (an engine::StrokeClass; < 0 gives it back
  // to the namer) and shows the character again: phase 2 and the brush
  // follow the stated name.
  void stateStrokeName(int stroke, int strokeClass);
  GridTableModel* model() const { return m_model; }
  // The result pane's image of the character last shown (400 x 400 ink).
  const geometry::GreyImage& resultImage() const;
  // After an internal error (SafeApplication): autosaves the grid, then
  // tells the user what happened and where the grid was saved. The grid
  // stays open as it was.
  void recoverFromError(const QString& what);

 private:
  void showTraces();
  void rebuildRules();
  void validate();
  void saveGrid();

  WorkbenchPaths m_paths;
  GridTableModel* m_model;
  QTableView* m_table;
  QListWidget* m_findings;
  CharacterPanel* m_panel;
  QLineEdit* m_character;
  QChartView* m_chart;
  std::optional<inference::RulePack> m_pack;
  std::optional<pipeline::Pipeline> m_pipeline;  // the pack with the grid as edited
  engine::CharacterTraces m_traces;              // the character shown, with any stated names
  QString m_shownText;
  brush::ProfileSet m_profiles;
  brush::Font m_font;
  std::shared_ptr<const engine::StrokeModel> m_phase1;
};

}  // namespace bifa::workbench
