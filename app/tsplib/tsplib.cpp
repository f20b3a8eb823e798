#include "omnitopo/app/tsplib/tsplib.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace omnitopo::tsplib {

namespace {

struct Line {
  std::string_view text;
  std::size_t number;  // 1-based
};

std::vector<Line> splitLines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t begin = 0, number = 1;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(begin, end - begin);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    lines.push_back({l, number++});
    if (end == text.size()) break;
    begin = end + 1;
  }
  return lines;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    std::size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

/// The keyword a line starts with ("DIMENSION" in "DIMENSION : 17"), or "" if it does not start with a letter.
std::string_view keywordOf(std::string_view line) {
  line = trim(line);
  std::size_t k = 0;
  while (k < line.size() && (std::isalnum(static_cast<unsigned char>(line[k])) || line[k] == '_')) ++k;
  if (k == 0 || !std::isalpha(static_cast<unsigned char>(line[0]))) return {};
  return line.substr(0, k);
}

/// The value after "KEY :" (colon optional), trimmed.
std::string_view valueOf(std::string_view line, std::string_view key) {
  std::string_view rest = trim(trim(line).substr(key.size()));
  if (!rest.empty() && rest.front() == ':') rest.remove_prefix(1);
  return trim(rest);
}

std::optional<long long> toInteger(std::string_view tok) {
  long long v = 0;
  const char* first = tok.data();
  const char* last = tok.data() + tok.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || first == last) return std::nullopt;
  return v;
}

bool isSectionKeyword(std::string_view k) { return k.size() > 8 && k.substr(k.size() - 8) == "_SECTION"; }

bool isHeaderKeyword(std::string_view k) {
  for (std::string_view known : {"NAME", "TYPE", "COMMENT", "DIMENSION", "EDGE_WEIGHT_TYPE", "EDGE_WEIGHT_FORMAT",
                                 "CAPACITY", "NODE_COORD_TYPE", "DISPLAY_DATA_TYPE", "EDGE_DATA_FORMAT", "EOF"})
    if (k == known) return true;
  return false;
}

/// Cells (i, j) filled by the k-th number of a format, in order. Triangular formats are symmetric.
std::vector<std::pair<std::size_t, std::size_t>> cellOrder(std::string_view format, std::size_t n) {
  std::vector<std::pair<std::size_t, std::size_t>> cells;
  auto rows = [&](bool upper, bool diag) {
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t lo = upper ? (diag ? i : i + 1) : 0;
      const std::size_t hi = upper ? n : (diag ? i + 1 : i);
      for (std::size_t j = lo; j < hi; ++j) cells.emplace_back(i, j);
    }
  };
  if (format == "FULL_MATRIX") {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) cells.emplace_back(i, j);
  } else if (format == "UPPER_ROW" || format == "LOWER_COL") {  // LOWER_COL is UPPER_ROW transposed
    rows(true, false);
  } else if (format == "LOWER_ROW" || format == "UPPER_COL") {
    rows(false, false);
  } else if (format == "UPPER_DIAG_ROW" || format == "LOWER_DIAG_COL") {
    rows(true, true);
  } else if (format == "LOWER_DIAG_ROW" || format == "UPPER_DIAG_COL") {
    rows(false, true);
  }
  return cells;
}

bool knownFormat(std::string_view f) {
  for (std::string_view known : {"FULL_MATRIX", "UPPER_ROW", "LOWER_ROW", "UPPER_DIAG_ROW", "LOWER_DIAG_ROW",
                                 "UPPER_COL", "LOWER_COL", "UPPER_DIAG_COL", "LOWER_DIAG_COL"})
    if (f == known) return true;
  return false;
}

}  // namespace

Result<Instance> parse(std::string_view text, std::string_view source) {
  const std::string src(source);
  auto at = [&](std::size_t line) { return src + ":" + std::to_string(line); };
  const std::vector<Line> lines = splitLines(text);
  std::string name, type, comment, format, weight_type;
  std::optional<std::size_t> dimension;
  std::size_t dimension_line = 0;
  std::vector<atsp::Cost> values;
  std::vector<std::size_t> value_lines;
  bool have_section = false;
  std::size_t section_line = 0;

  for (std::size_t li = 0; li < lines.size(); ++li) {
    const Line& line = lines[li];
    if (trim(line.text).empty()) continue;
    const std::string_view key = keywordOf(line.text);
    if (key.empty())
      return Error{"expected a KEYWORD line, found '" + std::string(trim(line.text).substr(0, 40)) + "'",
                   at(line.number)};
    if (key == "EOF") break;
    if (key == "EDGE_WEIGHT_SECTION") {
      if (!dimension) return Error{"EDGE_WEIGHT_SECTION: DIMENSION must come before it", at(line.number)};
      if (weight_type != "EXPLICIT")
        return Error{"EDGE_WEIGHT_SECTION: EDGE_WEIGHT_TYPE must be EXPLICIT before it", at(line.number)};
      if (format.empty()) format = "FULL_MATRIX";  // TSPLIB's default for EXPLICIT
      have_section = true;
      section_line = line.number;
      std::size_t lj = li + 1;
      for (; lj < lines.size(); ++lj) {
        const std::string_view k = keywordOf(lines[lj].text);
        if (!k.empty() && (isHeaderKeyword(k) || isSectionKeyword(k))) break;
        for (std::string_view tok : tokens(lines[lj].text)) {
          const auto v = toInteger(tok);
          if (!v)
            return Error{"EDGE_WEIGHT_SECTION: non-numeric entry '" + std::string(tok.substr(0, 40)) + "'",
                         at(lines[lj].number)};
          if (*v < 0 || *v > atsp::kMaxArcCost)
            return Error{"EDGE_WEIGHT_SECTION: weight " + std::to_string(*v) + " outside [0, " +
                             std::to_string(atsp::kMaxArcCost) + "]",
                         at(lines[lj].number)};
          values.push_back(static_cast<atsp::Cost>(*v));
          value_lines.push_back(lines[lj].number);
        }
      }
      li = lj - 1;
      continue;
    }
    if (isSectionKeyword(key)) {
      if (key != "DISPLAY_DATA_SECTION")
        return Error{std::string(key) + ": not supported (only EXPLICIT EDGE_WEIGHT_SECTION)", at(line.number)};
      std::size_t lj = li + 1;  // display coordinates are irrelevant to the costs: skip them
      while (lj < lines.size() && keywordOf(lines[lj].text).empty()) ++lj;
      li = lj - 1;
      continue;
    }
    const std::string value(valueOf(line.text, key));
    if (key == "NAME") {
      name = value;
    } else if (key == "TYPE") {
      if (value != "ATSP" && value != "TSP") return Error{"TYPE: '" + value + "' is not ATSP or TSP", at(line.number)};
      type = value;
    } else if (key == "COMMENT") {
      comment += (comment.empty() ? "" : "; ") + value;
    } else if (key == "DIMENSION") {
      const auto d = toInteger(value);
      if (!d || *d < 1 || static_cast<unsigned long long>(*d) > atsp::kMaxNodes)
        return Error{"DIMENSION: '" + value + "' is not an integer in [1, " + std::to_string(atsp::kMaxNodes) + "]",
                     at(line.number)};
      dimension = static_cast<std::size_t>(*d);
      dimension_line = line.number;
    } else if (key == "EDGE_WEIGHT_TYPE") {
      if (value != "EXPLICIT")
        return Error{"EDGE_WEIGHT_TYPE: '" + value + "' is not supported (only EXPLICIT)", at(line.number)};
      weight_type = value;
    } else if (key == "EDGE_WEIGHT_FORMAT") {
      if (!knownFormat(value))
        return Error{"EDGE_WEIGHT_FORMAT: '" + value + "' is not an explicit format", at(line.number)};
      format = value;
    } else if (!isHeaderKeyword(key)) {
      return Error{"unknown keyword '" + std::string(key) + "'", at(line.number)};
    }
  }
  std::size_t last_line = 1;  // missing fields are reported at the end of the text
  for (const Line& l : lines)
    if (!trim(l.text).empty()) last_line = l.number;
  if (!dimension) return Error{"DIMENSION: missing", at(last_line)};
  if (!have_section) return Error{"EDGE_WEIGHT_SECTION: missing", at(last_line)};
  const std::size_t n = *dimension;
  const auto cells = cellOrder(format, n);
  if (values.size() < cells.size())
    return Error{"EDGE_WEIGHT_SECTION: " + format + " with DIMENSION " + std::to_string(n) + " (line " +
                     std::to_string(dimension_line) + ") needs " + std::to_string(cells.size()) + " numbers, found " +
                     std::to_string(values.size()),
                 at(value_lines.empty() ? section_line : value_lines.back())};
  if (values.size() > cells.size())
    return Error{"EDGE_WEIGHT_SECTION: " + format + " with DIMENSION " + std::to_string(n) + " (line " +
                     std::to_string(dimension_line) + ") needs " + std::to_string(cells.size()) + " numbers, found " +
                     std::to_string(values.size()) + "; the first extra one is here",
                 at(value_lines[cells.size()])};
  OMNITOPO_ENSURES("TSP-2", values.size() == cells.size());
  const bool symmetric = format != "FULL_MATRIX";
  std::vector<atsp::Cost> full(n * n, 0);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const auto [i, j] = cells[k];
    full[i * n + j] = values[k];
    if (symmetric) full[j * n + i] = values[k];
  }
  auto matrix = atsp::CostMatrix::fromRowMajor(n, std::move(full));
  if (!matrix) return Error{"EDGE_WEIGHT_SECTION: " + matrix.error().describe(), at(section_line)};
  Instance inst{name, type, comment, n, format, std::move(matrix).value()};
  OMNITOPO_ENSURES("TSP-1", inst.matrix.size() == inst.dimension);
  return inst;
}

Result<Instance> load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{"cannot open file", path};
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) return Error{"read error", path};
  return parse(buf.str(), path);
}

}  // namespace omnitopo::tsplib
