#include "main_window.h"

#include "ask_panel.h"
#include "autosave.h"
#include "label_bar.h"
#include "character_panel.h"
#include "codes_panel.h"
#include "gallery_panel.h"
#include "grid_table_model.h"
#include "log_panel.h"
#include "refresh_worker.h"
#include "profile_panel.h"
#include "tracing_panel.h"
#include "validation_panel.h"
#include "charts_panel.h"

#include "bifa/brush/image_io.h"
#include "bifa/corpus/corpus.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/geometry/file_io.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/style_codes_csv.h"
#include "bifa/project/grid_rows.h"
#include "bifa/validation/validate.h"
#include "bifa/workbench/labelling.h"

#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPdfWriter>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QUndoCommand>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include <map>

namespace bifa::workbench {
namespace {

// An event for the log (as the seed's inference log records the session's
// steps, not only its problems).
Diagnostics logEvent(const std::string& code, const QString& message) {
  Diagnostic d;
  d.severity = Severity::Info;
  d.code = code;
  d.message = message.toStdString();
  return {d};
}

// A profile edit, on the same undo stack as the grid's (issue 14).
class ProfilesCommand : public QUndoCommand {
 public:
  ProfilesCommand(MainWindow* window, brush::ProfileSet before, brush::ProfileSet after, const QString& what)
      : m_window(window), m_before(std::move(before)), m_after(std::move(after)) { setText(what); }
  void redo() override { m_window->applyProfiles(m_after); }
  void undo() override { m_window->applyProfiles(m_before); }

 private:
  MainWindow* m_window;
  brush::ProfileSet m_before, m_after;
};

// A change of the style codes (issue 19): the list, the grid rows that
// name a code and the profiles, swapped as one step.
class CodesCommand : public QUndoCommand {
 public:
  CodesCommand(MainWindow* window, MainWindow::CodeState before, MainWindow::CodeState after, const QString& what)
      : m_window(window), m_before(std::move(before)), m_after(std::move(after)) { setText(what); }
  void redo() override { m_window->applyCodeState(m_after); }
  void undo() override { m_window->applyCodeState(m_before); }

 private:
  MainWindow* m_window;
  MainWindow::CodeState m_before, m_after;
};

// One segment labelled, relabelled or cleared (issue 19), on the same undo
// stack as the grid's.
class LabelCommand : public QUndoCommand {
 public:
  LabelCommand(MainWindow* window, std::string character, int segment, std::optional<project::StoredLabel> before,
               std::optional<project::StoredLabel> after)
      : m_window(window), m_character(std::move(character)), m_segment(segment), m_before(std::move(before)),
        m_after(std::move(after)) {
    const QString name = QStringLiteral("%1#%2").arg(QString::fromStdString(m_character)).arg(m_segment);
    setText(m_after ? QObject::tr("label %1 %2").arg(name, QString::fromStdString(m_after->style))
                    : QObject::tr("clear the label of %1").arg(name));
  }
  void redo() override { m_window->applyLabel(m_character, m_segment, m_after); }
  void undo() override { m_window->applyLabel(m_character, m_segment, m_before); }

 private:
  MainWindow* m_window;
  std::string m_character;
  int m_segment;
  std::optional<project::StoredLabel> m_before, m_after;
};

// A whole label set replaced (an import).
class LabelSetCommand : public QUndoCommand {
 public:
  using Labels = std::map<std::pair<std::string, int>, project::StoredLabel>;
  LabelSetCommand(MainWindow* window, Labels before, Labels after, const QString& what)
      : m_window(window), m_before(std::move(before)), m_after(std::move(after)) { setText(what); }
  void redo() override { m_window->replaceAllLabels(m_after); }
  void undo() override { m_window->replaceAllLabels(m_before); }

 private:
  MainWindow* m_window;
  Labels m_before, m_after;
};

const char* fieldName(ProfileField f) {
  switch (f) {
    case ProfileField::Major: return "major";
    case ProfileField::Minor: return "minor";
    case ProfileField::Deviation: return "offset";
    case ProfileField::Angle: return "angle";
  }
  return "";
}

QString joined(const Diagnostics& diagnostics) {
  QStringList lines;
  for (const Diagnostic& d : diagnostics) lines << QString::fromStdString(format(d));
  return lines.join('\n');
}

bool fail(QString* error, const QString& message) {
  if (error) *error = message;
  return false;
}

}  // namespace

MainWindow::MainWindow(WorkbenchPaths paths, QWidget* parent) : QMainWindow(parent), m_paths(std::move(paths)) {
  setWindowTitle(tr("Bifa workbench"));
  setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
  m_model = new GridTableModel(this);
  m_undo = new QUndoStack(this);
  m_model->setUndoStack(m_undo);
  m_table = new QTableView;
  m_table->setObjectName(QStringLiteral("grid"));
  m_table->setModel(m_model);
  m_table->horizontalHeader()->setDefaultSectionSize(72);
  m_table->setContextMenuPolicy(Qt::CustomContextMenu);
  setCentralWidget(m_table);

  auto* result = new QWidget;
  auto* rl = new QVBoxLayout(result);
  auto* row = new QHBoxLayout;
  m_character = new QLineEdit(QStringLiteral("永"));
  auto* infer = new QPushButton(tr("Show"));
  row->addWidget(m_character);
  row->addWidget(infer);
  rl->addLayout(row);
  m_panel = new CharacterPanel;
  rl->addWidget(m_panel);
  m_resultBar = new LabelBar;
  rl->addWidget(m_resultBar);
  m_resultBar->installShortcuts(result);
  rl->addStretch();
  QDockWidget* resultDock = addPanel(tr("Result"), QStringLiteral("result"), result, Qt::RightDockWidgetArea);
  m_gallery = new GalleryPanel;
  m_galleryDock = addPanel(tr("Gallery"), QStringLiteral("gallery"), m_gallery, Qt::RightDockWidgetArea);
  tabifyDockWidget(resultDock, m_galleryDock);
  m_tracing = new TracingPanel;
  tabifyDockWidget(resultDock, addPanel(tr("Tracing"), QStringLiteral("tracing"), m_tracing, Qt::RightDockWidgetArea));
  m_profileEditor = new ProfilePanel;
  tabifyDockWidget(resultDock, addPanel(tr("Profile"), QStringLiteral("profile"), m_profileEditor, Qt::RightDockWidgetArea));
  m_codes = new CodesPanel;
  tabifyDockWidget(resultDock, addPanel(tr("Codes"), QStringLiteral("codes"), m_codes, Qt::RightDockWidgetArea));
  resultDock->raise();

  m_validation = new ValidationPanel;
  QDockWidget* validationDock = addPanel(tr("Validation"), QStringLiteral("validation"), m_validation, Qt::BottomDockWidgetArea);
  m_charts = new ChartsPanel;
  tabifyDockWidget(validationDock, addPanel(tr("Charts"), QStringLiteral("charts"), m_charts, Qt::BottomDockWidgetArea));
  // The ask queue sits below, beside validation, so that the item opened
  // shows in the result pane while the queue stays in view.
  m_ask = new AskPanel;
  m_askDock = addPanel(tr("Ask"), QStringLiteral("ask"), m_ask, Qt::BottomDockWidgetArea);
  tabifyDockWidget(validationDock, m_askDock);
  m_log = new LogPanel;
  tabifyDockWidget(validationDock, addPanel(tr("Log"), QStringLiteral("log"), m_log, Qt::BottomDockWidgetArea));
  tabifyDockWidget(validationDock, addPanel(tr("History"), QStringLiteral("history"), new QUndoView(m_undo), Qt::BottomDockWidgetArea));
  validationDock->raise();
  resizeDocks({validationDock}, {300}, Qt::Vertical);

  buildMenus();

  connect(infer, &QPushButton::clicked, this, [this] { showCharacter(m_character->text()); });
  connect(m_character, &QLineEdit::returnPressed, this, [this] { showCharacter(m_character->text()); });
  connect(m_model, &GridTableModel::gridEdited, this, &MainWindow::requestRefresh);
  connect(m_undo, &QUndoStack::indexChanged, this, &MainWindow::autosave);
  // Queued: showing the character again replaces the strokes table's combo
  // boxes, one of which is emitting this signal.
  connect(m_panel, &CharacterPanel::strokeNameStated, this, &MainWindow::stateStrokeName, Qt::QueuedConnection);
  // A finding selects its rows, so the expert sees the rules at fault, and
  // draws its witness beside a real example.
  connect(m_validation, &ValidationPanel::rowsSelected, this, [this](const QStringList& ids) {
    QItemSelection selection;
    int first = -1;
    for (const QString& id : ids)
      if (const int r = m_model->rowOf(id.toStdString()); r >= 0) {
        selection.select(m_model->index(r, 0), m_model->index(r, m_model->columnCount() - 1));
        if (first < 0) first = r;
      }
    if (first < 0) return;
    m_table->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
    m_table->scrollTo(m_model->index(first, 0));
  });
  connect(m_validation, &ValidationPanel::findingSelected, this, [this](int f) {
    if (m_worker) m_worker->requestFindingPicture(m_model->grid(), m_validation->report().findings[std::size_t(f)]);
  });
  connect(m_validation, &ValidationPanel::fixRequested, this, &MainWindow::applyFixes);
  // The gallery follows the selected row while it is on screen.
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    if (current.isValid()) m_profileEditor->showCode(QString::fromStdString(m_model->grid().rows[std::size_t(current.row())].style));
    if (current.isValid() && m_galleryDock->isVisible() && !m_gallery->visibleRegion().isEmpty())
      showGallery(QString::fromStdString(m_model->grid().rows[std::size_t(current.row())].id));
  });
  connect(m_galleryDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible && currentRow() >= 0) showGallery(QString::fromStdString(m_model->grid().rows[std::size_t(currentRow())].id));
  });
  connect(m_gallery, &GalleryPanel::pageRequested, this, &MainWindow::showGallery);
  connect(m_gallery, &GalleryPanel::characterChosen, this, [this](const QString& text) {
    showCharacter(text);
    showPanel(QStringLiteral("result"));
  });
  // What is traced is what the result pane shows, stroke by stroke.
  connect(m_tracing, &TracingPanel::tracesChanged, this, [this](const engine::CharacterTraces& traces) {
    m_traces = traces;
    requestRefresh();
  });
  connect(m_tracing, &TracingPanel::copybookChanged, this, [this](const geometry::GreyImage& copybook) {
    m_copybook = copybook;
    requestRefresh();
  });
  // A dropped point is one undoable edit of the profiles.
  connect(m_profileEditor, &ProfilePanel::rangeEdited, this,
          [this](const QString& code, int range, ProfileField field, double value) {
            brush::ProfileSet edited = m_profiles;
            auto at = edited.profiles.find(code.toStdString());
            if (at == edited.profiles.end() || range < 0 || range >= int(at->second.ranges.size())) return;
            brush::ProfileRange& r = at->second.ranges[std::size_t(range)];
            double& target = field == ProfileField::Major ? r.major : field == ProfileField::Minor ? r.minor
                           : field == ProfileField::Deviation ? r.deviation : r.angle;
            target = value;
            editProfiles(std::move(edited), tr("%1 range %2 %3 = %4").arg(code).arg(range + 1).arg(fieldName(field)).arg(value, 0, 'f', 2));
          });
  connect(m_profileEditor, &ProfilePanel::codeShown, this, &MainWindow::requestProfileViews);
  connect(m_panel, &CharacterPanel::ruleChosen, this, [this](const QString& rowId) { selectRow(rowId); });
  // The code editor: its buttons and cells become undoable commands.
  connect(m_model, &GridTableModel::gridEdited, this, &MainWindow::showCodes);
  connect(m_codes, &CodesPanel::addRequested, this, [this] {
    bool ok = false;
    const QString code = QInputDialog::getText(this, tr("Add a style code"),
                                               tr("Code (its phase-1 INPUT, then a variant: A1x):"), QLineEdit::Normal,
                                               QString(), &ok);
    if (!ok || code.isEmpty()) return;
    const QString name = QInputDialog::getText(this, tr("Add a style code"), tr("Short name of %1:").arg(code),
                                               QLineEdit::Normal, QString(), &ok);
    if (!ok) return;
    codes::StyleCode entry;
    entry.code = code.toStdString();
    entry.input = entry.code.substr(0, std::min<std::size_t>(2, entry.code.size()));
    entry.name = name.toStdString();
    QString error;
    if (!addCode(entry, &error)) QMessageBox::warning(this, tr("Add a style code"), error);
  });
  connect(m_codes, &CodesPanel::renameRequested, this, [this](const QString& from) {
    bool ok = false;
    const QString to = QInputDialog::getText(this, tr("Rename a style code"), tr("New code for %1:").arg(from),
                                             QLineEdit::Normal, from, &ok);
    QString error;
    if (ok && to != from && !renameCode(from, to, &error)) QMessageBox::warning(this, tr("Rename a style code"), error);
  });
  connect(m_codes, &CodesPanel::retireRequested, this, [this](const QString& code) {
    QString error;
    if (!retireCode(code, &error)) QMessageBox::warning(this, tr("Retire a style code"), error);
  });
  // Queued: applying the edit refills the table, whose item is emitting this signal.
  connect(
      m_codes, &CodesPanel::fieldEdited, this,
      [this](const QString& code, int column, const QString& text) {
        QString error;
        if (!editCode(code, column, text, &error)) {
          QMessageBox::warning(this, tr("Edit a style code"), error);
          showCodes();
        }
      },
      Qt::QueuedConnection);
  // Labelling (issue 19): the segment chosen in the result pane, the tile
  // chosen in the gallery, the item chosen in the ask queue.
  connect(m_panel, &CharacterPanel::segmentChosen, this, &MainWindow::targetResultSegment);
  connect(m_resultBar, &LabelBar::labelChosen, this, [this](const QString& code) {
    if (m_resultSegment >= 0) labelShownSegment(m_resultSegment + 1, code);
  });
  connect(m_gallery, &GalleryPanel::tileChosen, this, &MainWindow::targetGalleryTile);
  connect(m_gallery->labelBar(), &LabelBar::labelChosen, this, [this](const QString& code) {
    const int k = m_gallery->tiles()->currentRow();
    if (const GalleryTile* t = m_gallery->tile(k)) {
      labelSegment(t->character, t->segment + 1, t->stroke + 1, t->attributes, code);
      targetGalleryTile(k);
    }
  });
  connect(m_ask, &AskPanel::itemChosen, this, &MainWindow::targetAskItem);
  connect(m_ask, &AskPanel::itemOpened, this, [this](int k) {
    const AskItem* item = m_ask->item(k);
    if (!item) return;
    std::string character;
    int segment = 0;
    if (!splitSegmentLabel(item->label, character, segment)) return;
    m_pendingSegment = segment - 1;
    showCharacter(QString::fromStdString(character));
  });
  connect(m_ask->labelBar(), &LabelBar::labelChosen, this, [this](const QString& code) {
    const int at = m_ask->currentRow();
    const AskItem* item = m_ask->item(at);
    if (!item) return;
    std::string character;
    int segment = 0;
    if (!splitSegmentLabel(item->label, character, segment)) return;
    labelSegment(character, segment, item->stroke, item->attributes, code);
    // On to the next: the expert labels the queue one key at a time.
    if (at + 1 < m_ask->count()) m_ask->setCurrentRow(at + 1);
  });
  connect(m_askDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
    if (visible) requestAskQueue();
  });

  Diagnostics diags;
  if (auto model = engine::StrokeModel::load(m_paths.modelPath, diags))
    m_phase1 = std::make_shared<const engine::StrokeModel>(std::move(*model));
  if (std::optional<brush::Font> font = brush::openDefaultKaiFont()) m_font = std::move(*font);
  m_log->add(diags, tr("phase 1"));
}

MainWindow::~MainWindow() = default;

QDockWidget* MainWindow::addPanel(const QString& title, const QString& name, QWidget* widget, Qt::DockWidgetArea area) {
  auto* dock = new QDockWidget(title, this);
  dock->setObjectName(name);  // saveState() keys the layout by it
  dock->setWidget(widget);
  addDockWidget(area, dock);
  m_docks.push_back(dock);
  return dock;
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New from pack…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Style pack"), QString::fromStdString(m_paths.stylesDir.string()));
    QString error;
    if (!dir.isEmpty() && !openPack(dir, &error)) QMessageBox::warning(this, tr("Style pack"), error);
  });
  file->addAction(tr("&Open project…"), QKeySequence::Open, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(), tr("Bifa projects (*.bifa)"));
    QString error;
    if (!path.isEmpty() && !openProject(path, &error)) QMessageBox::warning(this, tr("Open project"), error);
  });
  m_recent = file->addMenu(tr("Open &recent"));
  rebuildRecentMenu();
  file->addAction(tr("&Save project as…"), QKeySequence::SaveAs, this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save project"), QString(), tr("Bifa projects (*.bifa)"));
    QString error;
    if (!path.isEmpty() && !saveProjectAs(path, &error)) QMessageBox::warning(this, tr("Save project"), error);
  });
  file->addSeparator();
  file->addAction(tr("&Import grid CSV…"), this, &MainWindow::importGrid);
  file->addAction(tr("&Export grid CSV…"), this, &MainWindow::exportGrid);
  const auto exporter = [this](const QString& title, const QString& filter, auto how) {
    return [this, title, filter, how] {
      const QString path = QFileDialog::getSaveFileName(this, title, QString(), filter);
      QString error;
      if (!path.isEmpty() && !(this->*how)(path, &error)) QMessageBox::warning(this, title, error);
    };
  };
  file->addAction(tr("Export the &result…"), this,
                  exporter(tr("Export the result"), tr("PNG, SVG or PDF (*.png *.svg *.pdf)"), &MainWindow::exportResult));
  file->addAction(tr("Export the &sheet…"), this,
                  exporter(tr("Export the sheet"), tr("PNG or PDF (*.png *.pdf)"), &MainWindow::exportSheet));
  file->addAction(tr("Export a &page…"), this, [this] {
    const QString text = QInputDialog::getText(this, tr("Export a page"), tr("Characters, in reading order:"),
                                               QLineEdit::Normal, m_shownText);
    if (text.isEmpty()) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export a page"), QString(), tr("PNG or PDF (*.png *.pdf)"));
    QString error;
    if (!path.isEmpty() && !exportPage(text, path, 3, true, &error)) QMessageBox::warning(this, tr("Export a page"), error);
  });
  file->addAction(tr("Export the rule &pack…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the rule pack into"));
    QString error;
    if (!dir.isEmpty() && !exportPack(dir, &error)) QMessageBox::warning(this, tr("Export the rule pack"), error);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = m_undo->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = m_undo->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  buildGridMenu(menuBar()->addMenu(tr("&Rules")));

  QMenu* labels = menuBar()->addMenu(tr("&Labels"));
  labels->addAction(tr("&Import labels CSV…"), this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import labels"), QString(), tr("bifa-labels CSV (*.csv)"));
    QString error;
    if (!path.isEmpty() && !importLabels(path, &error)) QMessageBox::warning(this, tr("Import labels"), error);
  });
  labels->addAction(tr("&Export labels CSV…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export labels"), QString(), tr("bifa-labels CSV (*.csv)"));
    QString error;
    if (!path.isEmpty() && !exportLabels(path, &error)) QMessageBox::warning(this, tr("Export labels"), error);
  });
  labels->addAction(tr("Show the &ask queue"), this, [this] { showPanel(QStringLiteral("ask")); });

  QMenu* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* dock : m_docks) view->addAction(dock->toggleViewAction());
}

void MainWindow::buildGridMenu(QMenu* rules) {
  QAction* add = rules->addAction(tr("&Add rule"), this, [this] {
    const int r = currentRow();
    m_model->insertRows(r < 0 ? m_model->rowCount() : r + 1, 1);
  });
  QAction* duplicate = rules->addAction(tr("&Duplicate rule"), this, [this] { m_model->duplicateRow(currentRow()); });
  QAction* remove = rules->addAction(tr("&Remove rule"), this, [this] {
    if (currentRow() >= 0) m_model->removeRows(currentRow(), 1);
  });
  QAction* up = rules->addAction(tr("Move &up"), this, [this] {
    const int r = currentRow();
    if (m_model->moveRow(r, r - 1)) m_table->setCurrentIndex(m_model->index(r - 1, m_table->currentIndex().column()));
  });
  QAction* down = rules->addAction(tr("Move do&wn"), this, [this] {
    const int r = currentRow();
    if (m_model->moveRow(r, r + 1)) m_table->setCurrentIndex(m_model->index(r + 1, m_table->currentIndex().column()));
  });
  duplicate->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
  remove->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Delete));
  up->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Up));
  down->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Down));
  // The same actions on a row's context menu.
  connect(m_table, &QWidget::customContextMenuRequested, this, [=, this](const QPoint& at) {
    QMenu menu;
    const QModelIndex at_ = m_table->indexAt(at);
    if (at_.isValid()) {
      const QString id = QString::fromStdString(m_model->grid().rows[std::size_t(at_.row())].id);
      menu.addAction(tr("Show strokes that fire %1").arg(id), this, [this, id] {
        showPanel(QStringLiteral("gallery"));
        showGallery(id);
      });
      menu.addAction(tr("Show the overlaps and gaps of %1").arg(id), this, [this, id] {
        showPanel(QStringLiteral("validation"));
        if (!m_validation->selectFindingOf(id)) statusBar()->showMessage(tr("%1 is in no finding").arg(id));
      });
      QAction* why = menu.addAction(tr("Why not %1, for the segment chosen?").arg(id), this, [this, id] {
        showPanel(QStringLiteral("result"));
        statusBar()->showMessage(m_panel->whyNot(id));
      });
      why->setEnabled(m_panel->highlighted() >= 0);
      menu.addSeparator();
    }
    menu.addActions({add, duplicate, remove, up, down});
    menu.exec(m_table->viewport()->mapToGlobal(at));
  });
}

int MainWindow::currentRow() const {
  return m_table->currentIndex().isValid() ? m_table->currentIndex().row() : -1;
}

bool MainWindow::openPack(const QString& nameOrDir, QString* error) {
  inference::StylePackLoad load = inference::loadStylePack(nameOrDir.toStdString(), m_paths.stylesDir);
  if (!load.ok()) return fail(error, joined(load.diagnostics));
  grids::Grid grid = load.pack.grid;
  if (!startPack(std::move(load), std::move(grid), error)) return false;
  m_labels.clear();
  showLabels();
  m_log->add(logEvent("workbench.opened", tr("started from pack %1 (%2 rules), no project")
                                           .arg(QString::fromStdString(m_pack->name))
                                           .arg(m_model->rowCount())),
             tr("pack"));
  setWindowTitle(tr("Bifa workbench — %1 (no project)").arg(QString::fromStdString(m_pack->name)));
  return true;
}

bool MainWindow::startPack(inference::StylePackLoad load, grids::Grid grid, QString* error,
                           std::optional<brush::ProfileSet> edited, std::optional<codes::StyleCodeList> editedCodes) {
  // The project's edited codes, if it has them, replace the pack's list.
  if (editedCodes) {
    load.pack.codes = std::move(*editedCodes);
    load.pack.codesCsv = grids::writeStyleCodes(load.pack.codes);
  }
  brush::ProfileSet profiles;
  if (!load.pack.profilesPath.empty()) {
    brush::StylePackParseResult parsed = brush::loadStylePack(load.pack.profilesPath.string(), load.pack.codes);
    if (hasErrors(parsed.diagnostics)) return fail(error, joined(parsed.diagnostics));
    profiles = std::move(parsed.pack);
  }
  // From here on the window shows the new grid: the old project, if any,
  // must not receive its autosaves.
  m_project.reset();
  m_projectPath.clear();
  m_log->add(load.diagnostics, tr("pack"));
  m_pack = std::move(load.pack);
  // A new worker (and CLIPS session) per pack; the old one finishes first.
  // The pack's sample strokes, read as `bifa render` reads them.
  m_samples = {};
  if (!m_pack->directory.empty()) {
    pipeline::StyleLoad style = pipeline::loadStyle(m_pack->directory.string(), m_paths.stylesDir);
    if (style.style) m_samples = std::move(style.style->samples);
    else m_log->add(style.diagnostics, tr("pack"));
  }
  m_worker = std::make_unique<RefreshWorker>(
      EditSession(*m_pack, profiles, engine::Analyzer(m_phase1), m_paths.dataDir, m_samples));
  // The project's edited profiles, if it has them; the pack's own stay the
  // "shipped" ones the fidelity compares with.
  m_profiles = edited ? std::move(*edited) : std::move(profiles);
  m_worker->setProfiles(m_profiles);
  m_profileEditor->setProfiles(m_profiles);
  connect(m_worker.get(), &RefreshWorker::refreshed, this, &MainWindow::onRefreshed);
  connect(m_worker.get(), &RefreshWorker::corpusReportReady, this, [this](const std::shared_ptr<const CorpusReport>& report) {
    showFindings(report->report);
    m_charts->showCorpus(*report);
    const inference::CorpusCoverage& c = report->coverage;
    m_log->add(logEvent("workbench.corpus-report",
                     tr("over %1 corpus characters, %2 segments: %3% one style, %4% none, %5% conflicting (%6 ms)")
                         .arg(c.characters)
                         .arg(c.segments)
                         .arg(c.percent(c.single + c.agreeing), 0, 'f', 2)
                         .arg(c.percent(c.none), 0, 'f', 2)
                         .arg(c.percent(c.conflicting), 0, 'f', 2)
                         .arg(report->milliseconds, 0, 'f', 0)),
               tr("corpus"));
  });
  connect(m_worker.get(), &RefreshWorker::findingPictureReady, this,
          [this](const std::shared_ptr<const FindingPicture>& picture) { m_validation->showPicture(*picture); });
  connect(m_worker.get(), &RefreshWorker::profilePreviewReady, this,
          [this](const std::shared_ptr<const ProfilePreview>& p) { m_profileEditor->showPreview(*p); });
  connect(m_worker.get(), &RefreshWorker::codeFidelityReady, this,
          [this](const std::shared_ptr<const CodeFidelity>& f) { m_profileEditor->showFidelity(*f); });
  connect(m_worker.get(), &RefreshWorker::askQueueReady, this, [this](const std::shared_ptr<const AskQueue>& queue) {
    m_ask->show(*queue);
    m_log->add(queue->diagnostics, tr("ask"));
  });
  connect(m_worker.get(), &RefreshWorker::galleryReady, this, [this](const std::shared_ptr<const GalleryPage>& page) {
    m_gallery->show(*page);
    showLabels();
    m_log->add(page->diagnostics, tr("gallery"));
  });
  m_undo->clear();
  m_reportedGrid.reset();
  m_model->setCodes(m_pack->codes);
  m_model->setGrid(std::move(grid));  // emits gridEdited: the first refresh
  m_undo->setClean();
  return true;
}

bool MainWindow::openProject(const QString& path, QString* error) {
  Diagnostics d;
  std::optional<project::Project> p = project::Project::open(path.toStdString(), d, project::OpenMode::OpenExisting);
  if (!p) return fail(error, joined(d));
  const std::vector<std::string> names = p->gridNames();
  if (names.empty()) return fail(error, tr("%1: the project holds no grid").arg(path));
  std::optional<project::Grid> stored = p->grid(names.front(), d);
  if (!stored) return fail(error, joined(d));
  const std::string packName = stored->stylePack.empty() ? "yan" : stored->stylePack;
  inference::StylePackLoad load = inference::loadStylePack(packName, m_paths.stylesDir);
  if (!load.ok()) return fail(error, tr("%1 names the style pack '%2', which does not load:\n%3")
                                         .arg(path, QString::fromStdString(packName), joined(load.diagnostics)));
  // The codes as edited in the workbench (issue 19), stored beside the profiles.
  std::optional<codes::StyleCodeList> editedCodes;
  if (const std::optional<project::Blob> blob = p->blob(project::BlobKind::Profile, std::string(grids::kStyleCodesFile))) {
    grids::StyleCodesRead read =
        grids::readStyleCodes(std::string_view(reinterpret_cast<const char*>(blob->data.data()), blob->data.size()),
                              path.toStdString() + ":codes.csv", "project " + QFileInfo(path).fileName().toStdString());
    if (!read.ok()) return fail(error, joined(read.diagnostics));
    editedCodes = std::move(read.codes);
  }
  const grids::CsvImport parsed =
      project::toGrid(*stored, path.toStdString() + ":" + names.front(), editedCodes ? *editedCodes : load.pack.codes);
  std::optional<brush::ProfileSet> edited;
  if (const std::optional<project::Blob> blob = p->blob(project::BlobKind::Profile, "profiles.json")) {
    brush::StylePackParseResult profileBlob =
        brush::parseStylePack(std::string_view(reinterpret_cast<const char*>(blob->data.data()), blob->data.size()),
                              path.toStdString() + ":profiles.json", editedCodes ? *editedCodes : load.pack.codes);
    if (!profileBlob.ok()) return fail(error, joined(profileBlob.diagnostics));
    edited = std::move(profileBlob.pack);
  }
  // The labels as induction would read them: a snapshot that does not read
  // is left out (and logged), the rest is kept as stored.
  const std::vector<project::StoredLabel> storedLabels = p->labels();
  const induction::LabelSet labelSet = labelSetOf(storedLabels, path.toStdString(), editedCodes ? *editedCodes : load.pack.codes);
  if (!startPack(std::move(load), parsed.grid, error, std::move(edited), std::move(editedCodes))) return false;
  m_log->add(parsed.diagnostics, tr("project"));
  m_log->add(labelSet.diagnostics, tr("labels"));
  m_labels.clear();
  for (const project::StoredLabel& l : storedLabels) m_labels[{l.character, l.segment}] = l;
  showLabels();
  m_project = std::move(p);
  m_projectPath = path;
  m_projectGrid = names.front();
  m_log->add(logEvent("workbench.opened", tr("opened project %1: grid %2 (%3 rules), pack %4%5")
                                           .arg(path, QString::fromStdString(m_projectGrid))
                                           .arg(m_model->rowCount())
                                           .arg(QString::fromStdString(m_pack->name))
                                           .arg(edited ? tr(", with its edited profiles") : QString()) +
                                           tr("; %n labelled segment(s)", nullptr, int(m_labels.size()))),
             tr("project"));
  rememberProject(path);
  setWindowTitle(tr("Bifa workbench — %1 (%2)").arg(QFileInfo(path).fileName(), QString::fromStdString(m_projectGrid)));
  return true;
}

bool MainWindow::saveProjectAs(const QString& path, QString* error) {
  Diagnostics d;
  std::optional<project::Project> p = project::Project::open(path.toStdString(), d, project::OpenMode::OpenOrCreate);
  if (!p) return fail(error, joined(d));
  project::Grid stored = project::fromGrid(m_model->grid());
  stored.stylePack = m_pack ? m_pack->name : std::string();
  if (m_pack && !p->saveStylePack({m_pack->name, m_pack->description, m_pack->version}, d))
    return fail(error, joined(d));
  if (!p->saveGrid(stored, d)) return fail(error, joined(d));
  const std::string json = brush::toJson(m_profiles);
  if (!p->saveBlob(project::BlobKind::Profile, {"profiles.json", "application/json", {json.begin(), json.end()}}, d))
    return fail(error, joined(d));
  if (const std::string csv = codesCsvToSave();
      !csv.empty() && !p->saveBlob(project::BlobKind::Profile, {std::string(grids::kStyleCodesFile), "text/csv", {csv.begin(), csv.end()}}, d))
    return fail(error, joined(d));
  std::vector<project::StoredLabel> labels;
  for (const auto& [key, label] : m_labels) labels.push_back(label);
  if (!p->replaceLabels(labels, d)) return fail(error, joined(d));
  m_project = std::move(p);
  m_projectPath = path;
  m_projectGrid = stored.name;
  m_undo->setClean();
  rememberProject(path);
  setWindowTitle(tr("Bifa workbench — %1 (%2)").arg(QFileInfo(path).fileName(), QString::fromStdString(m_projectGrid)));
  statusBar()->showMessage(tr("saved to %1").arg(path));
  m_log->add(logEvent("workbench.saved", tr("saved the grid and profiles to %1; every edit is saved there from now on").arg(path)),
             tr("project"));
  return true;
}

// Every committed edit (a push, an undo, a redo) is saved at once: to the
// project in one SQLite transaction, or without a project to the autosave
// CSV. A kill loses nothing that the undo stack held.
void MainWindow::autosave() {
  if (m_project) {
    Diagnostics d;
    project::Grid stored = project::fromGrid(m_model->grid());
    stored.name = m_projectGrid;
    stored.stylePack = m_pack ? m_pack->name : std::string();
    const std::string json = brush::toJson(m_profiles);
    const project::Blob profiles{"profiles.json", "application/json", std::vector<std::uint8_t>(json.begin(), json.end())};
    const std::string csv = codesCsvToSave();
    const project::Blob codes{std::string(grids::kStyleCodesFile), "text/csv", std::vector<std::uint8_t>(csv.begin(), csv.end())};
    if (m_project->saveGrid(stored, d) && m_project->saveBlob(project::BlobKind::Profile, profiles, d) &&
        (csv.empty() || m_project->saveBlob(project::BlobKind::Profile, codes, d)))
      m_undo->setClean();
    else m_log->add(d, tr("autosave"));
    return;
  }
  QString error;
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
  if (writeAutosave(dir, m_model->grid(), &error).isEmpty())
    m_log->add({{Severity::Warning, "workbench.autosave", error.toStdString(), {}}}, tr("autosave"));
}

void MainWindow::rememberProject(const QString& path) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentProjects")).toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > 8) recent.removeLast();
  settings.setValue(QStringLiteral("recentProjects"), recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  if (!m_recent) return;
  m_recent->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentProjects")).toStringList();
  for (const QString& path : recent)
    m_recent->addAction(path, this, [this, path] {
      QString error;
      if (!openProject(path, &error)) QMessageBox::warning(this, tr("Open project"), error);
    });
  m_recent->setEnabled(!recent.isEmpty());
}

void MainWindow::importGrid() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Import grid"), QString(), tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  grids::CsvImport parsed = grids::importCsvFile(path.toStdString(), m_model->grid().name, m_model->codes());
  m_log->add(parsed.diagnostics, tr("import"));
  if (hasErrors(parsed.diagnostics) && parsed.grid.rows.empty()) {
    QMessageBox::warning(this, tr("Import grid"), joined(parsed.diagnostics));
    return;
  }
  m_model->replaceGrid(std::move(parsed.grid), tr("import %1").arg(QFileInfo(path).fileName()));
}

void MainWindow::exportGrid() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Export grid"), QString(), tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  const Diagnostics d = geometry::writeFileAtomic(path.toStdString(), grids::exportCsv(m_model->grid()));
  if (hasErrors(d)) QMessageBox::warning(this, tr("Export grid"), joined(d));
}

namespace {

// A grey image on a PDF page of its own size (72 dpi: one pixel a point).
bool writePdf(const QString& path, const QImage& image, QString* error) {
  QPdfWriter pdf(path);
  pdf.setResolution(72);
  pdf.setPageSize(QPageSize(QSizeF(image.width(), image.height()), QPageSize::Point));
  pdf.setPageMargins({0, 0, 0, 0});
  QPainter painter;
  if (!painter.begin(&pdf)) return fail(error, QObject::tr("%1: cannot write a PDF there").arg(path));
  painter.drawImage(QRectF(0, 0, image.width(), image.height()), image);
  return painter.end() || fail(error, QObject::tr("%1: the PDF was not finished").arg(path));
}

bool writeImage(const QString& path, const geometry::GreyImage& image, QString* error) {
  if (path.endsWith(QStringLiteral(".pdf"), Qt::CaseInsensitive)) return writePdf(path, toQImage(image), error);
  const Diagnostics d = brush::writePng(path.toStdString(), image);
  return !hasErrors(d) || fail(error, joined(d));
}

}  // namespace

bool MainWindow::exportResult(const QString& path, QString* error) {
  if (!m_shown || !m_shown->refresh.styled) return fail(error, tr("no character is shown"));
  if (path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive)) {
    pipeline::Style draw;
    draw.name = m_pack ? m_pack->name : std::string();
    draw.profiles = m_profiles;
    draw.samples = m_samples;
    const pipeline::Rendered svg = pipeline::renderStyled(*m_shown->refresh.styled, draw, 400, /*withSvg=*/true);
    const Diagnostics d = geometry::writeFileAtomic(path.toStdString(), svg.svg);
    return !hasErrors(d) || fail(error, joined(d));
  }
  return writeImage(path, m_shown->refresh.result, error);
}

bool MainWindow::exportSheet(const QString& path, QString* error) {
  if (!m_shown || !m_shown->refresh.styled) return fail(error, tr("no character is shown"));
  Diagnostics d;
  const geometry::GreyImage sheet = pipeline::characterSheet(
      *m_shown->refresh.styled, m_shown->traces, m_copybook, m_shown->refresh.result, m_font.isOpen() ? &m_font : nullptr,
      m_pack ? m_pack->name : std::string(), "copybook", d);
  if (hasErrors(d)) return fail(error, joined(d));
  return writeImage(path, sheet, error);
}

bool MainWindow::exportPage(const QString& text, const QString& path, int columns, bool withCopybook, QString* error) {
  if (!m_worker) return fail(error, tr("no pack is open"));
  if (text.isEmpty()) return fail(error, tr("the page has no characters"));
  pipeline::PageOptions options;
  options.columns = columns;
  options.withCopybook = withCopybook;
  options.guide = brush::Guide::Mi;
  std::shared_ptr<const PageResult> page;
  const QMetaObject::Connection once =
      connect(m_worker.get(), &RefreshWorker::pageReady, this, [&page](std::shared_ptr<const PageResult> p) { page = std::move(p); });
  m_worker->requestPage(m_model->grid(), text.toStdString(), options);
  const bool done = settle(120000);
  disconnect(once);
  if (!done || !page) return fail(error, tr("the page was not drawn in time"));
  m_log->add(page->diagnostics, tr("page"));
  if (hasErrors(page->diagnostics) || page->image.width == 0) return fail(error, joined(page->diagnostics));
  return writeImage(path, page->image, error);
}

bool MainWindow::exportPack(const QString& dir, QString* error) {
  if (!m_pack) return fail(error, tr("no pack is open"));
  inference::RulePack pack = *m_pack;
  pack.grid = m_model->grid();
  pack.gridCsv = grids::exportCsv(pack.grid);
  pack.codes = m_model->codes();
  pack.codesCsv = codesCsvToSave();
  Diagnostics d = inference::exportFolder(pack, dir.toStdString());
  if (hasErrors(d)) return fail(error, joined(d));
  // The profiles as edited replace the pack's own file.
  if (!pack.profilesPath.empty()) {
    d = geometry::writeFileAtomic(std::filesystem::path(dir.toStdString()) / "profiles.json", brush::toJson(m_profiles));
    if (hasErrors(d)) return fail(error, joined(d));
  }
  return true;
}

void MainWindow::applyFixes(bool selectedOnly) {
  validation::ValidationReport report = m_validation->report();
  if (selectedOnly) {
    const int at = m_validation->currentFinding();
    if (at < 0) return;
    report.findings = {report.findings[std::size_t(at)]};
  }
  const std::vector<validation::FixProposal> fixes = validation::proposeFixes(m_model->grid(), report);
  if (fixes.empty()) {
    statusBar()->showMessage(tr("no fix to propose for %1").arg(selectedOnly ? tr("this finding") : tr("these findings")));
    return;
  }
  // One undoable command, however many rows the fixes touch.
  m_model->replaceGrid(validation::applyFixes(m_model->grid(), fixes),
                       fixes.size() == 1 ? tr("fix: %1").arg(QString::fromStdString(fixes[0].description))
                                         : tr("apply %1 fixes").arg(fixes.size()));
}

bool MainWindow::setCell(const QString& rowId, const QString& column, const QString& text) {
  const int r = m_model->rowOf(rowId.toStdString());
  for (int c = 0; c < m_model->columnCount(); ++c)
    if (r >= 0 && m_model->headerData(c, Qt::Horizontal).toString() == column)
      return m_model->setData(m_model->index(r, c), text);
  return false;
}

void MainWindow::editProfiles(brush::ProfileSet profiles, const QString& what) {
  m_undo->push(new ProfilesCommand(this, m_profiles, std::move(profiles), what));
}

void MainWindow::applyProfiles(brush::ProfileSet profiles) {
  m_profiles = std::move(profiles);
  m_profileEditor->setProfiles(m_profiles);
  if (!m_worker) return;
  m_worker->setProfiles(m_profiles);
  requestRefresh();
  requestProfileViews(m_profileEditor->code());
}

void MainWindow::requestProfileViews(const QString& code) {
  if (!m_worker || code.isEmpty()) return;
  m_worker->requestProfilePreview(m_model->grid(), code.toStdString());
  m_worker->requestCodeFidelity(m_model->grid(), code.toStdString());
}

bool MainWindow::selectRow(const QString& rowId) {
  const int r = m_model->rowOf(rowId.toStdString());
  if (r < 0) return false;
  m_table->setCurrentIndex(m_model->index(r, 0));
  m_table->selectRow(r);
  m_table->scrollTo(m_model->index(r, 0));
  return true;
}

void MainWindow::showGallery(const QString& rowId, int page) {
  if (!m_worker) return;
  m_gallery->showPending(rowId);
  m_worker->requestGallery(m_model->grid(), rowId.toStdString(), page);
}

const codes::StyleCodeList& MainWindow::styleCodes() const { return m_model->codes(); }

std::string MainWindow::codesCsvToSave() const {
  const bool declared = (m_pack && m_pack->declaresCodes()) || !m_model->codes().isFigure45();
  return declared ? grids::writeStyleCodes(m_model->codes()) : std::string();
}

void MainWindow::showCodes() { m_codes->show(m_model->codes(), m_model->grid(), m_profiles); }

void MainWindow::pushCodeState(CodeState after, const QString& what) {
  m_undo->push(new CodesCommand(this, {m_model->codes(), m_model->grid(), m_profiles}, std::move(after), what));
}

void MainWindow::applyCodeState(CodeState state) {
  m_model->setCodes(state.codes);
  if (m_pack) m_pack->codes = state.codes;
  if (m_worker) m_worker->setCodes(state.codes);
  m_profiles = std::move(state.profiles);
  m_profileEditor->setProfiles(m_profiles);
  if (m_worker) m_worker->setProfiles(m_profiles);
  if (state.grid != m_model->grid()) m_model->applyGrid(std::move(state.grid));  // emits gridEdited: a refresh
  else requestRefresh();
  showCodes();
}

bool MainWindow::addCode(const codes::StyleCode& entry, QString* error) {
  CodeState after{m_model->codes(), m_model->grid(), m_profiles};
  // After the last code of the same INPUT, so the list stays grouped.
  std::size_t at = after.codes.size();
  for (std::size_t i = 0; i < after.codes.size(); ++i)
    if (after.codes.entries()[i].input == entry.input) at = i + 1;
  if (std::optional<std::string> why = after.codes.add(entry, at)) return fail(error, QString::fromStdString(*why));
  // Its own profile from the start: the one its INPUT's segments fall back to.
  if (!after.profiles.profiles.count(entry.code))
    if (const auto base = after.profiles.profiles.find(entry.input); base != after.profiles.profiles.end()) {
      brush::StrokeProfile p = base->second;
      p.code = entry.code;
      p.description = entry.name;
      after.profiles.profiles.emplace(entry.code, std::move(p));
    }
  pushCodeState(std::move(after), tr("add code %1").arg(QString::fromStdString(entry.code)));
  m_codes->selectCode(QString::fromStdString(entry.code));
  return true;
}

bool MainWindow::renameCode(const QString& from, const QString& to, QString* error) {
  CodeState after{m_model->codes(), m_model->grid(), m_profiles};
  const std::string f = from.toStdString(), t = to.toStdString();
  if (std::optional<std::string> why = after.codes.rename(f, t)) return fail(error, QString::fromStdString(*why));
  int rows = 0;
  for (grids::Row& row : after.grid.rows)
    if (row.style == f) {
      row.style = t;
      ++rows;
    }
  if (auto node = after.profiles.profiles.extract(f)) {
    node.key() = t;
    node.mapped().code = t;
    after.profiles.profiles.insert(std::move(node));
  }
  pushCodeState(std::move(after), tr("rename code %1 to %2 (%3 rows)").arg(from, to).arg(rows));
  m_codes->selectCode(to);
  return true;
}

bool MainWindow::retireCode(const QString& code, QString* error) {
  const std::string c = code.toStdString();
  if (!m_model->codes().contains(c)) return fail(error, tr("%1 is not in the pack's list").arg(code));
  if (const std::vector<std::string> rows = m_model->rowsConcluding(c); !rows.empty()) {
    QStringList ids;
    for (const std::string& r : rows) ids << QString::fromStdString(r);
    return fail(error, tr("%1 is concluded by %2: change or remove those rows first").arg(code, ids.join(QStringLiteral(", "))));
  }
  CodeState after{m_model->codes(), m_model->grid(), m_profiles};
  (void)after.codes.retire(c);
  after.profiles.profiles.erase(c);
  pushCodeState(std::move(after), tr("retire code %1").arg(code));
  return true;
}

bool MainWindow::editCode(const QString& code, int column, const QString& text, QString* error) {
  const codes::StyleCode* e = m_model->codes().find(code.toStdString());
  if (e == nullptr) return fail(error, tr("%1 is not in the pack's list").arg(code));
  codes::StyleCode edited = *e;
  std::string& field = column == CodesPanel::kName          ? edited.name
                       : column == CodesPanel::kDescription ? edited.description
                       : column == CodesPanel::kExample     ? edited.example
                                                            : edited.code;
  if (&field == &edited.code) return fail(error, tr("only the name, description and example are edited in place"));
  if (field == text.toStdString()) return true;
  field = text.toStdString();
  CodeState after{m_model->codes(), m_model->grid(), m_profiles};
  if (std::optional<std::string> why = after.codes.replace(edited.code, edited)) return fail(error, QString::fromStdString(*why));
  pushCodeState(std::move(after), tr("%1 %2 = %3").arg(code, column == CodesPanel::kName ? tr("name") : column == CodesPanel::kDescription ? tr("description") : tr("example"), text));
  return true;
}

bool MainWindow::showPanel(const QString& name) {
  if (name == QStringLiteral("grid")) {
    m_table->setFocus();
    return true;
  }
  for (QDockWidget* dock : m_docks)
    if (dock->objectName() == name) {
      dock->show();
      dock->raise();
      return true;
    }
  return false;
}

bool MainWindow::settle(int timeoutMs) { return !m_worker || m_worker->waitIdle(timeoutMs); }

void MainWindow::restoreLayout() {
  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("windowState")).toByteArray());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  QSettings settings;
  settings.setValue(QStringLiteral("geometry"), saveGeometry());
  settings.setValue(QStringLiteral("windowState"), saveState());
  event->accept();
}

void MainWindow::showCharacter(const QString& text) {
  if (text.isEmpty()) return;
  const corpus::CharacterLoad load = corpus::loadCharacter(m_paths.dataDir, text.left(text.size() > 1 && text[0].isHighSurrogate() ? 2 : 1).toStdString());
  if (!load.character) {
    m_log->add(load.diagnostics, tr("corpus"));
    statusBar()->showMessage(load.diagnostics.empty() ? QString() : QString::fromStdString(format(load.diagnostics[0])));
    return;
  }
  m_traces = corpus::tracesOf(*load.character);
  m_shownText = text;
  m_copybook = brush::copybookGlyph(m_traces.id, m_font.isOpen() ? &m_font : nullptr, 400);
  m_tracing->setTraces(m_traces);
  m_tracing->setCopybook(m_copybook);
  if (m_character->text() != text) m_character->setText(text);
  m_resultSegment = -1;
  m_resultBar->clearTarget(tr("Choose a segment (its line, or in a pane) to label it"));
  requestRefresh();
}

void MainWindow::stateStrokeName(int stroke, int strokeClass) {
  if (stroke < 0 || stroke >= int(m_traces.strokes.size())) return;
  std::optional<engine::StrokeClass>& stated = m_traces.strokes[std::size_t(stroke)].statedName;
  if (strokeClass >= 0 && strokeClass < engine::kStrokeClassCount) stated = engine::StrokeClass(strokeClass);
  else stated.reset();
  m_tracing->setTraces(m_traces);
  requestRefresh();
}

void MainWindow::requestRefresh() {
  if (m_worker) m_worker->request(m_model->grid(), m_traces);
}

void MainWindow::onRefreshed(const std::shared_ptr<const RefreshResult>& result) {
  const Refresh& r = result->refresh;
  m_shown = result;
  // Keyed on the grid, not on r.gridChanged: the refresh that compiled a
  // grid may have been superseded before it was shown.
  if (!m_reportedGrid || *m_reportedGrid != m_model->grid()) {
    m_reportedGrid = m_model->grid();
    m_log->add(r.diagnostics, tr("compile"));
    m_log->add(logEvent("workbench.compiled",
                     r.compiled ? tr("%1 rules compiled; validation: %2 errors, %3 warnings, %4 notes")
                                      .arg(m_model->rowCount())
                                      .arg(r.report.count(Severity::Error))
                                      .arg(r.report.count(Severity::Warning))
                                      .arg(r.report.count(Severity::Info))
                                : tr("the grid does not compile: every segment takes its base code")),
               tr("compile"));
    // The exact findings at once; ranked by the corpus when its report is in.
    showFindings(r.report);
    if (m_worker) m_worker->requestCorpusReport(m_model->grid());
  }
  if (r.styled) {
    m_panel->show(m_copybook, result->traces, r);
    m_charts->showCharacter(*r.styled, m_shownText);
    showLabels();
    if (m_pendingSegment >= 0) {
      const int k = std::exchange(m_pendingSegment, -1);
      showPanel(QStringLiteral("result"));
      m_panel->chooseSegment(k);
    } else if (m_resultSegment >= int(r.styled->segments.size())) {
      m_resultSegment = -1;
      m_resultBar->clearTarget(tr("Choose a segment (its line, or in a pane) to label it"));
    } else if (m_resultSegment >= 0) {
      targetResultSegment(m_resultSegment);
    }
  }
  statusBar()->showMessage(r.compiled ? tr("%1 rules compiled; %2 errors, %3 warnings in validation; refreshed in %4 ms")
                                            .arg(m_model->rowCount())
                                            .arg(r.report.count(Severity::Error))
                                            .arg(r.report.count(Severity::Warning))
                                            .arg(r.times.total(), 0, 'f', 1)
                                      : tr("the grid does not compile; see the log"));
}

void MainWindow::showFindings(const validation::ValidationReport& report) {
  std::vector<ValidationPanel::CellProblem> problems;
  for (int r = 0; r < m_model->rowCount(); ++r)
    for (int c = 0; c < m_model->columnCount(); ++c)
      if (!m_model->cellProblem(r, c).isEmpty())
        problems.push_back({QString::fromStdString(m_model->grid().rows[std::size_t(r)].id),
                            m_model->headerData(c, Qt::Horizontal).toString(), m_model->cellProblem(r, c)});
  m_validation->showReport(report, problems);
}

QListWidget* MainWindow::findings() const { return m_validation->list(); }

const geometry::GreyImage& MainWindow::resultImage() const { return m_panel->resultImage(); }

// --- labelled examples (issue 19) -------------------------------------------

std::string MainWindow::shownCharacterKey() const {
  return m_traces.id.empty() ? m_shownText.toStdString() : m_traces.id;
}

QString MainWindow::labelOf(const std::string& character, int segment) const {
  const auto at = m_labels.find({character, segment});
  return at == m_labels.end() ? QString() : QString::fromStdString(at->second.style);
}

std::vector<induction::Example> MainWindow::labelExamples() const {
  std::vector<project::StoredLabel> labels;
  for (const auto& [key, label] : m_labels) labels.push_back(label);
  Diagnostics ignored;  // logged when the project was opened
  return examplesOf(labels, m_projectPath.toStdString(), ignored);
}

bool MainWindow::labelSegment(const std::string& character, int segment, int stroke,
                              const engine::SegmentAttributes& attributes, const QString& code) {
  if (character.empty() || segment < 1) return false;
  const auto at = m_labels.find({character, segment});
  std::optional<project::StoredLabel> before;
  if (at != m_labels.end()) before = at->second;
  std::optional<project::StoredLabel> after;
  if (!code.isEmpty()) {
    // Only the codes the label bar offers: the variants of the segment's INPUT.
    const std::vector<std::string> codes = labelCodesFor(attributes.input, styleCodes());
    if (std::find(codes.begin(), codes.end(), code.toStdString()) == codes.end()) return false;
    project::StoredLabel l;
    l.character = character;
    l.segment = segment;
    l.stroke = std::max(0, stroke);
    l.attributes = induction::attributesJson(attributes);
    l.style = code.toStdString();
    l.labelledAt = QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString();
    if (before && before->style == l.style && before->attributes == l.attributes) return false;
    after = std::move(l);
  } else if (!before) {
    return false;
  }
  m_undo->push(new LabelCommand(this, character, segment, std::move(before), std::move(after)));
  return true;
}

bool MainWindow::labelShownSegment(int segment, const QString& code) {
  const auto& segments = m_panel->segments();
  const auto& explanations = m_panel->explanations();
  if (segment < 1 || segment > int(segments.size()) || segment > int(explanations.size())) return false;
  return labelSegment(shownCharacterKey(), segment, segments[std::size_t(segment - 1)].stroke + 1,
                      explanations[std::size_t(segment - 1)].attributes, code);
}

void MainWindow::applyLabel(const std::string& character, int segment, const std::optional<project::StoredLabel>& label) {
  const std::pair<std::string, int> key{character, segment};
  if (label) m_labels[key] = *label;
  else m_labels.erase(key);
  // Saved at once, as every other committed edit is (autosave).
  if (m_project) {
    Diagnostics d;
    const bool ok = label ? m_project->saveLabel(*label, d)
                          : (!m_project->label(character, segment) || m_project->removeLabel(character, segment, d));
    if (!ok) m_log->add(d, tr("autosave"));
  }
  showLabels();
  if (m_askDock->isVisible()) requestAskQueue();
}

void MainWindow::replaceAllLabels(std::map<std::pair<std::string, int>, project::StoredLabel> labels) {
  m_labels = std::move(labels);
  if (m_project) {
    // One transaction for the whole set (an import may hold thousands).
    std::vector<project::StoredLabel> all;
    for (const auto& [key, label] : m_labels) all.push_back(label);
    Diagnostics d;
    if (!m_project->replaceLabels(all, d)) m_log->add(d, tr("autosave"));
  }
  showLabels();
  if (m_askDock->isVisible()) requestAskQueue();
}

void MainWindow::showLabels() {
  const std::string shown = shownCharacterKey();
  std::vector<QString> perSegment;
  for (int k = 0; k < int(m_panel->segments().size()); ++k) perSegment.push_back(labelOf(shown, k + 1));
  m_panel->setLabels(std::move(perSegment));
  m_gallery->markLabels([this](const std::string& c, int k) { return labelOf(c, k); });
  for (LabelBar* bar : {m_resultBar, m_gallery->labelBar(), m_ask->labelBar()}) bar->setCount(int(m_labels.size()));
  if (m_resultSegment >= 0) targetResultSegment(m_resultSegment);
}

void MainWindow::targetResultSegment(int k) {
  const auto& explanations = m_panel->explanations();
  if (k < 0 || k >= int(explanations.size())) return;
  m_resultSegment = k;
  m_resultBar->setTarget(QStringLiteral("%1#%2").arg(QString::fromStdString(shownCharacterKey())).arg(k + 1),
                         explanations[std::size_t(k)].attributes.input, labelOf(shownCharacterKey(), k + 1), styleCodes());
}

void MainWindow::targetGalleryTile(int k) {
  const GalleryTile* t = m_gallery->tile(k);
  if (!t) return;
  m_gallery->labelBar()->setTarget(QStringLiteral("%1#%2").arg(QString::fromStdString(t->character)).arg(t->segment + 1),
                                   t->attributes.input, labelOf(t->character, t->segment + 1), styleCodes());
}

void MainWindow::targetAskItem(int row) {
  const AskItem* item = m_ask->item(row);
  if (!item) return;
  std::string character;
  int segment = 0;
  if (!splitSegmentLabel(item->label, character, segment)) return;
  m_ask->labelBar()->setTarget(QString::fromStdString(item->label), item->attributes.input, labelOf(character, segment),
                               styleCodes());
}

void MainWindow::requestAskQueue() {
  if (!m_worker) return;
  m_ask->showPending();
  m_worker->requestAskQueue(labelExamples(), 20);
}

bool MainWindow::importLabels(const QString& path, QString* error) {
  const induction::LabelSet set = induction::readLabelsFile(path.toStdString());
  m_log->add(set.diagnostics, tr("labels"));
  // Contradictions and bad rows are the expert's to resolve: nothing is imported.
  if (!set.ok()) return fail(error, joined(set.diagnostics));
  LabelSetCommand::Labels after = m_labels;
  for (const induction::Example& e : set.examples) {
    project::StoredLabel l;
    if (!toStoredLabel(e, l))
      return fail(error, tr("%1:%2: the example has no CHAR and SEGMENT; labels are kept by segment").arg(path).arg(e.line));
    after[{l.character, l.segment}] = l;
  }
  m_undo->push(new LabelSetCommand(this, m_labels, std::move(after),
                                   tr("import %n label(s) from %1", nullptr, int(set.examples.size())).arg(QFileInfo(path).fileName())));
  return true;
}

bool MainWindow::exportLabels(const QString& path, QString* error) {
  const Diagnostics d = geometry::writeFileAtomic(path.toStdString(), induction::writeLabels(labelExamples()));
  return !hasErrors(d) || fail(error, joined(d));
}

void MainWindow::recoverFromError(const QString& what) {
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/autosave");
  QString error;
  const QString saved = writeAutosave(dir, m_model->grid(), &error);
  const QString where = saved.isEmpty() ? tr("The autosave failed (%1); save the grid now.").arg(error)
                                        : tr("The grid is still open and was saved to %1.").arg(saved);
  QMessageBox::critical(this, tr("Internal error"),
                        tr("Bifa hit an internal error: %1\n\n%2\n\nPlease report this with what you were doing.")
                            .arg(what, where));
}

}  // namespace bifa::workbench
