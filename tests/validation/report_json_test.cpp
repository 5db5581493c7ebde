// validation::toJson: the one writer of the bifa.validation/1 report, and
// labeledSegments, the corpus side's input.
#include "bifa/grids/csv.h"
#include "bifa/validation/report_json.h"

#include <gtest/gtest.h>

namespace bifa::validation {
namespace {

grids::Grid appendixGrid() {
  const grids::CsvImport imp = grids::importCsvFile(std::string(BIFA_SOURCE_DIR) + "/styles/yan/grid.appendix.csv");
  EXPECT_FALSE(imp.grid.rows.empty());
  return imp.grid;
}

TEST(ReportJson, SummaryAndFindingsMatchTheReport) {
  const grids::Grid grid = appendixGrid();
  const ValidationReport report = validateGrid(grid);
  const nlohmann::json j = toJson(report);
  EXPECT_EQ(j["schema"], "bifa.validation/1");
  EXPECT_EQ(j["ok"], report.ok());
  EXPECT_EQ(j["summary"]["errors"], report.count(Severity::Error));
  EXPECT_EQ(j["summary"]["overlapSets"], report.count(FindingKind::Overlap));
  EXPECT_EQ(j["summary"]["gapBoxes"], report.count(FindingKind::Gap));
  ASSERT_EQ(j["findings"].size(), report.findings.size());
  ASSERT_FALSE(report.findings.empty());
  for (std::size_t i = 0; i < report.findings.size(); ++i) {
    const Finding& f = report.findings[i];
    const nlohmann::json& x = j["findings"][i];
    EXPECT_EQ(x["code"], f.code);
    EXPECT_EQ(x["rules"], f.ruleIds);
    EXPECT_EQ(x["box"].size(), f.region.columns.size());
    EXPECT_EQ(x.contains("witness"), f.witness.has_value());
    EXPECT_FALSE(x.contains("corpus"));  // not ranked
    if (f.witness) {  // exact: a witness read back lies in its region
      const engine::SegmentAttributes& w = *f.witness;
      EXPECT_EQ(x["witness"]["HEADX"].get<double>(), w.number(engine::Attr::HEADX));
    }
  }
  // Optional parts appear only when given.
  EXPECT_FALSE(j.contains("corpus"));
  EXPECT_FALSE(j.contains("fixes"));
  const CorpusCheck check{123, 2.5, {{"永#1", engine::Attr::HEADX, 2.5, {"A1a"}, {"A1b"}}}};
  const std::vector<FixProposal> fixes = proposeFixes(grid, report);
  const nlohmann::json both = toJson(report, &check, &fixes);
  EXPECT_EQ(both["corpus"]["segments"], 123);
  EXPECT_EQ(both["corpus"]["epsilon"], 2.5);
  ASSERT_EQ(both["sensitive"].size(), 1u);
  EXPECT_EQ(both["sensitive"][0]["attribute"], "HEADX");
  EXPECT_EQ(both["sensitive"][0]["after"][0], "A1b");
  EXPECT_EQ(both["fixes"].size(), fixes.size());
}

TEST(ReportJson, LabeledSegmentsNumberTheSegmentsFromOne) {
  engine::CharacterAnalysis a;
  a.segments.resize(3);
  a.segments[2].attributes.headX = 17;
  const std::vector<LabeledVector> v = labeledSegments(a, "永");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0].label, "永#1");
  EXPECT_EQ(v[2].label, "永#3");
  EXPECT_EQ(v[2].attributes.number(engine::Attr::HEADX), 17);
  EXPECT_TRUE(labeledSegments(engine::CharacterAnalysis{}, "x").empty());
}

}  // namespace
}  // namespace bifa::validation
