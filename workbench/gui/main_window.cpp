#include "main_window.h"

#include "autosave.h"

#include "character_panel.h"
#include "grid_table_model.h"

#include "bifa/corpus/corpus.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/grids/csv.h"
#include "bifa/validation/validate.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QFileDialog>
#include <QFile>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QStandardPaths>
#include <QPushButton>
#include <QSplitter>
#include <QStatusBar>
#include <QTableView>
#include <QValueAxis>
#include <QVBoxLayout>

#include <map>

namespace bifa::workbench {

MainWindow::MainWindow(WorkbenchPaths paths, QWidget* parent) : QMainWindow(parent), m_paths(std::move(paths)) {
  setWindowTitle(tr("Bifa workbench"));
  m_model = new GridTableModel(this);
  m_table = new QTableView;
  m_table->setModel(m_model);
  m_table->horizontalHeader()->setDefaultSectionSize(72);
  m_findings = new QListWidget;
  m_panel = new CharacterPanel;
  m_character = new QLineEdit(QStringLiteral("永"));
  auto* show = new QPushButton(tr("Infer"));
  m_chart = new QChartView;
  m_chart->setMinimumHeight(180);

  auto* left = new QSplitter(Qt::Vertical);
  left->addWidget(m_table);
  left->addWidget(m_findings);
  left->setStretchFactor(0, 3);
  auto* right = new QWidget;
  auto* rl = new QVBoxLayout(right);
  auto* row = new QHBoxLayout;
  row->addWidget(m_character);
  row->addWidget(show);
  rl->addLayout(row);
  rl->addWidget(m_panel);
  rl->addWidget(m_chart);
  auto* split = new QSplitter;
  split->addWidget(left);
  split->addWidget(right);
  split->setSizes({620, 880});
  setCentralWidget(split);

  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open pack…"), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Style pack"), QString::fromStdString(m_paths.stylesDir.string()));
    if (!dir.isEmpty()) openPack(dir);
  });
  file->addAction(tr("&Save grid as…"), this, [this] { saveGrid(); });
  file->addAction(tr("&Quit"), this, &QWidget::close);
  QMenu* edit = menuBar()->addMenu(tr("&Rules"));
  edit->addAction(tr("Add rule"), this, [this] {
    const int at = m_table->currentIndex().isValid() ? m_table->currentIndex().row() + 1 : m_model->rowCount();
    m_model->insertRows(at, 1);
  });
  edit->addAction(tr("Remove rule"), this, [this] {
    if (m_table->currentIndex().isValid()) m_model->removeRows(m_table->currentIndex().row(), 1);
  });

  connect(show, &QPushButton::clicked, this, [this] { showCharacter(m_character->text()); });
  connect(m_character, &QLineEdit::returnPressed, this, [this] { showCharacter(m_character->text()); });
  // Every edit: recompile the rules, re-validate, re-infer (the validator
  // takes about 10 ms on the Yan grid, so this can follow every keystroke).
  connect(m_model, &GridTableModel::gridEdited, this, [this] {
    rebuildRules();
    validate();
    showTraces();
  });
  // Queued: showing the character again replaces the strokes table's combo
  // boxes, one of which is emitting this signal.
  connect(m_panel, &CharacterPanel::strokeNameStated, this, &MainWindow::stateStrokeName, Qt::QueuedConnection);

  Diagnostics diags;
  if (auto model = engine::StrokeModel::load(m_paths.modelPath, diags))
    m_phase1 = std::make_shared<const engine::StrokeModel>(std::move(*model));
  if (std::optional<brush::Font> font = brush::openDefaultKaiFont()) m_font = std::move(*font);
  for (const Diagnostic& d : diags) m_findings->addItem(QString::fromStdString(format(d)));
}

MainWindow::~MainWindow() = default;

bool MainWindow::openPack(const QString& nameOrDir) {
  inference::StylePackLoad load = inference::loadStylePack(nameOrDir.toStdString(), m_paths.stylesDir);
  if (!load.ok()) {
    QStringList lines;
    for (const Diagnostic& d : load.diagnostics) lines << QString::fromStdString(format(d));
    QMessageBox::warning(this, tr("Style pack"), lines.join('\n'));
    return false;
  }
  m_pack = std::move(load.pack);
  if (!m_pack->profilesPath.empty()) {
    brush::StylePackParseResult profiles = brush::loadStylePack(m_pack->profilesPath.string());
    m_profiles = std::move(profiles.pack);
  }
  setWindowTitle(tr("Bifa workbench — %1").arg(QString::fromStdString(m_pack->name)));
  m_model->setGrid(m_pack->grid);
  rebuildRules();
  validate();
  return true;
}

void MainWindow::rebuildRules() {
  if (!m_pack) return;
  pipeline::Style style;
  style.name = m_pack->name;
  style.rules = *m_pack;
  style.rules.grid = m_model->grid();
  style.profiles = m_profiles;
  pipeline::PipelineBuild build = pipeline::Pipeline::create(std::move(style), engine::Analyzer(m_phase1));
  m_pipeline = std::move(build.pipeline);
  if (!m_pipeline || !m_pipeline->hasRules())
    statusBar()->showMessage(tr("the grid does not compile; see the findings"));
  else statusBar()->showMessage(tr("%1 rules compiled").arg(m_model->rowCount()));
}

void MainWindow::validate() {
  m_findings->clear();
  const validation::ValidationReport report = validation::validateGrid(m_model->grid());
  for (const validation::Finding& f : report.findings) {
    QString rules;
    for (const std::string& id : f.ruleIds) rules += QString::fromStdString(id) + ' ';
    auto* item = new QListWidgetItem(QStringLiteral("%1 %2 [%3] %4— %5")
                                         .arg(QString::fromUtf8(severityName(f.severity)))
                                         .arg(QString::fromUtf8(engine::name(f.group).data(), 2))
                                         .arg(QString::fromStdString(f.code))
                                         .arg(rules)
                                         .arg(QString::fromStdString(f.regionText)));
    if (f.severity == Severity::Error) item->setForeground(Qt::darkRed);
    m_findings->addItem(item);
  }
  for (int r = 0; r < m_model->rowCount(); ++r)
    for (int c = 0; c < m_model->columnCount(); ++c)
      if (!m_model->cellProblem(r, c).isEmpty())
        m_findings->addItem(QStringLiteral("cell %1.%2: %3")
                                .arg(QString::fromStdString(m_model->grid().rows[r].id))
                                .arg(m_model->headerData(c, Qt::Horizontal).toString())
                                .arg(m_model->cellProblem(r, c)));
}

void MainWindow::showCharacter(const QString& text) {
  if (!m_pipeline || text.isEmpty()) return;
  const corpus::CharacterLoad load = corpus::loadCharacter(m_paths.dataDir, text.left(text.size() > 1 && text[0].isHighSurrogate() ? 2 : 1).toStdString());
  if (!load.character) {
    statusBar()->showMessage(QString::fromStdString(load.diagnostics.empty() ? "" : format(load.diagnostics[0])));
    return;
  }
  m_traces = corpus::tracesOf(*load.character);
  m_shownText = text;
  if (m_character->text() != text) m_character->setText(text);
  showTraces();
}

void MainWindow::stateStrokeName(int stroke, int strokeClass) {
  if (stroke < 0 || stroke >= int(m_traces.strokes.size())) return;
  std::optional<engine::StrokeClass>& stated = m_traces.strokes[std::size_t(stroke)].statedName;
  if (strokeClass >= 0 && strokeClass < engine::kStrokeClassCount) stated = engine::StrokeClass(strokeClass);
  else stated.reset();
  showTraces();
}

void MainWindow::showTraces() {
  if (!m_pipeline || m_traces.strokes.empty()) return;
  const engine::CharacterTraces& traces = m_traces;
  const QString text = m_shownText;
  const geometry::GreyImage glyph = brush::copybookGlyph(traces.id, m_font.isOpen() ? &m_font : nullptr, 400);
  const pipeline::StyledCharacter styled = m_panel->show(glyph, traces, *m_pipeline);

  // How many segments each style took (and how many got none).
  std::map<std::string, int> counts;
  for (const pipeline::StyledSegment& s : styled.segments) ++counts[s.fallback ? "none" : s.style];
  auto* set = new QBarSet(tr("segments"));
  QStringList categories;
  int most = 1;
  for (const auto& [style, n] : counts) {
    *set << n;
    categories << QString::fromStdString(style);
    most = std::max(most, n);
  }
  auto* series = new QBarSeries;
  series->append(set);
  auto* chart = new QChart;
  chart->addSeries(series);
  chart->setTitle(tr("Styles of %1").arg(text));
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  chart->addAxis(x, Qt::AlignBottom);
  series->attachAxis(x);
  auto* y = new QValueAxis;
  y->setRange(0, most);
  y->setLabelFormat("%d");
  y->setTickCount(most + 1);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(y);
  chart->legend()->hide();
  QChart* old = m_chart->chart();
  m_chart->setChart(chart);
  delete old;
}

const geometry::GreyImage& MainWindow::resultImage() const { return m_panel->resultImage(); }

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

void MainWindow::saveGrid() {
  const QString path = QFileDialog::getSaveFileName(this, tr("Save grid"), QString(), tr("CSV (*.csv)"));
  if (path.isEmpty()) return;
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly)) {
    QMessageBox::warning(this, tr("Save grid"), f.errorString());
    return;
  }
  f.write(QByteArray::fromStdString(grids::exportCsv(m_model->grid())));
}

}  // namespace bifa::workbench
