// Replays a fuzz corpus through the fuzz target without libFuzzer, so that CTest runs every
// input the fuzzer ever found (tests/fuzz/corpus/) with the normal compiler, each against the
// outcome tests/fuzz/expected.txt records for it: accepted, or refused with a message that
// names the line and the key. A crash, another exception, an outcome other than the recorded
// one, a corpus file without a record or a record without its file fails the replay.
//
//   fuzz_replay --expected FILE DIR   checks every file of DIR against FILE
//   fuzz_replay --print DIR_OR_FILE... prints each input's outcome as a line of FILE
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_scene.hpp"

namespace fs = std::filesystem;

namespace {

// One line of expected.txt: "NAME accepted" or "NAME refused LINE KEY".
struct Expected {
  bool accepted = true;
  long line = 0;
  std::string key;
  int source_line = 0;  // in expected.txt
};

std::optional<std::string> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The outcome as a line of expected.txt (without the name): "accepted", "refused LINE KEY", or
// the message itself when it does not read "fuzz.toml:LINE: KEY: ...".
std::string outcome_line(const std::optional<std::string>& refusal) {
  if (!refusal) return "accepted";
  const std::string prefix = std::string(hlpm::fuzz::kSceneName) + ":";
  const std::string& m = *refusal;
  const auto line_end = m.find(": ", prefix.size());
  const auto key_end = line_end == std::string::npos ? line_end : m.find(": ", line_end + 2);
  if (m.rfind(prefix, 0) != 0 || key_end == std::string::npos) return "unparsed message: " + m;
  return "refused " + m.substr(prefix.size(), line_end - prefix.size()) + " " + m.substr(line_end + 2, key_end - line_end - 2);
}

bool read_expected(const fs::path& file, std::map<std::string, Expected>& out) {
  const auto text = read_bytes(file);
  if (!text) {
    std::fprintf(stderr, "fuzz_replay: %s: cannot read\n", file.c_str());
    return false;
  }
  std::istringstream in(*text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name, verdict, rest;
    Expected e;
    e.source_line = n;
    words >> name >> verdict;
    bool ok = !name.empty() && (verdict == "accepted" || verdict == "refused");
    if (ok && verdict == "refused") {
      // The key is the rest of the line: a quoted TOML key may hold spaces.
      e.accepted = false;
      ok = static_cast<bool>(words >> e.line) && std::getline(words >> std::ws, e.key) && !e.key.empty();
    } else if (ok) {
      ok = !(words >> rest);
    }
    if (!ok || out.count(name)) {
      std::fprintf(stderr, "%s:%d: expected \"NAME accepted\" or \"NAME refused LINE KEY\", once per name: %s\n",
                   file.c_str(), n, line.c_str());
      return false;
    }
    out[name] = e;
  }
  return true;
}

std::vector<fs::path> inputs_of(const std::vector<std::string>& args) {
  std::vector<fs::path> inputs;
  for (const std::string& a : args) {
    if (fs::is_directory(a)) {
      for (const auto& e : fs::directory_iterator(a))
        if (e.is_regular_file()) inputs.push_back(e.path());
    } else {
      inputs.emplace_back(a);
    }
  }
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

// The outcome of one input, or nullopt (reported) when it cannot be read or escapes the loader.
std::optional<std::string> replay(const fs::path& p) {
  const auto bytes = read_bytes(p);
  if (!bytes) {
    std::fprintf(stderr, "fuzz_replay: %s: cannot read\n", p.c_str());
    return std::nullopt;
  }
  try {
    return outcome_line(hlpm::fuzz::scene_refusal(*bytes));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_replay: %s: escaped the loader: %s\n", p.c_str(), e.what());
    return std::nullopt;
  }
}

int print(const std::vector<fs::path>& inputs) {
  for (const fs::path& p : inputs) {
    const auto outcome = replay(p);
    if (!outcome) return 1;
    std::printf("%s %s\n", p.filename().c_str(), outcome->c_str());
  }
  return 0;
}

int check(const fs::path& expected_file, const std::vector<fs::path>& inputs) {
  std::map<std::string, Expected> expected;
  if (!read_expected(expected_file, expected)) return 2;
  int failures = 0;
  for (const fs::path& p : inputs) {
    const std::string name = p.filename().string();
    const auto it = expected.find(name);
    if (it == expected.end()) {
      std::fprintf(stderr, "fuzz_replay: %s: no outcome recorded in %s\n", p.c_str(), expected_file.c_str());
      ++failures;
      continue;
    }
    const Expected e = it->second;
    expected.erase(it);
    const auto outcome = replay(p);
    if (!outcome) {
      ++failures;
      continue;
    }
    const std::string want = e.accepted ? "accepted" : "refused " + std::to_string(e.line) + " " + e.key;
    std::printf("%s: %s\n", name.c_str(), outcome->c_str());
    if (*outcome != want) {
      std::fprintf(stderr, "fuzz_replay: %s: %s, but %s:%d records %s\n", p.c_str(), outcome->c_str(),
                   expected_file.c_str(), e.source_line, want.c_str());
      ++failures;
    }
  }
  for (const auto& [name, e] : expected) {
    std::fprintf(stderr, "fuzz_replay: %s:%d: %s is not in the corpus\n", expected_file.c_str(), e.source_line,
                 name.c_str());
    ++failures;
  }
  std::printf("%zu inputs replayed, %d failures\n", inputs.size(), failures);
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  const char* usage = "usage: fuzz_replay --expected FILE DIR | fuzz_replay --print DIR_OR_FILE...\n";
  if (args.size() == 3 && args[0] == "--expected") {
    const auto inputs = inputs_of({args[2]});
    if (inputs.empty()) {
      std::fprintf(stderr, "fuzz_replay: %s: no inputs\n", args[2].c_str());
      return 2;
    }
    return check(args[1], inputs);
  }
  if (args.size() >= 2 && args[0] == "--print") return print(inputs_of({args.begin() + 1, args.end()}));
  std::fputs(usage, stderr);
  return 2;
}
