#include "ask_panel.h"

#include "label_bar.h"

#include <QLabel>
#include <QListWidget>
#include <QVBoxLayout>

namespace bifa::workbench {

AskPanel::AskPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  m_headline = new QLabel;
  m_headline->setWordWrap(true);
  layout->addWidget(m_headline);
  m_list = new QListWidget;
  m_list->setObjectName(QStringLiteral("askQueue"));
  m_list->setToolTip(tr("Double-click (or Enter) to show the character; keys 1-9 label the segment chosen"));
  layout->addWidget(m_list, 1);
  m_bar = new LabelBar;
  layout->addWidget(m_bar);
  m_bar->installShortcuts(this);
  connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row < int(m_items.size())) emit itemChosen(row);
  });
  connect(m_list, &QListWidget::itemActivated, this, [this](QListWidgetItem* it) { emit itemOpened(m_list->row(it)); });
  showPending();
}

void AskPanel::showPending() {
  m_headline->setText(tr("Asking: inducing rows from the labels and scoring the unlabelled TRAIN segments (the first "
                         "time analyses the corpus)…"));
}

void AskPanel::show(const AskQueue& queue) {
  const int keep = m_list->currentRow();
  m_items = queue.items;
  m_headline->setText(tr("<b>%1 segments to label next</b> — from %2 (%3 proposed rows), over %4 unlabelled "
                         "TRAIN segments; %5 ms")
                          .arg(queue.items.size())
                          .arg(queue.labelled == 1 ? tr("1 label") : tr("%1 labels").arg(queue.labelled))
                          .arg(queue.rows)
                          .arg(queue.pool)
                          .arg(queue.milliseconds, 0, 'f', 0));
  const QSignalBlocker block(m_list);
  m_list->clear();
  for (std::size_t i = 0; i < m_items.size(); ++i) {
    const AskItem& a = m_items[i];
    m_list->addItem(tr("%1. %2  %3 — rows say %4: %5")
                        .arg(i + 1)
                        .arg(QString::fromStdString(a.label), QString::fromStdString(std::string(engine::name(a.attributes.input))),
                             a.guess.empty() ? tr("nothing") : QString::fromStdString(a.guess),
                             QString::fromStdString(a.reason)));
  }
  if (m_items.empty()) {
    m_bar->clearTarget(tr("Nothing to ask"));
    return;
  }
  // The expert goes on where they were: the item now at that place.
  m_list->setCurrentRow(std::clamp(keep, 0, int(m_items.size()) - 1));
  emit itemChosen(m_list->currentRow());
}

int AskPanel::count() const { return int(m_items.size()); }
const AskItem* AskPanel::item(int row) const { return row >= 0 && row < int(m_items.size()) ? &m_items[std::size_t(row)] : nullptr; }
int AskPanel::currentRow() const { return m_list->currentRow(); }
void AskPanel::setCurrentRow(int row) { m_list->setCurrentRow(row); }
QString AskPanel::headline() const { return m_headline->text(); }

}  // namespace bifa::workbench
