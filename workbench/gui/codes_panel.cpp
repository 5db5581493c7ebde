#include "codes_panel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace bifa::workbench {

namespace {

QString text(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

CodesPanel::CodesPanel(QWidget* parent) : QWidget(parent) {
  m_table = new QTableWidget(0, kColumnCount, this);
  m_table->setHorizontalHeaderLabels(
      {tr("Code"), tr("Input"), tr("Name"), tr("Rows"), tr("Profile"), tr("Description"), tr("Example")});
  m_table->horizontalHeaderItem(kRows)->setToolTip(tr("the grid rows that conclude the code"));
  m_table->horizontalHeaderItem(kProfile)->setToolTip(tr("whether the brush has the code's own profile (else its base code's)"));
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->setWordWrap(false);

  auto* add = new QPushButton(tr("Add code…"), this);
  m_rename = new QPushButton(tr("Rename…"), this);
  m_retire = new QPushButton(tr("Retire"), this);
  m_rename->setToolTip(tr("give the code a new name; the grid rows and the profile follow"));
  m_retire->setToolTip(tr("remove the code from the pack's list; refused while a row concludes it"));
  m_summary = new QLabel(this);
  m_summary->setWordWrap(true);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add);
  buttons->addWidget(m_rename);
  buttons->addWidget(m_retire);
  buttons->addStretch(1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(m_summary);
  layout->addWidget(m_table, 1);

  connect(add, &QPushButton::clicked, this, &CodesPanel::addRequested);
  connect(m_rename, &QPushButton::clicked, this, [this] {
    if (!currentCode().isEmpty()) emit renameRequested(currentCode());
  });
  connect(m_retire, &QPushButton::clicked, this, [this] {
    if (!currentCode().isEmpty()) emit retireRequested(currentCode());
  });
  connect(m_table, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
    if (m_filling) return;
    const int c = item->column();
    if (c != kName && c != kDescription && c != kExample) return;
    const QTableWidgetItem* code = m_table->item(item->row(), kCode);
    if (code) emit fieldEdited(code->text(), c, item->text());
  });
}

void CodesPanel::show(const codes::StyleCodeList& list, const grids::Grid& grid, const brush::ProfileSet& profiles) {
  const QString selected = currentCode();
  m_filling = true;
  m_table->setRowCount(int(list.size()));
  int unused = 0;
  for (int r = 0; r < int(list.size()); ++r) {
    const codes::StyleCode& e = list.entries()[std::size_t(r)];
    QStringList rows;
    for (const grids::Row& row : grid.rows)
      if (row.style == e.code) rows << text(row.id);
    unused += rows.isEmpty() ? 1 : 0;
    const bool ownProfile = profiles.profiles.count(e.code) != 0;
    const QString cells[kColumnCount] = {text(e.code), text(e.input), text(e.name),
                                         rows.isEmpty() ? tr("none") : rows.join(QStringLiteral(" ")),
                                         ownProfile ? tr("yes") : tr("base"), text(e.description), text(e.example)};
    for (int c = 0; c < kColumnCount; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c != kName && c != kDescription && c != kExample) item->setFlags(item->flags() & ~Qt::ItemIsEditable);
      if (c == kRows) item->setToolTip(rows.join(QStringLiteral(", ")));
      if (c == kDescription) item->setToolTip(cells[c]);
      m_table->setItem(r, c, item);
    }
  }
  m_table->resizeColumnsToContents();
  for (int c : {kName, kRows, kDescription})
    if (m_table->columnWidth(c) > 260) m_table->setColumnWidth(c, 260);
  m_summary->setText(tr("%1 style codes of %2; %3 concluded by no row")
                         .arg(list.size())
                         .arg(text(list.source()))
                         .arg(unused));
  m_filling = false;
  if (!selected.isEmpty()) selectCode(selected);
}

QString CodesPanel::currentCode() const {
  const int r = m_table->currentRow();
  const QTableWidgetItem* item = r >= 0 ? m_table->item(r, kCode) : nullptr;
  return item ? item->text() : QString();
}

bool CodesPanel::selectCode(const QString& code) {
  for (int r = 0; r < m_table->rowCount(); ++r)
    if (m_table->item(r, kCode) && m_table->item(r, kCode)->text() == code) {
      m_table->setCurrentCell(r, kCode);
      m_table->scrollToItem(m_table->item(r, kCode));
      return true;
    }
  return false;
}

}  // namespace bifa::workbench
