#include "label_bar.h"

#include "bifa/workbench/labelling.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QShortcut>
#include <QToolButton>

namespace bifa::workbench {

LabelBar::LabelBar(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("labelBar"));
  auto* row = new QHBoxLayout(this);
  row->setContentsMargins(0, 2, 0, 2);
  m_what = new QLabel;
  m_what->setMinimumWidth(190);
  row->addWidget(m_what);
  m_buttons = new QHBoxLayout;
  m_buttons->setSpacing(3);
  row->addLayout(m_buttons);
  m_clear = new QToolButton;
  m_clear->setText(tr("Del: clear"));
  m_clear->setToolTip(tr("Remove this segment's label (Delete)"));
  connect(m_clear, &QToolButton::clicked, this, [this] { choose(0); });
  row->addWidget(m_clear);
  row->addStretch();
  m_count = new QLabel;
  row->addWidget(m_count);
  clearTarget(tr("Choose a segment to label it"));
  setCount(0);
}

void LabelBar::setTarget(const QString& segment, engine::SegmentCode input, const QString& current,
                         const codes::StyleCodeList& codes) {
  m_segment = segment;
  dropButtons();
  int key = 1;
  for (const std::string& code : labelCodesFor(input, codes)) {
    auto* b = new QToolButton;
    const QString c = QString::fromStdString(code);
    b->setText(key <= 9 ? QStringLiteral("%1 %2").arg(key).arg(c) : c);
    b->setProperty("code", c);
    b->setCheckable(true);
    b->setChecked(c == current);
    b->setToolTip(key <= 9 ? tr("Label %1 as %2 (key %3)").arg(segment, c).arg(key) : tr("Label %1 as %2").arg(segment, c));
    connect(b, &QToolButton::clicked, this, [this, key] { choose(key); });
    m_buttons->addWidget(b);
    m_codeButtons.push_back(b);
    ++key;
  }
  m_clear->setEnabled(!current.isEmpty());
  m_what->setText(current.isEmpty() ? tr("<b>%1</b> (%2): not labelled").arg(segment, QString::fromStdString(std::string(engine::name(input))))
                                    : tr("<b>%1</b> (%2): labelled <b>%3</b>")
                                          .arg(segment, QString::fromStdString(std::string(engine::name(input))), current));
}

// Later, not now: the button clicked may be the one whose signal is being
// emitted (a label retargets the bar while its click is delivered).
void LabelBar::dropButtons() {
  for (QToolButton* b : m_codeButtons) {
    m_buttons->removeWidget(b);
    b->hide();
    b->setParent(nullptr);  // out of the bar at once; deleted once its signal returns
    b->deleteLater();
  }
  m_codeButtons.clear();
}

void LabelBar::clearTarget(const QString& hint) {
  m_segment.clear();
  dropButtons();
  m_clear->setEnabled(false);
  m_what->setText(hint);
}

void LabelBar::setCount(int labelled) { m_count->setText(tr("%n segment(s) labelled", nullptr, labelled)); }

QStringList LabelBar::codes() const {
  QStringList out;
  for (const QToolButton* b : m_codeButtons) out << b->property("code").toString();
  return out;
}

void LabelBar::installShortcuts(QWidget* scope) {
  for (int key = 1; key <= 9; ++key) {
    auto* s = new QShortcut(QKeySequence(Qt::Key_0 + key), scope);
    s->setContext(Qt::WidgetWithChildrenShortcut);
    connect(s, &QShortcut::activated, this, [this, key] { choose(key); });
  }
  for (const auto k : {Qt::Key_Delete, Qt::Key_Backspace}) {
    auto* s = new QShortcut(QKeySequence(k), scope);
    s->setContext(Qt::WidgetWithChildrenShortcut);
    connect(s, &QShortcut::activated, this, [this] { choose(0); });
  }
}

void LabelBar::choose(int key) {
  if (m_segment.isEmpty()) return;
  if (key == 0) {
    if (m_clear->isEnabled()) emit labelChosen(QString());
    return;
  }
  if (key > int(m_codeButtons.size())) return;
  emit labelChosen(m_codeButtons[std::size_t(key - 1)]->property("code").toString());
}

}  // namespace bifa::workbench
