#pragma once
// The CI references and hlpm compare through the binary, for the compare tests.
#include <filesystem>
#include <string>

#include "support.hpp"

namespace hlpm::test {

inline std::filesystem::path reference(const std::string& variant) {
  return std::filesystem::path(source_dir()) / "tests/reference" / variant;
}

// hlpm compare RUN REF with its report in out/report and its output in out/stdout, out/stderr:
// 0 within tolerance, 1 out of it, 2 bad input.
inline int compare(const std::filesystem::path& run, const std::filesystem::path& ref,
                   const std::filesystem::path& out, const std::string& extra = "") {
  return run_shell(hlpm_binary() + " compare " + run.string() + " " + ref.string() + " --report " +
                   (out / "report").string() + " " + extra + " >" + (out / "stdout").string() + " 2>" +
                   (out / "stderr").string());
}

}  // namespace hlpm::test
