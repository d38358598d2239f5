#pragma once
// The reporting of a parameter study, for `hlpm sweep` and `hlpm study` alike: a table of text
// cells written as CSV and as markdown, gnuplot's data files and the plot commands of its
// script, and the drawing of the plots with the check that each PNG was written.
#include <filesystem>
#include <string>
#include <vector>

namespace hlpm::report {

// A table: its header and rows of cells, already formatted (numbers by format_number, so the CSV
// reads back as the same doubles).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // The header line, then a line a row: the cells joined by commas (cells hold no comma).
  std::string csv() const;
  // "| a | b |", the rule "|---|---|" as wide as the widest line, then a line a row.
  std::string markdown() const;
};

// A gnuplot data file: a comment line, then blocks (gnuplot's `index`) of lines, two blank
// lines between blocks.
struct DataFile {
  std::string comment;  // without the '#'
  std::vector<std::vector<std::string>> blocks;
  std::string text() const;
};

// "plot A, \\\n     B, ...": one plot command over the series given.
std::string plot_command(const std::vector<std::string>& series);

// One series of a plot: a data file's columns drawn in a style ("with points pt 7 ...").
std::string series(const std::string& dat, const std::string& style);

// Runs gnuplot on dir/script and checks that each of pngs (relative to dir) was written. Returns
// "" when all are there, else why not: gnuplot's failure followed by after_failure (what is
// written without it), or the PNG it did not write.
std::string draw(const std::filesystem::path& dir, const std::string& script, const std::vector<std::string>& pngs,
                 const std::string& after_failure);

}  // namespace hlpm::report
