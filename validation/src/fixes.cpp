// Fix proposals (issue 5, "Beyond the anchors"): a row per gap, a split per
// conflicting overlap. The expert decides; these are starting points that
// already satisfy seed 000 §2.3's two properties on the fixed region.
#include "grid_table_p.h"

#include <algorithm>
#include <set>

namespace bifa::validation {

using engine::Attr;
using engine::SegmentCode;
using namespace detail;

namespace {

int specificity(const grids::Row& row) {
  int n = 0;
  for (const grids::Cell& c : row.cells) n += !c.condition.isDontCare();
  return n;
}

// Grid rows for a region of group `group` (one per STRKN x NTH piece).
// `keep`: per table column, the original text to use instead of rendering.
std::vector<grids::Row> rowsFor(SegmentCode group, const std::vector<CellSet>& region,
                                const std::vector<std::optional<std::string>>& keep,
                                const std::optional<std::pair<std::string, std::string>>& keepPair,
                                const std::string& style, const ValidationOptions& options) {
  grids::Row base;
  base.style = style;
  base.cell(Attr::INPUT).text = std::string(engine::name(group));
  for (int c = 0; c < 15; ++c) {
    if (c == kPairColumn) continue;
    const Attr a = kColumnAttr[std::size_t(c)];
    base.cell(a).text = keep[std::size_t(c)] ? *keep[std::size_t(c)] : cellText(c, region[std::size_t(c)], options);
  }
  std::vector<grids::Row> out;
  if (keepPair) {
    base.cell(Attr::STRKN).text = keepPair->first;
    base.cell(Attr::NTH).text = keepPair->second;
    out.push_back(base);
    return out;
  }
  if (region[kPairColumn].any) {
    out.push_back(base);
    return out;
  }
  for (const PairPiece& p : pairPieces(region[kPairColumn], options)) {
    grids::Row r = base;
    r.cell(Attr::STRKN).text = strknCellText(p);
    r.cell(Attr::NTH).text = nthCellText(p);
    out.push_back(std::move(r));
  }
  return out;
}

std::string rowText(const grids::Row& r) {
  std::string out;
  for (int c = 0; c < engine::kAttributeCount; ++c)
    if (!r.cells[std::size_t(c)].text.empty())
      out += (out.empty() ? "" : " ") + std::string(engine::spec(Attr(c)).name) + " " + r.cells[std::size_t(c)].text;
  return out + " -> " + r.style;
}

}  // namespace

std::vector<FixProposal> proposeFixes(const grids::Grid& grid, const ValidationReport& report,
                                      const ValidationOptions& options) {
  std::vector<FixProposal> out;
  std::set<int> replaced;
  const std::vector<Column> cols = gridColumns(options);
  for (const Finding& f : report.findings) {
    std::vector<int> rowIndex;
    if (f.kind == FindingKind::Gap && f.witness) {
      const Table t = groupTable(grid, f.group, options, rowIndex);
      const Point w = toPoint(*f.witness);
      // The style of the row nearest the witness (fewest failing columns).
      int best = -1, bestFails = 1 << 30;
      for (std::size_t r = 0; r < t.rules.size(); ++r) {
        int fails = 0;
        for (std::size_t c = 0; c < cols.size(); ++c) fails += !contains(cols[c], t.rules[r].cells[c], w[c]);
        if (fails < bestFails) bestFails = fails, best = int(r);
      }
      const std::string style = best >= 0 ? t.rules[std::size_t(best)].conclusion : std::string(engine::name(f.group)) + "a";
      FixProposal p;
      p.finding = f.code;
      p.rows = rowsFor(f.group, f.region.columns, std::vector<std::optional<std::string>>(15), std::nullopt, style, options);
      p.description = "add " + std::to_string(p.rows.size()) + " row(s) covering the " + std::string(engine::name(f.group)) +
                      " gap " + f.regionText + " with style " + style + " (style of the nearest row " +
                      (best >= 0 ? t.rules[std::size_t(best)].id : std::string("-")) + ": confirm)";
      for (const grids::Row& r : p.rows) p.description += "; " + rowText(r);
      out.push_back(std::move(p));
    } else if (f.kind == FindingKind::Overlap && f.severity == Severity::Error) {
      // Most specific member wins (like salience by specificity); the least
      // specific member with another style gives way.
      int w = -1, l = -1;
      for (int r : f.rows)
        if (w < 0 || specificity(grid.rows[std::size_t(r)]) > specificity(grid.rows[std::size_t(w)])) w = r;
      for (int r : f.rows)
        if (grid.rows[std::size_t(r)].style != grid.rows[std::size_t(w)].style &&
            (l < 0 || specificity(grid.rows[std::size_t(r)]) <= specificity(grid.rows[std::size_t(l)])))
          l = r;
      if (l < 0 || replaced.count(l)) continue;
      const Table t = groupTable(grid, f.group, options, rowIndex);
      const auto li = std::size_t(std::find(rowIndex.begin(), rowIndex.end(), l) - rowIndex.begin());
      const auto wi = std::size_t(std::find(rowIndex.begin(), rowIndex.end(), w) - rowIndex.begin());
      const TableRule& L = t.rules[li];
      const TableRule& W = t.rules[wi];
      const grids::Row& lrow = grid.rows[std::size_t(l)];
      FixProposal p;
      p.finding = f.code;
      p.replaceRow = l;
      // L \ W as disjoint pieces: for column j, L n W before j, L \ W on j,
      // L after j (the usual box difference).
      for (std::size_t j = 0; j < cols.size(); ++j) {
        CellSet diff = subtractCells(cols[j], L.cells[j], W.cells[j]);
        if (isEmpty(cols[j], diff)) continue;
        std::vector<CellSet> region = L.cells;
        std::vector<std::optional<std::string>> keep(15);
        for (std::size_t c = 0; c < cols.size(); ++c) {
          if (c < j) region[c] = intersectCells(cols[c], L.cells[c], W.cells[c]);
          if (c == j) region[c] = diff;
          const bool unchanged = isSubset(cols[c], L.cells[c], region[c]);
          if (unchanged && c != std::size_t(kPairColumn)) keep[c] = lrow.cell(kColumnAttr[c]).text;
          if (!unchanged && c < j && isSubset(cols[c], W.cells[c], region[c]) && c != std::size_t(kPairColumn))
            keep[c] = grid.rows[std::size_t(w)].cell(kColumnAttr[c]).text;
        }
        std::optional<std::pair<std::string, std::string>> keepPair;
        if (isSubset(cols[kPairColumn], L.cells[kPairColumn], region[kPairColumn]))
          keepPair = std::pair(lrow.cell(Attr::STRKN).text, lrow.cell(Attr::NTH).text);
        const auto rows = rowsFor(f.group, region, keep, keepPair, lrow.style, options);
        p.rows.insert(p.rows.end(), rows.begin(), rows.end());
      }
      replaced.insert(l);
      p.description = "make " + lrow.id + " (" + lrow.style + ") exclusive of " + grid.rows[std::size_t(w)].id + " (" +
                      grid.rows[std::size_t(w)].style + ", more specific): replace " + lrow.id + " by " +
                      std::to_string(p.rows.size()) + " row(s)";
      for (const grids::Row& r : p.rows) p.description += "; " + rowText(r);
      out.push_back(std::move(p));
    }
  }
  return out;
}

grids::Grid applyFixes(const grids::Grid& grid, const std::vector<FixProposal>& proposals) {
  std::vector<const FixProposal*> replace(grid.rows.size(), nullptr);
  for (const FixProposal& p : proposals)
    if (p.replaceRow >= 0 && std::size_t(p.replaceRow) < grid.rows.size() && !replace[std::size_t(p.replaceRow)])
      replace[std::size_t(p.replaceRow)] = &p;
  std::vector<grids::Row> rows;
  for (std::size_t i = 0; i < grid.rows.size(); ++i) {
    if (replace[i]) rows.insert(rows.end(), replace[i]->rows.begin(), replace[i]->rows.end());
    else rows.push_back(grid.rows[i]);
  }
  for (const FixProposal& p : proposals)
    if (p.replaceRow < 0) rows.insert(rows.end(), p.rows.begin(), p.rows.end());
  grids::Grid out;
  out.name = grid.name;
  Diagnostics diags;  // texts come from the grid or from our own rendering
  for (std::size_t i = 0; i < rows.size(); ++i) {
    grids::Row r;
    r.id = grids::rowIdFor(int(i) + 1);
    r.style = rows[i].style;
    for (int c = 0; c < engine::kAttributeCount; ++c)
      r.cells[std::size_t(c)] = grids::makeCell(rows[i].cells[std::size_t(c)].text, Attr(c),
                                                {int(i) + 1, c + 1, r.id}, diags);
    out.rows.push_back(std::move(r));
  }
  return out;
}

namespace {

// A \ W as disjoint boxes: column j takes A n W before j, A \ W on j.
std::vector<std::vector<CellSet>> subtractBox(const std::vector<Column>& cols, const std::vector<CellSet>& a,
                                              const std::vector<CellSet>& w) {
  for (std::size_t c = 0; c < cols.size(); ++c)
    if (isEmpty(cols[c], intersectCells(cols[c], a[c], w[c]))) return {a};  // disjoint: A unchanged
  std::vector<std::vector<CellSet>> out;
  std::vector<CellSet> prefix = a;
  for (std::size_t j = 0; j < cols.size(); ++j) {
    CellSet diff = subtractCells(cols[j], a[j], w[j]);
    if (!isEmpty(cols[j], diff)) {
      std::vector<CellSet> piece = prefix;
      piece[j] = diff;
      out.push_back(std::move(piece));
    }
    prefix[j] = intersectCells(cols[j], a[j], w[j]);
  }
  return out;
}

// Seed 000 §2.3 wants exclusive rules. Rows are ranked by specificity (most
// non-don't-care cells first, then row order); each row gives way to every
// higher-ranked row of another style, in one pass, so the result has no
// conflicting overlap by construction.
grids::Grid makeExclusive(const grids::Grid& grid, const ValidationOptions& options) {
  const std::vector<Column> cols = gridColumns(options);
  std::vector<std::optional<std::vector<grids::Row>>> replacement(grid.rows.size());
  for (int gi = 0; gi < engine::kSegmentCodeCount; ++gi) {
    std::vector<int> rowIndex;
    const Table t = groupTable(grid, SegmentCode(gi), options, rowIndex);
    std::vector<std::size_t> order(t.rules.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return specificity(grid.rows[std::size_t(rowIndex[x])]) > specificity(grid.rows[std::size_t(rowIndex[y])]);
    });
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t li = order[k];
      const int l = rowIndex[li];
      const grids::Row& lrow = grid.rows[std::size_t(l)];
      engine::SegmentAttributes probe;
      int groups = 0;
      for (int g = 0; g < engine::kSegmentCodeCount; ++g) {
        probe.input = SegmentCode(g);
        groups += grids::holds(lrow.cell(Attr::INPUT).condition, Attr::INPUT, probe);
      }
      if (groups != 1) continue;  // a row of several groups is left alone
      std::vector<std::vector<CellSet>> pieces = {t.rules[li].cells};
      bool changed = false;
      for (std::size_t m = 0; m < k; ++m) {
        const TableRule& w = t.rules[order[m]];
        if (w.conclusion == lrow.style) continue;
        std::vector<std::vector<CellSet>> next;
        for (const auto& piece : pieces) {
          auto d = subtractBox(cols, piece, w.cells);
          changed = changed || d.size() != 1 || !(d[0] == piece);
          next.insert(next.end(), d.begin(), d.end());
        }
        pieces = std::move(next);
      }
      if (!changed) continue;
      std::vector<grids::Row> rows;
      for (const auto& piece : pieces) {
        std::vector<std::optional<std::string>> keep(15);
        for (std::size_t c = 0; c < cols.size(); ++c)
          if (c != std::size_t(kPairColumn) && isSubset(cols[c], t.rules[li].cells[c], piece[c]))
            keep[c] = lrow.cell(kColumnAttr[c]).text;
        std::optional<std::pair<std::string, std::string>> keepPair;
        if (isSubset(cols[kPairColumn], t.rules[li].cells[kPairColumn], piece[kPairColumn]))
          keepPair = std::pair(lrow.cell(Attr::STRKN).text, lrow.cell(Attr::NTH).text);
        const auto r = rowsFor(SegmentCode(gi), piece, keep, keepPair, lrow.style, options);
        rows.insert(rows.end(), r.begin(), r.end());
      }
      replacement[std::size_t(l)] = std::move(rows);
    }
  }
  std::vector<FixProposal> fixes;
  for (std::size_t i = 0; i < replacement.size(); ++i)
    if (replacement[i]) fixes.push_back({"validation.overlap.conflict", "", int(i), *replacement[i]});
  return applyFixes(grid, fixes);
}

}  // namespace

grids::Grid fixUntilClean(const grids::Grid& grid, const ValidationOptions& options, int rounds) {
  grids::Grid g = makeExclusive(grid, options);
  for (int i = 0; i < rounds; ++i) {
    const ValidationReport r = validateGrid(g, options);
    if (r.ok()) break;
    auto fixes = proposeFixes(g, r, options);
    if (fixes.empty()) break;
    g = applyFixes(g, fixes);
  }
  return g;
}

}  // namespace bifa::validation
