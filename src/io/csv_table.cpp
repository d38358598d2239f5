#include "io/csv_table.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hlpm {

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool read_line(std::istream& in, std::string& line) {
  if (!std::getline(in, line)) return false;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

std::size_t CsvTable::require_column(const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw CsvError(path + ": no column " + name);
  return static_cast<std::size_t>(c);
}

CsvTable read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw CsvError(path.string() + ": cannot be read");
  CsvTable csv;
  csv.path = path.string();
  std::string line;
  if (!read_line(in, line)) throw CsvError(path.string() + ": empty");
  csv.header = split(line);
  int n = 1;
  while (read_line(in, line)) {
    ++n;
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != csv.header.size())
      throw CsvError(path.string() + ":" + std::to_string(n) + ": " + std::to_string(cells.size()) +
                     " cells, the header has " + std::to_string(csv.header.size()));
    std::vector<std::optional<double>> row;
    for (const auto& c : cells) {
      if (c.empty()) {
        row.emplace_back();
        continue;
      }
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (end == c.c_str() || *end != '\0')
        throw CsvError(path.string() + ":" + std::to_string(n) + ": not a number: " + c);
      row.emplace_back(v);
    }
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace hlpm
