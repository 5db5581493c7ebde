#include "log_panel.h"

#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

namespace bifa::workbench {

LogPanel::LogPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Show:")));
  m_filter = new QComboBox;
  m_filter->addItem(tr("everything"), int(Severity::Info));
  m_filter->addItem(tr("warnings and errors"), int(Severity::Warning));
  m_filter->addItem(tr("errors"), int(Severity::Error));
  bar->addWidget(m_filter);
  bar->addStretch();
  layout->addLayout(bar);
  m_table = new QTableWidget(0, 5);
  m_table->setHorizontalHeaderLabels({tr("time"), tr("severity"), tr("from"), tr("code"), tr("message")});
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setColumnWidth(0, 70);
  m_table->setColumnWidth(1, 70);
  m_table->setColumnWidth(2, 70);
  m_table->setColumnWidth(3, 190);
  layout->addWidget(m_table);
  connect(m_filter, &QComboBox::currentIndexChanged, this,
          [this] { setMinimumSeverity(Severity(m_filter->currentData().toInt())); });
}

void LogPanel::add(const Diagnostics& diagnostics, const QString& source) {
  const QString now = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
  for (const Diagnostic& d : diagnostics) {
    const int row = m_table->rowCount();
    m_table->insertRow(row);
    m_table->setItem(row, 0, new QTableWidgetItem(now));
    m_table->setItem(row, 1, new QTableWidgetItem(QString::fromUtf8(severityName(d.severity))));
    m_table->setItem(row, 2, new QTableWidgetItem(source));
    m_table->setItem(row, 3, new QTableWidgetItem(QString::fromStdString(d.code)));
    // Severity and code have columns of their own: the message and where.
    QString text = QString::fromStdString(d.message);
    QStringList where;
    if (!d.where.file.empty()) where << QString::fromStdString(d.where.file);
    if (d.where.line > 0) where << QStringLiteral("line %1, column %2").arg(d.where.line).arg(d.where.column);
    if (!d.where.path.empty()) where << QString::fromStdString(d.where.path);
    if (!where.isEmpty()) text += QStringLiteral(" (%1)").arg(where.join(QStringLiteral(", ")));
    auto* message = new QTableWidgetItem(text);
    message->setToolTip(QString::fromStdString(format(d)));
    m_table->setItem(row, 4, message);
    if (d.severity == Severity::Error)
      for (int c = 0; c < 5; ++c) m_table->item(row, c)->setForeground(Qt::darkRed);
    m_severities.push_back(d.severity);
    m_table->setRowHidden(row, int(d.severity) < m_filter->currentData().toInt());
  }
  if (!diagnostics.empty()) m_table->scrollToBottom();
}

void LogPanel::setMinimumSeverity(Severity least) {
  const int at = m_filter->findData(int(least));
  if (at >= 0 && at != m_filter->currentIndex()) m_filter->setCurrentIndex(at);
  applyFilter();
}

void LogPanel::applyFilter() {
  const int least = m_filter->currentData().toInt();
  for (int r = 0; r < m_table->rowCount(); ++r) m_table->setRowHidden(r, int(m_severities[std::size_t(r)]) < least);
}

int LogPanel::entryCount() const { return m_table->rowCount(); }

int LogPanel::visibleCount() const {
  int n = 0;
  for (int r = 0; r < m_table->rowCount(); ++r) n += !m_table->isRowHidden(r);
  return n;
}

}  // namespace bifa::workbench
