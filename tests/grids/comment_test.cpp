// The optional COMMENT column: the expert's note on a row. It is kept
// verbatim, round-trips byte for byte, must be the last column, and reaches
// the compiled rules only as a CLIPS comment on one line.
#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"

#include <gtest/gtest.h>

using namespace bifa;

namespace {

std::string header(bool comment) {
  std::string h;
  for (int c = 0; c < grids::kColumnCount; ++c) h += (c ? "," : "") + std::string(grids::columnName(c));
  return h + (comment ? ",COMMENT\n" : "\n");
}

// A row of INPUT `input`, STRKN `strkn`, STYLE `style`, then `tail` (",..." or "").
std::string row(const std::string& input, const std::string& strkn, const std::string& style, const std::string& tail) {
  std::string r = input;
  for (int c = 1; c < engine::kAttributeCount; ++c) r += "," + std::string(c == int(engine::Attr::STRKN) ? strkn : "");
  return r + "," + style + tail + "\n";
}

bool has(const Diagnostics& ds, const std::string& code) {
  for (const Diagnostic& d : ds)
    if (d.code == code) return true;
  return false;
}

}  // namespace

TEST(GridComments, RoundTripByteForByte) {
  const std::string text = header(true) + row("A1", "<4", "A1c", ",\"thin head, as in 三\"") +
                           row("A1", ">=4", "A1b", ",\"says \"\"heavy\"\"\"") + row("B1", "", "B1a", ",");
  const grids::CsvImport in = grids::importCsv(text, "g.csv", "g");
  ASSERT_FALSE(hasErrors(in.diagnostics));
  ASSERT_EQ(in.grid.rows.size(), 3u);
  EXPECT_EQ(in.grid.rows[0].comment, "thin head, as in 三");
  EXPECT_EQ(in.grid.rows[1].comment, "says \"heavy\"");
  EXPECT_EQ(in.grid.rows[2].comment, "");
  EXPECT_EQ(grids::exportCsv(in.grid), text);
  // A COMMENT column whose cells are all empty is kept as well.
  const std::string empty = header(true) + row("A1", "", "A1a", ",");
  EXPECT_EQ(grids::exportCsv(grids::importCsv(empty, "e.csv", "e").grid), empty);
  // Without the column, nothing changes: the shipped grids have none.
  const std::string plain = header(false) + row("A1", "", "A1a", "");
  const grids::CsvImport p = grids::importCsv(plain, "p.csv", "p");
  EXPECT_FALSE(p.grid.commentColumn);
  EXPECT_EQ(grids::exportCsv(p.grid), plain);
  // A comment set on a grid without the column adds it.
  grids::Grid noted = p.grid;
  noted.rows[0].comment = "note";
  EXPECT_EQ(grids::exportCsv(noted), header(true) + row("A1", "", "A1a", ",note"));
}

TEST(GridComments, MustBeTheLastColumnAndCountAsAField) {
  std::string h;
  for (int c = 0; c < grids::kColumnCount; ++c) h += std::string(grids::columnName(c)) + (c == 0 ? ",COMMENT," : ",");
  h.back() = '\n';
  const grids::CsvImport early = grids::importCsv(h + row("A1", "", "A1a", ",x"), "early.csv", "g");
  ASSERT_TRUE(has(early.diagnostics, "csv.column-order"));
  bool named = false;
  for (const Diagnostic& d : early.diagnostics)
    named |= d.code == "csv.column-order" && d.message.find("'COMMENT' must be the last column") != std::string::npos &&
             d.where.line == 1 && d.where.column == 7;
  EXPECT_TRUE(named);
  const grids::CsvImport missing = grids::importCsv(header(true) + row("A1", "", "A1a", ""), "m.csv", "g");
  EXPECT_TRUE(has(missing.diagnostics, "csv.field-count"));
  const grids::CsvImport twice = grids::importCsv(header(false).substr(0, header(false).size() - 1) + ",COMMENT,COMMENT\n",
                                                  "t.csv", "g");
  EXPECT_TRUE(hasErrors(twice.diagnostics));
}

TEST(GridComments, CompileToOneCommentLineAboveTheRule) {
  grids::CsvImport in = grids::importCsv(header(true) + row("A1", "<4", "A1c", ",\"a note\"") + row("A1", ">=4", "A1b", ","),
                                         "g.csv", "g");
  ASSERT_FALSE(hasErrors(in.diagnostics));
  // A comment that tries to end its line and start a rule of its own.
  in.grid.rows[1].comment = "x\n(defrule evil => (exit))\r\n";
  const grids::CompileResult out = grids::compileToClips(in.grid);
  ASSERT_FALSE(hasErrors(out.diagnostics));
  EXPECT_NE(out.clips.find("; a note\n(defrule "), std::string::npos);
  EXPECT_NE(out.clips.find("; x (defrule evil => (exit))  \n(defrule "), std::string::npos);
  // Every line of the note's text is a comment line.
  std::size_t at = out.clips.find("(defrule evil");
  ASSERT_NE(at, std::string::npos);
  const std::size_t lineStart = out.clips.rfind('\n', at) + 1;
  EXPECT_EQ(out.clips[lineStart], ';');
}
