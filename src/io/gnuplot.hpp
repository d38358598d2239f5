#pragma once
#include <filesystem>
#include <string>

namespace hlpm {

// The first lines of a script that hlpm writes as script (e.g. "study.gp") beside its plots:
// who wrote it, how to redraw, and the one terminal every hlpm plot is drawn with.
std::string gnuplot_preamble(const std::string& script);

// s as a gnuplot string literal: single-quoted, a quote doubled.
std::string gnuplot_quoted(const std::string& s);

// Runs gnuplot on script inside dir (a file name relative to it); its messages go to
// dir/plots/gnuplot.log, which dir/plots must be there for. Returns "" when it succeeded, else
// why not (gnuplot missing names its Debian package).
std::string run_gnuplot(const std::filesystem::path& dir, const std::string& script);

}  // namespace hlpm
