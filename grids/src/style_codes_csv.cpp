// codes.csv: a pack's style codes (issue 19). The rules an entry obeys are
// codes::checkStyleCode's, so this reader and the workbench's code editor
// refuse the same things; this file adds the file's own: columns, field
// counts, duplicates.
#include "bifa/grids/style_codes_csv.h"

#include "bifa/grids/csv.h"

#include <array>
#include <fstream>
#include <map>
#include <optional>

namespace bifa::grids {

namespace {

enum class Column { Code, Input, Name, Description, Example };
constexpr std::array<std::string_view, 5> kColumns = {"CODE", "INPUT", "NAME", "DESCRIPTION", "EXAMPLE"};
constexpr int kRequired = 3;  // CODE, INPUT, NAME

Location at(const CsvField& f, std::string_view file, std::string_view column) {
  Location w;
  w.file = std::string(file);
  w.line = f.line;
  w.column = f.column;
  w.offset = f.offset;
  w.path = std::to_string(f.line) + "." + std::string(column);
  return w;
}

Diagnostic diag(Severity s, std::string code, std::string message, Location where) {
  return {s, std::move(code), std::move(message), std::move(where)};
}

}  // namespace

StyleCodesRead readStyleCodes(std::string_view text, std::string_view fileName, std::string source) {
  StyleCodesRead out;
  Diagnostics& diags = out.diagnostics;
  std::vector<codes::StyleCode> entries;
  const std::string listName = source.empty() ? std::string(fileName) : std::move(source);
  const auto finish = [&] {
    out.codes = codes::StyleCodeList(std::move(entries), listName);
    return std::move(out);
  };
  if (text.size() > kMaxStyleCodesBytes) {
    Location w;
    w.file = std::string(fileName);
    diags.push_back(diag(Severity::Error, "codes.too-large",
                         "the codes file is " + std::to_string(text.size()) + " bytes; the limit is " +
                             std::to_string(kMaxStyleCodesBytes),
                         w));
    return finish();
  }
  CsvTable table = readCsv(text, fileName);
  for (Diagnostic& d : table.diagnostics)
    if (d.code != "csv.non-canonical") diags.push_back(std::move(d));
  if (hasErrors(diags) || table.records.empty()) return finish();

  // The header: each of the five names at most once; CODE, INPUT and NAME required.
  const CsvRecord& header = table.records.front();
  std::vector<int> kinds;
  std::array<bool, kColumns.size()> seen{};
  bool fatal = false;
  for (const CsvField& f : header.fields) {
    int kind = -1;
    for (std::size_t k = 0; k < kColumns.size(); ++k)
      if (f.text == kColumns[k]) kind = int(k);
    if (kind < 0) {
      diags.push_back(diag(Severity::Error, "codes.unknown-column",
                           "unknown column \"" + f.text + "\"; expected CODE, INPUT, NAME, DESCRIPTION, EXAMPLE",
                           at(f, fileName, f.text)));
      fatal = true;
      continue;
    }
    if (seen[std::size_t(kind)]) {
      diags.push_back(diag(Severity::Error, "codes.duplicate-column", "column " + f.text + " appears twice",
                           at(f, fileName, f.text)));
      fatal = true;
    }
    seen[std::size_t(kind)] = true;
    kinds.push_back(kind);
  }
  for (int k = 0; k < kRequired; ++k)
    if (!seen[std::size_t(k)]) {
      diags.push_back(diag(Severity::Error, "codes.missing-column",
                           "the header has no " + std::string(kColumns[std::size_t(k)]) + " column",
                           at(header.fields.front(), fileName, kColumns[std::size_t(k)])));
      fatal = true;
    }
  if (fatal) return finish();
  if (table.records.size() - 1 > kMaxStyleCodes) {
    diags.push_back(diag(Severity::Error, "codes.too-many",
                         std::to_string(table.records.size() - 1) + " codes; the limit is " +
                             std::to_string(kMaxStyleCodes),
                         at(table.records[kMaxStyleCodes + 1].fields.front(), fileName, "CODE")));
    return finish();
  }

  std::map<std::string, int, std::less<>> firstLine;  // code -> the line that listed it
  for (std::size_t r = 1; r < table.records.size(); ++r) {
    const CsvRecord& rec = table.records[r];
    if (rec.fields.size() != kinds.size()) {
      diags.push_back(diag(Severity::Error, "codes.field-count",
                           "line " + std::to_string(rec.line) + " has " + std::to_string(rec.fields.size()) +
                               " fields, expected " + std::to_string(kinds.size()),
                           at(rec.fields.front(), fileName, "CODE")));
      continue;
    }
    codes::StyleCode e;
    std::array<const CsvField*, kColumns.size()> field{};
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      field[std::size_t(kinds[i])] = &rec.fields[i];
      std::string& target = kinds[i] == int(Column::Code)          ? e.code
                            : kinds[i] == int(Column::Input)       ? e.input
                            : kinds[i] == int(Column::Name)        ? e.name
                            : kinds[i] == int(Column::Description) ? e.description
                                                                   : e.example;
      target = rec.fields[i].text;
    }
    const std::string_view problem = codes::styleCodeProblem(e);
    if (!problem.empty()) {
      const Column column = problem == "bad-input"                                ? Column::Input
                            : problem == "empty-name" || problem == "bad-name" ? Column::Name
                            : problem == "bad-example"                          ? Column::Example
                                                                                : Column::Code;
      diags.push_back(diag(Severity::Error, "codes." + std::string(problem), *codes::checkStyleCode(e),
                           at(*field[std::size_t(column)], fileName, kColumns[std::size_t(column)])));
      continue;
    }
    if (const auto it = firstLine.find(e.code); it != firstLine.end()) {
      diags.push_back(diag(Severity::Error, "codes.duplicate-code",
                           "code " + e.code + " is listed twice (first on line " + std::to_string(it->second) + ")",
                           at(*field[std::size_t(Column::Code)], fileName, "CODE")));
      continue;
    }
    firstLine.emplace(e.code, rec.line);
    entries.push_back(std::move(e));
  }
  if (entries.empty() && !hasErrors(diags)) {
    Location w = at(header.fields.front(), fileName, "CODE");
    diags.push_back(diag(Severity::Error, "codes.empty", "the list declares no style code: no row could conclude", w));
  }
  return finish();
}

StyleCodesRead readStyleCodesFile(const std::filesystem::path& path, std::string source) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  std::string text;
  bool ok = !ec && std::filesystem::is_regular_file(path, ec);
  if (ok && size <= kMaxStyleCodesBytes) {
    std::ifstream in(path, std::ios::binary);
    text.resize(std::size_t(size));
    ok = in && in.read(text.data(), std::streamsize(size));
  }
  if (!ok) {
    StyleCodesRead out;
    Location w;
    w.file = path.string();
    out.diagnostics.push_back(diag(Severity::Error, "codes.io", "cannot read the codes file", w));
    return out;
  }
  if (size > kMaxStyleCodesBytes) text.assign(kMaxStyleCodesBytes + 1, ' ');  // refused by size alone
  return readStyleCodes(text, path.string(), source.empty() ? path.string() : std::move(source));
}

std::string writeStyleCodes(const codes::StyleCodeList& list) {
  std::string out = "CODE,INPUT,NAME,DESCRIPTION,EXAMPLE\n";
  for (const codes::StyleCode& e : list.entries()) {
    out += csvField(e.code) + "," + csvField(e.input) + "," + csvField(e.name) + "," + csvField(e.description) + "," +
           csvField(e.example) + "\n";
  }
  return out;
}

}  // namespace bifa::grids
