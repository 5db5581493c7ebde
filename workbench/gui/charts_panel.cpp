#include "charts_panel.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QStackedBarSeries>
#include <QCursor>
#include <QTabWidget>
#include <QToolTip>
#include <QValueAxis>
#include <QVBoxLayout>

#include <map>

namespace bifa::workbench {
namespace {

// Puts `series` on a chart with category axis `categories`, replacing the
// view's chart.
void place(QChartView* view, QAbstractBarSeries* series, const QStringList& categories, const QString& title,
           bool legend) {
  auto* chart = new QChart;
  chart->addSeries(series);
  chart->setTitle(title);
  chart->setMargins(QMargins(4, 0, 4, 0));
  QFont small = chart->titleFont();
  small.setPointSizeF(9);
  chart->setTitleFont(small);
  auto* x = new QBarCategoryAxis;
  x->append(categories);
  // Too many bars to label each: the axis says what they are, and a bar
  // tells its own name when hovered.
  if (categories.size() > 30) {
    x->setLabelsVisible(false);
    chart->setTitle(QObject::tr("%1: bars %2 … %3 in grid order (hover a bar for its rule)")
                        .arg(title, categories.front(), categories.back()));
  }
  QObject::connect(series, &QAbstractBarSeries::hovered, view, [view, categories](bool on, int index, QBarSet* set) {
    if (on && index >= 0 && index < categories.size())
      QToolTip::showText(QCursor::pos(), QStringLiteral("%1: %2 %3").arg(categories[index]).arg(set->at(index)).arg(set->label()), view);
  });
  chart->addAxis(x, Qt::AlignBottom);
  series->attachAxis(x);
  auto* y = new QValueAxis;
  y->setLabelFormat("%d");
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(y);
  y->applyNiceNumbers();
  chart->legend()->setVisible(legend);
  if (legend) chart->legend()->setAlignment(Qt::AlignRight);
  QChart* old = view->chart();
  view->setChart(chart);
  delete old;
}

QChartView* view() {
  auto* v = new QChartView;
  v->setRenderHint(QPainter::Antialiasing);
  v->setMinimumHeight(180);
  return v;
}

}  // namespace

ChartsPanel::ChartsPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  m_tabs = new QTabWidget;
  m_firings = view();
  m_coverage = view();
  m_styles = view();
  m_character = view();
  m_tabs->addTab(m_firings, tr("Firings per rule"));
  m_tabs->addTab(m_coverage, tr("Coverage per stroke type"));
  m_tabs->addTab(m_styles, tr("Styles per stroke type"));
  m_tabs->addTab(m_character, tr("This character"));
  layout->addWidget(m_tabs);
}

void ChartsPanel::showCorpus(const CorpusReport& report) {
  // Firings per rule, in grid order; a rule that fires nowhere shows as 0.
  auto* fired = new QBarSet(tr("segments"));
  QStringList ids;
  for (const std::string& id : report.rows) {
    const auto at = report.coverage.firings.find(id);
    *fired << double(at == report.coverage.firings.end() ? 0 : at->second);
    ids << QString::fromStdString(id);
  }
  auto* firings = new QBarSeries;
  firings->append(fired);
  place(m_firings, firings,  ids, tr("Corpus segments each rule fires on (%1 characters)").arg(report.coverage.characters), false);

  // Coverage per phase-1 code.
  auto* one = new QBarSet(tr("one style"));
  auto* none = new QBarSet(tr("no style"));
  auto* several = new QBarSet(tr("conflicting styles"));
  QStringList codes;
  for (int c = 0; c < engine::kSegmentCodeCount; ++c) {
    const inference::CodeTally& t = report.coverage.byCode[std::size_t(c)];
    if (t.segments == 0) continue;
    codes << QString::fromUtf8(engine::name(engine::SegmentCode(c)).data(), 2);
    *one << double(t.segments - t.noStyle - t.conflicting);
    *none << double(t.noStyle);
    *several << double(t.conflicting);
  }
  auto* coverage = new QStackedBarSeries;
  coverage->append({one, none, several});
  place(m_coverage, coverage, codes,
        tr("Coverage: %1% one style, %2% none, %3% conflicting")
            .arg(report.coverage.percent(report.coverage.single + report.coverage.agreeing), 0, 'f', 2)
            .arg(report.coverage.percent(report.coverage.none), 0, 'f', 2)
            .arg(report.coverage.percent(report.coverage.conflicting), 0, 'f', 2),
        true);

  // The styles of each code, stacked by the style's letter (A1b -> b).
  std::map<QString, QBarSet*> sets;
  QStringList typed;
  for (const auto& [code, styles] : report.stylesByCode) typed << QString::fromStdString(code);
  for (const auto& [code, styles] : report.stylesByCode)
    for (const auto& [style, n] : styles) {
      const QString key = style.size() == 3 ? QString(QChar(style[2])) : QString::fromStdString(style);
      if (!sets.count(key)) sets[key] = new QBarSet(key);
    }
  for (auto& [key, set] : sets)
    for (const auto& [code, styles] : report.stylesByCode) {
      double n = 0;
      for (const auto& [style, count] : styles)
        if ((style.size() == 3 ? QString(QChar(style[2])) : QString::fromStdString(style)) == key) n += double(count);
      *set << n;
    }
  auto* styles = new QStackedBarSeries;
  for (auto& [key, set] : sets) styles->append(set);
  place(m_styles, styles, typed, tr("Styles of each stroke type across the corpus (by the style's letter)"), true);
}

void ChartsPanel::showCharacter(const pipeline::StyledCharacter& styled, const QString& text) {
  std::map<std::string, int> counts;
  for (const pipeline::StyledSegment& s : styled.segments) ++counts[s.fallback ? "none" : s.style];
  auto* set = new QBarSet(tr("segments"));
  QStringList categories;
  for (const auto& [style, n] : counts) {
    *set << n;
    categories << QString::fromStdString(style);
  }
  auto* series = new QBarSeries;
  series->append(set);
  place(m_character, series, categories, tr("Styles of %1").arg(text), false);
}

void ChartsPanel::showTab(int tab) { m_tabs->setCurrentIndex(tab); }

int ChartsPanel::categories(int tab) const {
  const QChartView* v = tab == 0 ? m_firings : tab == 1 ? m_coverage : tab == 2 ? m_styles : m_character;
  if (!v->chart()) return 0;
  for (QAbstractAxis* axis : v->chart()->axes(Qt::Horizontal))
    if (auto* c = qobject_cast<QBarCategoryAxis*>(axis)) return int(c->count());
  return 0;
}

}  // namespace bifa::workbench
