// bifa pack diff, the rows (issue 15): a longest-common-subsequence match of
// whole rows, then same-INPUT pairing inside each unmatched stretch.
#include "bifa/inference/grid_diff.h"

#include <algorithm>
#include <map>

namespace bifa::inference {

namespace {

bool sameRule(const grids::Row& a, const grids::Row& b) {
  if (a.style != b.style) return false;
  for (std::size_t c = 0; c < a.cells.size(); ++c)
    if (a.cells[c].text != b.cells[c].text) return false;
  return true;
}

std::vector<CellChange> cellChanges(const grids::Row& a, const grids::Row& b) {
  std::vector<CellChange> out;
  for (const engine::AttributeSpec& s : engine::kAttributeSchema) {
    const std::string& x = a.cell(s.id).text;
    const std::string& y = b.cell(s.id).text;
    if (x != y) out.push_back({std::string(s.name), x, y});
  }
  if (a.style != b.style) out.push_back({"STYLE", a.style, b.style});
  if (a.comment != b.comment) out.push_back({"COMMENT", a.comment, b.comment});
  return out;
}

// Pairs of (old index, new index) of rows matched as unchanged, increasing.
std::vector<std::pair<std::size_t, std::size_t>> commonRows(const std::vector<grids::Row>& a,
                                                            const std::vector<grids::Row>& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (double(n) * double(m) > 2e7) {  // too many pairs for the table: match by id
    for (std::size_t i = 0; i < std::min(n, m); ++i)
      if (sameRule(a[i], b[i])) out.push_back({i, i});
    return out;
  }
  // lcs[i][j]: the longest common subsequence of a[i..] and b[j..].
  std::vector<std::vector<std::uint32_t>> lcs(n + 1, std::vector<std::uint32_t>(m + 1, 0));
  for (std::size_t i = n; i-- > 0;)
    for (std::size_t j = m; j-- > 0;)
      lcs[i][j] = sameRule(a[i], b[j]) ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  for (std::size_t i = 0, j = 0; i < n && j < m;) {
    if (sameRule(a[i], b[j])) out.push_back({i++, j++});
    else if (lcs[i + 1][j] >= lcs[i][j + 1]) ++i;
    else ++j;
  }
  return out;
}

}  // namespace

GridDiff diffGrids(const grids::Grid& before, const grids::Grid& after) {
  GridDiff out;
  const auto& a = before.rows;
  const auto& b = after.rows;
  std::vector<std::pair<std::size_t, std::size_t>> common = commonRows(a, b);
  common.push_back({a.size(), b.size()});  // a sentinel closing the last stretch
  std::size_t i = 0, j = 0;
  for (const auto& [ci, cj] : common) {
    // The stretch a[i..ci) against b[j..cj): pair same-INPUT rows in order.
    std::vector<bool> used(cj - j, false);
    for (std::size_t x = i; x < ci; ++x) {
      std::size_t y = j;
      while (y < cj && (used[y - j] || a[x].cell(engine::Attr::INPUT).text != b[y].cell(engine::Attr::INPUT).text)) ++y;
      if (y < cj) {
        used[y - j] = true;
        out.changed.push_back({a[x].id, b[y].id, cellChanges(a[x], b[y])});
      } else {
        out.removed.push_back(a[x].id);
      }
    }
    for (std::size_t y = j; y < cj; ++y)
      if (!used[y - j]) out.added.push_back(b[y].id);
    if (ci < a.size()) {
      if (a[ci].comment == b[cj].comment) ++out.unchanged;
      else out.changed.push_back({a[ci].id, b[cj].id, cellChanges(a[ci], b[cj])});
    }
    i = ci + 1;
    j = cj + 1;
  }
  std::map<std::string, std::size_t> position;
  for (std::size_t y = 0; y < b.size(); ++y) position.emplace(b[y].id, y);
  std::stable_sort(out.changed.begin(), out.changed.end(),
                   [&](const RowChange& x, const RowChange& y) { return position[x.after] < position[y.after]; });
  return out;
}

std::string formatGridDiff(const GridDiff& d, const grids::Grid& before, const grids::Grid& after) {
  const auto rowText = [](const grids::Row& r) {
    std::string t;
    for (const engine::AttributeSpec& s : engine::kAttributeSchema)
      if (!r.cell(s.id).text.empty()) t += std::string(t.empty() ? "" : ", ") + std::string(s.name) + " " + r.cell(s.id).text;
    return t + " -> " + r.style;
  };
  const auto find = [](const grids::Grid& g, const std::string& id) -> const grids::Row& {
    return *std::find_if(g.rows.begin(), g.rows.end(), [&](const grids::Row& r) { return r.id == id; });
  };
  std::string out;
  for (const std::string& id : d.removed) out += "removed " + id + ": " + rowText(find(before, id)) + "\n";
  for (const std::string& id : d.added) out += "added   " + id + ": " + rowText(find(after, id)) + "\n";
  for (const RowChange& c : d.changed) {
    out += "changed " + c.before + " -> " + c.after + ":";
    for (std::size_t k = 0; k < c.cells.size(); ++k)
      out += std::string(k ? ";" : "") + " " + c.cells[k].column + " \"" + c.cells[k].before + "\" -> \"" + c.cells[k].after + "\"";
    out += "\n";
  }
  out += std::to_string(d.added.size()) + " rows added, " + std::to_string(d.removed.size()) + " removed, " +
         std::to_string(d.changed.size()) + " changed, " + std::to_string(d.unchanged) + " unchanged\n";
  return out;
}

}  // namespace bifa::inference
