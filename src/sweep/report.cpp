#include "sweep/report.hpp"

#include <algorithm>

#include "io/gnuplot.hpp"

namespace hlpm::report {

namespace fs = std::filesystem;

namespace {

std::string joined(const std::vector<std::string>& cells, const std::string& sep) {
  std::string s;
  for (std::size_t k = 0; k < cells.size(); ++k) s.append(k ? sep : "").append(cells[k]);
  return s;
}

std::string markdown_line(const std::vector<std::string>& cells) { return "| " + joined(cells, " | ") + " |\n"; }

}  // namespace

std::string Table::csv() const {
  std::string s = joined(header, ",") + "\n";
  for (const auto& row : rows) s.append(joined(row, ",")).append("\n");
  return s;
}

std::string Table::markdown() const {
  std::size_t width = header.size();
  for (const auto& row : rows) width = std::max(width, row.size());
  std::string s = markdown_line(header);
  for (std::size_t k = 0; k < width; ++k) s.append("|---");
  s.append("|\n");
  for (const auto& row : rows) s.append(markdown_line(row));
  return s;
}

std::string DataFile::text() const {
  std::string s = "# " + comment + "\n";
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    if (b) s.append("\n\n");
    for (const std::string& line : blocks[b]) s.append(line).append("\n");
  }
  return s;
}

std::string plot_command(const std::vector<std::string>& parts) { return "plot " + joined(parts, ", \\\n     "); }

std::string series(const std::string& dat, const std::string& style) { return gnuplot_quoted(dat) + " " + style; }

std::string draw(const fs::path& dir, const std::string& script, const std::vector<std::string>& pngs,
                 const std::string& after_failure) {
  const std::string err = run_gnuplot(dir, script);
  if (!err.empty()) return err + after_failure;
  for (const std::string& png : pngs)
    if (!fs::exists(dir / png)) return "gnuplot did not write " + png;
  return "";
}

}  // namespace hlpm::report
