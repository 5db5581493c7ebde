#include "validation_panel.h"

#include "character_panel.h"
#include "gallery_panel.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>

namespace bifa::workbench {

ValidationPanel::ValidationPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  auto* split = new QSplitter;
  auto* left = new QWidget;
  auto* ll = new QVBoxLayout(left);
  ll->setContentsMargins(0, 0, 0, 0);
  m_list = new QListWidget;
  ll->addWidget(m_list);
  auto* fixes = new QHBoxLayout;
  auto* fixOne = new QPushButton(tr("Apply the fix for this finding"));
  auto* fixAll = new QPushButton(tr("Apply every fix"));
  fixOne->setObjectName(QStringLiteral("fix-selected"));
  fixAll->setObjectName(QStringLiteral("fix-all"));
  fixes->addWidget(fixOne);
  fixes->addWidget(fixAll);
  fixes->addStretch();
  ll->addLayout(fixes);
  split->addWidget(left);
  auto* right = new QWidget;
  auto* rl = new QVBoxLayout(right);
  rl->setContentsMargins(0, 0, 0, 0);
  m_caption = new QLabel(tr("Select an overlap or a gap to see its witness drawn as a stroke beside a real example."));
  m_caption->setWordWrap(true);
  m_picture = new QLabel;
  m_picture->setMinimumSize(340, 160);
  m_picture->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  rl->addWidget(m_caption);
  rl->addWidget(m_picture, 1);
  split->addWidget(right);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  layout->addWidget(split);

  connect(fixOne, &QPushButton::clicked, this, [this] { emit fixRequested(true); });
  connect(fixAll, &QPushButton::clicked, this, [this] { emit fixRequested(false); });
  connect(m_list, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    if (!item) return;
    emit rowsSelected(item->data(Qt::UserRole).toStringList());
    if (const int f = currentFinding(); f >= 0) emit findingSelected(f);
  });
}

void ValidationPanel::showReport(const validation::ValidationReport& report, const std::vector<CellProblem>& problems) {
  const QSignalBlocker quiet(m_list);
  const int current = m_list->currentRow();
  m_report = report;
  m_list->clear();
  for (const validation::Finding& f : report.findings) {
    QStringList ids;
    for (const std::string& id : f.ruleIds) ids << QString::fromStdString(id);
    QString text = QStringLiteral("%1 %2 [%3]%4 — %5")
                       .arg(QString::fromUtf8(severityName(f.severity)))
                       .arg(QString::fromUtf8(engine::name(f.group).data(), 2))
                       .arg(QString::fromStdString(f.code))
                       .arg(ids.isEmpty() ? QString() : QStringLiteral(" ") + ids.join(' '))
                       .arg(QString::fromStdString(f.regionText));
    if (report.ranked) text += tr(" · %1 corpus strokes").arg(f.corpus.count);
    auto* item = new QListWidgetItem(text);
    item->setData(Qt::UserRole, ids);
    item->setToolTip(QString::fromStdString(f.message));
    if (f.severity == Severity::Error) item->setForeground(Qt::darkRed);
    m_list->addItem(item);
  }
  for (const CellProblem& p : problems) {
    auto* item = new QListWidgetItem(QStringLiteral("cell %1.%2: %3").arg(p.rowId, p.column, p.text));
    item->setData(Qt::UserRole, QStringList{p.rowId});
    item->setForeground(Qt::darkRed);
    m_list->addItem(item);
  }
  if (current >= 0 && current < m_list->count()) m_list->setCurrentRow(current);
}

int ValidationPanel::currentFinding() const {
  const int row = m_list->currentRow();
  return row >= 0 && row < int(m_report.findings.size()) ? row : -1;
}

bool ValidationPanel::selectFindingOf(const QString& rowId) {
  for (int i = 0; i < int(m_report.findings.size()); ++i)
    for (const std::string& id : m_report.findings[std::size_t(i)].ruleIds)
      if (QString::fromStdString(id) == rowId) {
        m_list->setCurrentRow(i);
        return true;
      }
  return false;
}

void ValidationPanel::showPicture(const FindingPicture& picture) {
  // The witness panes, then the example tile (copybook | rendered).
  const int pane = picture.witnesses.empty() ? 160 : picture.witnesses.front().second.width;
  const QImage example = picture.example ? tileImage(*picture.example) : QImage();
  const int width = int(picture.witnesses.size()) * (pane + 6) + (example.isNull() ? 0 : example.width());
  QImage image(std::max(1, width), pane + 18, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  int x = 0;
  for (const auto& [style, ink] : picture.witnesses) {
    p.drawImage(x, 0, toQImage(ink));
    p.drawText(QRect(x, pane, pane, 18), Qt::AlignCenter, tr("witness as %1").arg(QString::fromStdString(style)));
    x += pane + 6;
  }
  if (!example.isNull()) {
    p.drawImage(x, 0, example);
    p.drawText(QRect(x, pane, example.width(), 18), Qt::AlignCenter,
               tr("a corpus stroke inside: %1").arg(QString::fromStdString(picture.exampleLabel)));
  }
  p.end();
  m_picture->setPixmap(QPixmap::fromImage(image));
  m_caption->setText(picture.witnesses.empty() ? tr("This finding has no witness to draw.")
                                               : tr("The witness, a stroke the rows disagree on or leave uncovered:"));
}

QImage ValidationPanel::picture() const { return m_picture->pixmap().toImage(); }

}  // namespace bifa::workbench
