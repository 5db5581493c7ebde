#pragma once
// The workbench window (issue 14). The repertory grid is the central table;
// around it, dock panels: the result (seed 000 Figure 5.1's three panes and
// the strokes), validation (findings, fix proposals), the styles chart, the
// log of every diagnostic, and the undo history. Every grid change goes
// through one QUndoStack; compile, validate, style and render run on a
// worker thread (RefreshWorker), and a newer change cancels older work.
// Layout and recent projects are kept with QSettings.
#include "bifa/brush/copybook.h"
#include "bifa/brush/profile.h"
#include "bifa/inference/style_pack.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/project/project.h"
#include "bifa/validation/validate.h"
#include "bifa/induction/labels.h"

#include <QMainWindow>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>

class QDockWidget;
class QLineEdit;
class QListWidget;
class QMenu;
class QTableView;
class QUndoStack;

namespace bifa::workbench {

class AskPanel;
class CharacterPanel;
class LabelBar;
class ChartsPanel;
class CodesPanel;
class ValidationPanel;
class GalleryPanel;
class ProfilePanel;
class TracingPanel;
class GridTableModel;
class LogPanel;
class RefreshWorker;
struct RefreshResult;
struct GalleryPage;
struct AskQueue;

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

  // "New from pack": loads styles/<name> (or a pack folder) with its grid;
  // no project file until one is saved. False with `error` set on failure.
  bool openPack(const QString& nameOrDir, QString* error = nullptr);
  // Opens a .bifa project: its grid (the first by name) and the pack it
  // names (yan when it names none). A file that is not a project, is
  // damaged or comes from a newer Bifa is refused and never written.
  // From then on every committed edit is saved to it at once (autosave),
  // so a crash loses no edit.
  bool openProject(const QString& path, QString* error = nullptr);
  // Saves the grid to `path` (created if missing) and makes it the project.
  bool saveProjectAs(const QString& path, QString* error = nullptr);
  // Shows a character of the corpus; names stated for the previous
  // character are dropped.
  void showCharacter(const QString& text);
  // States stroke `stroke`'s name (an engine::StrokeClass; < 0 gives it back
  // to the namer) and shows the character again.
  void stateStrokeName(int stroke, int strokeClass);
  // Sets a cell as the grid table does (one undoable edit). False when the
  // row id or column name is unknown.
  bool setCell(const QString& rowId, const QString& column, const QString& text);
  // Selects row `rowId` of the grid (false if there is none).
  bool selectRow(const QString& rowId);
  // Shows the gallery of row `rowId`, page `page` (0-based).
  void showGallery(const QString& rowId, int page = 0);
  // Exports the character shown: the result pane as PNG, SVG (per-segment
  // metadata, as `bifa render` writes it) or PDF by the file's suffix; the
  // sheet (copybook | result | trajectories, seed Figure 5.1) as PNG or PDF;
  // the rule pack as a folder (pack.json, grid.csv, the compiled rules and
  // the profiles as edited). False with `error` set on failure.
  bool exportResult(const QString& path, QString* error = nullptr);
  bool exportSheet(const QString& path, QString* error = nullptr);
  bool exportPack(const QString& dir, QString* error = nullptr);
  // A copybook page of `text` (seed Figure 5.5) as PNG or PDF, drawn on the
  // worker with the grid and profiles as edited; waits for it.
  bool exportPage(const QString& text, const QString& path, int columns, bool withCopybook, QString* error = nullptr);
  // --- labelled examples (issue 19)
  // Labels segment `segment` (1-based, writing order) of `character` with
  // `code`, or clears its label when `code` is empty: one undoable edit,
  // saved to the project at once. False when nothing would change.
  bool labelSegment(const std::string& character, int segment, int stroke, const engine::SegmentAttributes& attributes,
                    const QString& code);
  // Labels segment `segment` (1-based) of the character shown.
  bool labelShownSegment(int segment, const QString& code);
  // Sets or removes one label without the undo stack (the command calls it).
  void applyLabel(const std::string& character, int segment, const std::optional<project::StoredLabel>& label);
  // Replaces every label without the undo stack (an import's command), in
  // one project transaction.
  void replaceAllLabels(std::map<std::pair<std::string, int>, project::StoredLabel> labels);
  [[nodiscard]] std::size_t labelCount() const { return m_labels.size(); }
  // The segment's label, "" when it has none.
  [[nodiscard]] QString labelOf(const std::string& character, int segment) const;
  // Every label as induction's examples, sorted by character and segment.
  [[nodiscard]] std::vector<induction::Example> labelExamples() const;
  // Reads a bifa-labels CSV into the labels (one undoable edit) / writes them.
  bool importLabels(const QString& path, QString* error = nullptr);
  bool exportLabels(const QString& path, QString* error = nullptr);
  // Asks the worker for the ask queue of the labels as they are.
  void requestAskQueue();
  AskPanel* askPanel() const { return m_ask; }
  LabelBar* resultLabelBar() const { return m_resultBar; }

  // Raises a panel: grid, result, gallery, tracing, profile, validation, charts, ask, log or history.
  bool showPanel(const QString& name);
  // Waits (processing events) until the newest refresh is shown.
  bool settle(int timeoutMs = 20000);
  // Restores the dock layout saved by the last session (QSettings).
  void restoreLayout();

  GridTableModel* model() const { return m_model; }
  QUndoStack* undoStack() const { return m_undo; }
  LogPanel* log() const { return m_log; }
  GalleryPanel* gallery() const { return m_gallery; }
  TracingPanel* tracing() const { return m_tracing; }
  CharacterPanel* characterPanel() const { return m_panel; }
  ProfilePanel* profileEditor() const { return m_profileEditor; }
  // The brush profiles as edited (the profile editor's undoable edits).
  const brush::ProfileSet& profiles() const { return m_profiles; }
  // Replaces the profiles as one undoable edit named `what`.
  void editProfiles(brush::ProfileSet profiles, const QString& what);
  // Applies `profiles` without the undo stack (the commands call it).
  void applyProfiles(brush::ProfileSet profiles);
  // --- the code editor (issue 19). Each change is one undoable command on
  // the grid's stack; each returns false, changing nothing, with `error`
  // set when it is refused.
  // The pack's style codes as edited.
  const codes::StyleCodeList& styleCodes() const;
  // Adds a code (after the last code of its INPUT), with its INPUT's base
  // profile copied as its own so the brush can draw it at once.
  bool addCode(const codes::StyleCode& entry, QString* error = nullptr);
  // Renames a code: the list, every grid row that concludes it and its
  // profile follow, in one step.
  bool renameCode(const QString& from, const QString& to, QString* error = nullptr);
  // Retires a code with its profile; refused while a grid row concludes it
  // (the error names the rows).
  bool retireCode(const QString& code, QString* error = nullptr);
  // Sets a code's NAME, DESCRIPTION or EXAMPLE (CodesPanel::Column).
  bool editCode(const QString& code, int column, const QString& text, QString* error = nullptr);
  // What a code command swaps: the list, the grid and the profiles.
  struct CodeState {
    codes::StyleCodeList codes;
    grids::Grid grid;
    brush::ProfileSet profiles;
  };
  // Applies `state` without the undo stack (the commands call it).
  void applyCodeState(CodeState state);
  CodesPanel* codesPanel() const { return m_codes; }

  QListWidget* findings() const;
  ValidationPanel* validation() const { return m_validation; }
  ChartsPanel* charts() const { return m_charts; }
  QTableView* table() const { return m_table; }
  const QString& projectPath() const { return m_projectPath; }
  const QString& shownCharacter() const { return m_shownText; }
  // The result pane's image of the character last shown (400 x 400 ink).
  const geometry::GreyImage& resultImage() const;
  // After an internal error (SafeApplication): autosaves the grid, then
  // tells the user what happened and where the grid was saved.
  void recoverFromError(const QString& what);

 protected:
  void closeEvent(class QCloseEvent* event) override;

 private:
  QDockWidget* addPanel(const QString& title, const QString& name, QWidget* widget, Qt::DockWidgetArea area);
  void buildMenus();
  void buildGridMenu(QMenu* rules);
  bool startPack(inference::StylePackLoad load, grids::Grid grid, QString* error,
                 std::optional<brush::ProfileSet> edited = std::nullopt,
                 std::optional<codes::StyleCodeList> editedCodes = std::nullopt);
  void pushCodeState(CodeState after, const QString& what);
  void showCodes();
  // The codes.csv to save with the grid: "" while the list is the pack's
  // undeclared Figure 4.5, so such packs and projects stay as they were.
  std::string codesCsvToSave() const;
  void requestProfileViews(const QString& code);
  void requestRefresh();
  void onRefreshed(const std::shared_ptr<const RefreshResult>& result);
  void showFindings(const validation::ValidationReport& report);
  void applyFixes(bool selectedOnly);
  void autosave();
  void rememberProject(const QString& path);
  void rebuildRecentMenu();
  void importGrid();
  void exportGrid();
  int currentRow() const;
  std::string shownCharacterKey() const;
  void showLabels();
  void targetResultSegment(int k);
  void targetGalleryTile(int k);
  void targetAskItem(int row);

  WorkbenchPaths m_paths;
  GridTableModel* m_model;
  QUndoStack* m_undo;
  QTableView* m_table;
  ValidationPanel* m_validation;
  ChartsPanel* m_charts;
  CharacterPanel* m_panel;
  LogPanel* m_log;
  GalleryPanel* m_gallery;
  TracingPanel* m_tracing;
  ProfilePanel* m_profileEditor;
  CodesPanel* m_codes;
  brush::ProfileSet m_profiles;  // as edited; saved to the project as the blob "profiles.json"
  pipeline::SampleLibrary m_samples;  // the pack's sample strokes (the sample brush)
  QDockWidget* m_galleryDock;
  AskPanel* m_ask;
  QDockWidget* m_askDock;
  LabelBar* m_resultBar;
  int m_resultSegment = -1;   // 0-based segment of the character shown the result bar labels
  int m_pendingSegment = -1;  // chosen once the next refresh is shown (an ask item opened)
  // The labels, by (character, 1-based segment); mirrored in the project's labels table.
  std::map<std::pair<std::string, int>, project::StoredLabel> m_labels;
  QLineEdit* m_character;
  QMenu* m_recent = nullptr;
  std::vector<QDockWidget*> m_docks;
  std::unique_ptr<RefreshWorker> m_worker;
  std::optional<inference::RulePack> m_pack;
  std::optional<project::Project> m_project;
  QString m_projectPath;
  std::string m_projectGrid;  // the grid's name in the project
  engine::CharacterTraces m_traces;  // the character shown (corpus or traced), with any stated names
  geometry::GreyImage m_copybook;    // its copybook: the Kai glyph, or a loaded scan
  QString m_shownText;
  std::shared_ptr<const RefreshResult> m_shown;  // the refresh on screen
  std::optional<grids::Grid> m_reportedGrid;      // the grid whose findings and corpus report were asked for
  brush::Font m_font;
  std::shared_ptr<const engine::StrokeModel> m_phase1;
};

}  // namespace bifa::workbench
