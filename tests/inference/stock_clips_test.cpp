// Interoperability, proved with a real program (issue 15): Debian's stock
// `clips` binary runs an exported pack's rules.clp on `bifa facts` output for
// 320 TEST characters, and its conclusion facts must equal bifa infer's
// styles on every segment.
#include "test_support.h"

#include "bifa/inference/clips_facts.h"
#include "bifa/inference/pack.h"
#include "bifa/inference/rules_allowlist.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <set>

#include <unistd.h>

namespace bifa::inference {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kCharacters = 320;

// Runs `command` and returns what it wrote to stdout.
std::string runCommand(const std::string& command) {
  std::string out;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  ::pclose(pipe);
  return out;
}

fs::path stockClips() {
  for (const char* dir : {"/usr/bin", "/usr/local/bin", "/bin"})
    if (fs::exists(fs::path(dir) / "clips")) return fs::path(dir) / "clips";
  return {};
}

TEST(StockClips, ExportedRulesAndFactsGiveBifaInfersStyles) {
  const fs::path clips = stockClips();
  ASSERT_FALSE(clips.empty()) << "Debian's clips binary is missing (scripts/setup installs it)";
  corpus::CorpusOptions co;
  co.split = corpus::Split::Test;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, co);
  ASSERT_GE(load.characters.size(), kCharacters);
  const StylePackLoad yan = loadStylePack("yan", test::stylesDir());
  ASSERT_TRUE(yan.ok());
  std::optional<Inferencer> inf = test::makeInferencer(yan.pack, test::shippedAnalyzer());
  ASSERT_TRUE(inf);

  // bifa infer's answer per segment id, in bifa infer --json's order.
  std::vector<engine::CharacterAnalysis> analyses;
  std::vector<std::set<std::string>> expected;
  for (std::size_t c = 0; c < kCharacters; ++c) {
    const CharacterInference r = inf->infer(test::tracesOf(load.characters[c]));
    for (const engine::StrokeResult& s : r.analysis.strokes) {
      if (!s.valid) continue;
      for (int k = 0; k < s.segmentCount; ++k) {
        const SegmentStyle& style = r.segments[std::size_t(s.firstSegment + k)];
        expected.emplace_back(style.styles.begin(), style.styles.end());
      }
    }
    analyses.push_back(r.analysis);
  }

  const PackBuild pack = buildPack(yan.pack);
  ASSERT_TRUE(pack.ok());
  const fs::path dir = fs::temp_directory_path() / ("bifa-stock-clips-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string facts = segmentDeffacts(analyses);
  // The facts are themselves allowed pack text: own templates only.
  EXPECT_TRUE(checkRules(*pack.tree.find("rules.clp") + facts).ok());
  { std::ofstream(dir / "rules.clp", std::ios::binary) << *pack.tree.find("rules.clp"); }
  { std::ofstream(dir / "facts.clp", std::ios::binary) << facts; }
  {
    std::ofstream script(dir / "run.clp", std::ios::binary);
    script << "(load \"" << (dir / "rules.clp").string() << "\")\n"
           << "(load \"" << (dir / "facts.clp").string() << "\")\n"
           << "(reset)\n(run)\n"
           << "(do-for-all-facts ((?c conclusion)) TRUE (printout t \"BIFA-CONCLUSION \" ?c:segment \" \" ?c:style crlf))\n"
           << "(exit)\n";
  }
  const std::string output = runCommand(clips.string() + " -f2 " + (dir / "run.clp").string() + " 2>&1");
  fs::remove_all(dir);

  std::map<long, std::set<std::string>> got;
  std::istringstream lines(output);
  std::string word;
  long conclusions = 0;
  while (lines >> word) {
    if (word != "BIFA-CONCLUSION") continue;
    long id = -1;
    std::string style;
    lines >> id >> style;
    got[id].insert(style);
    ++conclusions;
  }
  ASSERT_GT(conclusions, 0) << output.substr(0, 2000);
  long disagreements = 0, segments = 0;
  for (std::size_t id = 0; id < expected.size(); ++id) {
    ++segments;
    const auto it = got.find(long(id));
    const std::set<std::string> clipsStyles = it == got.end() ? std::set<std::string>{} : it->second;
    if (clipsStyles != expected[id]) ++disagreements;
    EXPECT_EQ(clipsStyles, expected[id]) << "segment " << id;
    if (disagreements > 5) break;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_EQ(got.size(), expected.size()) << "stock CLIPS concluded for ids bifa did not list";
  EXPECT_GE(segments, 2000);
}

}  // namespace
}  // namespace bifa::inference
