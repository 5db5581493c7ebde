// RFC 4180 reader/writer for grids. A hand-written state machine rather than
// a library: diagnostics need the exact line, column and byte offset, and the
// writer must reproduce canonical input byte for byte (issue 3, "round-trips
// byte-exact").
#include "bifa/grids/csv.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace bifa::grids {

std::int64_t firstInvalidUtf8(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    if (c < 0x80) { ++i; continue; }
    std::size_t len = 0;
    unsigned int cp = 0;
    if (c >= 0xC2 && c <= 0xDF) { len = 2; cp = c & 0x1Fu; }
    else if (c >= 0xE0 && c <= 0xEF) { len = 3; cp = c & 0x0Fu; }
    else if (c >= 0xF0 && c <= 0xF4) { len = 4; cp = c & 0x07u; }
    else return std::int64_t(i);  // continuation byte, C0/C1 overlong lead, or > F4
    if (i + len > n) return std::int64_t(i);
    for (std::size_t k = 1; k < len; ++k) {
      if ((s[i + k] & 0xC0u) != 0x80u) return std::int64_t(i);
      cp = (cp << 6) | (s[i + k] & 0x3Fu);
    }
    // Overlong 3/4-byte forms, UTF-16 surrogates, beyond U+10FFFF.
    if ((len == 3 && cp < 0x800) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)) ||
        (cp >= 0xD800 && cp <= 0xDFFF))
      return std::int64_t(i);
    i += len;
  }
  return -1;
}

namespace {

// Byte offset -> 1-based line and column.
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) {
    m_starts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') m_starts.push_back(std::int64_t(i) + 1);
  }
  Location locate(std::int64_t offset, std::string_view file) const {
    const auto it = std::upper_bound(m_starts.begin(), m_starts.end(), offset);
    const auto line = std::size_t(it - m_starts.begin());  // >= 1
    Location where;
    where.file = std::string(file);
    where.line = int(line);
    where.column = int(offset - m_starts[line - 1]) + 1;
    where.offset = offset;
    return where;
  }

 private:
  std::vector<std::int64_t> m_starts;
};

Diagnostic make(Severity s, const char* code, std::string message, Location where) {
  Diagnostic d;
  d.severity = s;
  d.code = code;
  d.message = std::move(message);
  d.where = std::move(where);
  return d;
}

bool needsQuotes(std::string_view t) {
  return t.find_first_of(",\"\r\n") != std::string_view::npos;
}

// The state machine over the records (RFC 4180): reads from `pos` on,
// appends the fatal error that stops it to `diagnostics`, and notes what
// is readable but not what export writes.
class CsvScanner {
 public:
  CsvScanner(std::string_view text, std::size_t pos, const LineIndex& lines, std::string_view fileName,
             Diagnostics& diagnostics)
      : m_text(text), m_n(text.size()), m_pos(pos), m_lines(lines), m_file(fileName), m_diagnostics(diagnostics) {}

  bool atEnd() const { return m_pos >= m_n; }

  // The record at the current position; false on a fatal error (the record
  // is incomplete).
  bool record(CsvRecord& record) {
    record.line = locate(m_pos).line;
    bool endOfRecord = false;
    while (!endOfRecord) {
      CsvField field;
      if (!readField(field)) return false;
      record.fields.push_back(std::move(field));
      if (!separator(endOfRecord)) return false;
    }
    return true;
  }

  bool sawCrlf = false, sawNeedlessQuotes = false, missingFinalNewline = false;

 private:
  Location locate(std::size_t offset) const { return m_lines.locate(std::int64_t(offset), m_file); }
  void fatal(const char* code, std::string message, Location where) {
    m_diagnostics.push_back(make(Severity::Error, code, std::move(message), std::move(where)));
  }

  bool readField(CsvField& field) {
    const Location at = locate(m_pos);
    field.line = at.line;
    field.column = at.column;
    field.offset = at.offset;
    return m_pos < m_n && m_text[m_pos] == '"' ? quotedField(field, at) : plainField(field);
  }

  bool quotedField(CsvField& field, const Location& at) {
    field.quoted = true;
    std::size_t i = m_pos + 1;
    bool closed = false;
    while (i < m_n) {
      if (m_text[i] == '"') {
        if (i + 1 < m_n && m_text[i + 1] == '"') { field.text += '"'; i += 2; continue; }
        closed = true;
        ++i;
        break;
      }
      field.text += m_text[i++];
    }
    if (!closed) {
      fatal("csv.unterminated-quote", "quoted field is not closed before the end of the file", at);
      return false;
    }
    if (!needsQuotes(field.text)) sawNeedlessQuotes = true;
    m_pos = i;
    if (m_pos < m_n && m_text[m_pos] != ',' && m_text[m_pos] != '\n' && m_text[m_pos] != '\r') {
      fatal("csv.text-after-quote", "expected ',' or end of line after a closing quote", locate(m_pos));
      return false;
    }
    return true;
  }

  bool plainField(CsvField& field) {
    std::size_t i = m_pos;
    while (i < m_n && m_text[i] != ',' && m_text[i] != '\n' && m_text[i] != '\r') {
      if (m_text[i] == '"') {
        fatal("csv.quote-in-field", "a '\"' inside an unquoted field (quote the whole field and double it)", locate(i));
        return false;
      }
      ++i;
    }
    field.text.assign(m_text.substr(m_pos, i - m_pos));
    m_pos = i;
    return true;
  }

  // Field separator or record end (endOfRecord set); false on a bare CR.
  bool separator(bool& endOfRecord) {
    if (m_pos >= m_n) {
      missingFinalNewline = true;
      endOfRecord = true;
    } else if (m_text[m_pos] == ',') {
      ++m_pos;
    } else if (m_text[m_pos] == '\n') {
      ++m_pos;
      endOfRecord = true;
    } else {  // '\r'
      if (m_pos + 1 < m_n && m_text[m_pos + 1] == '\n') {
        sawCrlf = true;
        m_pos += 2;
        endOfRecord = true;
      } else {
        fatal("csv.bare-cr", "carriage return not followed by line feed", locate(m_pos));
        return false;
      }
    }
    return true;
  }

  std::string_view m_text;
  std::size_t m_n;
  std::size_t m_pos;
  const LineIndex& m_lines;
  std::string_view m_file;
  Diagnostics& m_diagnostics;
};

}  // namespace

CsvTable readCsv(std::string_view text, std::string_view fileName) {
  CsvTable out;
  if (text.size() > kMaxCsvBytes) {
    Location where;
    where.file = std::string(fileName);
    out.diagnostics.push_back(make(Severity::Error, "csv.too-large",
                                   "the grid is " + std::to_string(text.size()) + " bytes; the limit is " +
                                       std::to_string(kMaxCsvBytes),
                                   where));
    return out;
  }
  const LineIndex lines(text);
  const std::int64_t bad = firstInvalidUtf8(text);
  if (bad >= 0) {
    out.diagnostics.push_back(make(Severity::Error, "csv.bad-utf8", "the file is not valid UTF-8",
                                   lines.locate(bad, fileName)));
    return out;
  }
  std::size_t pos = 0;
  const std::size_t n = text.size();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") {
    pos = 3;
    out.diagnostics.push_back(make(Severity::Info, "csv.non-canonical",
                                   "UTF-8 byte-order mark ignored; export writes none", lines.locate(0, fileName)));
  }
  if (pos >= n) {
    out.diagnostics.push_back(make(Severity::Error, "csv.empty", "the file has no records", lines.locate(0, fileName)));
    return out;
  }
  CsvScanner scan(text, pos, lines, fileName, out.diagnostics);
  bool fatal = false;
  while (!scan.atEnd() && !fatal) {
    CsvRecord record;
    if (scan.record(record)) out.records.push_back(std::move(record));
    else fatal = true;
  }
  if (scan.sawCrlf)
    out.diagnostics.push_back(make(Severity::Info, "csv.non-canonical",
                                   "CRLF line ends read; export writes LF", lines.locate(0, fileName)));
  if (scan.sawNeedlessQuotes)
    out.diagnostics.push_back(make(Severity::Info, "csv.non-canonical",
                                   "quotes around fields that need none; export drops them",
                                   lines.locate(0, fileName)));
  if (scan.missingFinalNewline && !fatal)
    out.diagnostics.push_back(make(Severity::Info, "csv.non-canonical",
                                   "no line end after the last record; export adds one",
                                   lines.locate(std::int64_t(n), fileName)));
  return out;
}

namespace {

// Header: exactly the schema's column names, in order, then optionally
// COMMENT as the last column. Order is checked only when every name is
// known and present, so one missing or misspelt column does not also report
// every column after it as misplaced.
bool checkHeader(const CsvRecord& header, const LineIndex& lines, std::string_view fileName, Diagnostics& diagnostics) {
  bool ok = true;
  std::vector<int> found(header.fields.size(), -1);
  for (std::size_t i = 0; i < header.fields.size(); ++i) {
    const CsvField& f = header.fields[i];
    for (int c = 0; c < kColumnCount; ++c)
      if (columnName(c) == f.text) found[i] = c;
    if (f.text == kCommentColumnName) found[i] = kColumnCount;
    if (found[i] < 0) {
      diagnostics.push_back(make(Severity::Error, "csv.unknown-column", "unknown column '" + f.text + "' in the header",
                                 lines.locate(f.offset, fileName)));
      ok = false;
    }
  }
  for (int c = 0; c < kColumnCount; ++c) {
    if (std::find(found.begin(), found.end(), c) == found.end()) {
      diagnostics.push_back(make(Severity::Error, "csv.missing-column",
                                 "the header lacks column '" + std::string(columnName(c)) + "'",
                                 lines.locate(header.fields.front().offset, fileName)));
      ok = false;
    }
  }
  if (!ok) return false;
  for (std::size_t i = 0; i < header.fields.size(); ++i)
    if (found[i] != int(i)) {
      const std::string place = found[i] == kColumnCount ? "the last column" : "column " + std::to_string(found[i] + 1);
      diagnostics.push_back(make(Severity::Error, "csv.column-order",
                                 "column '" + header.fields[i].text + "' must be " + place + ", not column " +
                                     std::to_string(i + 1),
                                 lines.locate(header.fields[i].offset, fileName)));
      ok = false;
    }
  return ok;
}

}  // namespace

CsvImport importCsv(std::string_view text, std::string_view fileName, std::string_view gridName,
                    const codes::StyleCodeList& codes) {
  CsvImport out;
  if (!gridName.empty()) out.grid.name = std::string(gridName);
  else if (!fileName.empty()) out.grid.name = std::filesystem::path(std::string(fileName)).stem().string();
  if (out.grid.name.empty()) out.grid.name = "grid";

  CsvTable table = readCsv(text, fileName);
  out.diagnostics = std::move(table.diagnostics);
  if (table.records.empty()) return out;
  const LineIndex lines(text);
  if (table.records.size() - 1 > kMaxGridRows) {
    out.diagnostics.push_back(make(Severity::Error, "csv.too-many-rows",
                                   std::to_string(table.records.size() - 1) + " rows; the limit is " +
                                       std::to_string(kMaxGridRows),
                                   lines.locate(table.records[kMaxGridRows + 1].fields.empty()
                                                    ? 0
                                                    : table.records[kMaxGridRows + 1].fields.front().offset,
                                                fileName)));
    return out;
  }

  const CsvRecord& header = table.records.front();
  if (!checkHeader(header, lines, fileName, out.diagnostics)) return out;
  out.grid.commentColumn = header.fields.size() == std::size_t(kColumnCount) + 1;
  const std::size_t fields = header.fields.size();

  for (std::size_t r = 1; r < table.records.size(); ++r) {
    const CsvRecord& rec = table.records[r];
    const int rowNumber = int(r);
    if (rec.fields.size() != fields) {
      out.diagnostics.push_back(make(Severity::Error, "csv.field-count",
                                     "row " + std::to_string(rowNumber) + " has " +
                                         std::to_string(rec.fields.size()) + " fields, expected " +
                                         std::to_string(fields),
                                     lines.locate(rec.fields.front().offset, fileName)));
      continue;
    }
    Row row;
    row.id = rowIdFor(rowNumber);
    for (int c = 0; c < engine::kAttributeCount; ++c) {
      const CsvField& f = rec.fields[std::size_t(c)];
      CellPosition at{rowNumber, c + 1, row.id};
      Diagnostics cellDiagnostics;
      row.cells[std::size_t(c)] = makeCell(f.text, engine::Attr(c), at, cellDiagnostics);
      for (Diagnostic& d : cellDiagnostics) {
        // Map the in-cell offset to the file: walk the raw field, where a
        // doubled quote is one decoded byte (only quoted fields differ).
        std::int64_t raw = f.offset + (f.quoted ? 1 : 0);
        for (std::int64_t k = 0; k < d.where.offset && raw < std::int64_t(text.size()); ++k)
          raw += (f.quoted && text[std::size_t(raw)] == '"') ? 2 : 1;
        Location where = lines.locate(raw, fileName);
        where.path = d.where.path;
        d.message += " (row " + std::to_string(rowNumber) + ", column " + std::string(columnName(c)) + ")";
        d.where = std::move(where);
        out.diagnostics.push_back(std::move(d));
      }
    }
    const CsvField& style = rec.fields[std::size_t(kStyleColumn)];
    row.style = style.text;
    if (out.grid.commentColumn) row.comment = rec.fields[std::size_t(kColumnCount)].text;
    const codes::StyleCode* declared = codes.find(style.text);
    if (declared == nullptr) {
      Location where = lines.locate(style.offset, fileName);
      where.path = row.id + ".STYLE[0]";
      out.diagnostics.push_back(make(Severity::Error, "grid.unknown-style",
                                     "'" + style.text + "' is not a style code of " + codes.source() + " (row " +
                                         std::to_string(rowNumber) + ")",
                                     where));
    } else {
      // The style refines one phase-1 code (its declared INPUT); a row whose
      // INPUT cell names another one can never fire as meant.
      const Cell& input = row.cell(engine::Attr::INPUT);
      if (input.valid && input.condition.alternatives.size() == 1 &&
          input.condition.alternatives[0].atoms.size() == 1) {
        const auto* t = std::get_if<SymbolTerm>(&input.condition.alternatives[0].atoms[0].term);
        if (t && !t->negated && engine::name(t->code) != declared->input) {
          Location where = lines.locate(style.offset, fileName);
          where.path = row.id + ".STYLE[0]";
          out.diagnostics.push_back(make(Severity::Warning, "grid.style-input-mismatch",
                                         "style " + style.text + " refines INPUT " + declared->input + ", not INPUT " +
                                             std::string(engine::name(t->code)) + " (row " +
                                             std::to_string(rowNumber) + ")",
                                         where));
        }
      }
    }
    out.grid.rows.push_back(std::move(row));
  }
  return out;
}

std::string csvField(std::string_view text) {
  if (!needsQuotes(text)) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string exportCsv(const Grid& grid) {
  std::string out;
  for (int c = 0; c < kColumnCount; ++c) {
    if (c) out += ',';
    out += columnName(c);
  }
  const bool comments = grid.commentColumn || std::any_of(grid.rows.begin(), grid.rows.end(),
                                                         [](const Row& r) { return !r.comment.empty(); });
  if (comments) out += "," + std::string(kCommentColumnName);
  out += '\n';
  for (const Row& row : grid.rows) {
    for (const Cell& cell : row.cells) {
      out += csvField(cell.text);
      out += ',';
    }
    out += csvField(row.style);
    if (comments) out += "," + csvField(row.comment);
    out += '\n';
  }
  return out;
}

CsvImport importCsvFile(const std::filesystem::path& path, std::string_view gridName,
                        const codes::StyleCodeList& codes) {
  CsvImport out;
  Location where;
  where.file = path.string();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || !std::filesystem::is_regular_file(path, ec)) {
    out.diagnostics.push_back(make(Severity::Error, "csv.io", "cannot read the file" + (ec ? ": " + ec.message() : ""), where));
    return out;
  }
  if (size > kMaxCsvBytes) {
    out.diagnostics.push_back(make(Severity::Error, "csv.too-large",
                                   "the grid is " + std::to_string(size) + " bytes; the limit is " +
                                       std::to_string(kMaxCsvBytes),
                                   where));
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  std::string text(std::size_t(size), '\0');
  if (!in || !in.read(text.data(), std::streamsize(size))) {
    out.diagnostics.push_back(make(Severity::Error, "csv.io", "cannot read the file", where));
    return out;
  }
  return importCsv(text, where.file, gridName, codes);
}

}  // namespace bifa::grids
