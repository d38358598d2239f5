#pragma once
#include <array>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "scene/scene.hpp"

namespace hlpm {

// An interval of allowed values, with the text an error shows, e.g. "(0, 1]".
struct Range {
  double low;
  double high;
  bool low_open;
  bool high_open;
  bool contains(double v) const;
  std::string text() const;
};
Range open_closed(double low, double high);
Range closed(double low, double high);
Range open(double low, double high);
Range positive();  // (0, 1e30]

// Reads one TOML table for a scene: each getter checks presence, type and range, and throws
// SceneError naming the file, line, key, value and what is allowed. finish() rejects any key
// that no getter asked for, naming the nearest valid key.
class TableReader {
 public:
  TableReader(const toml::table& table, std::string path, std::string file);

  double number(std::string_view key, double fallback, const Range& range);
  double required_number(std::string_view key, const Range& range);
  std::optional<double> optional_number(std::string_view key, const Range& range);
  std::array<double, 2> pair(std::string_view key, std::array<double, 2> fallback, const Range& range);
  std::array<double, 2> required_pair(std::string_view key, const Range& range);
  std::optional<std::array<double, 2>> optional_pair(std::string_view key, const Range& range);
  std::string string(std::string_view key, std::string fallback, const std::vector<std::string>& allowed = {});
  std::string required_string(std::string_view key, const std::vector<std::string>& allowed = {});
  bool boolean(std::string_view key, bool fallback);
  // An option: one of the names' strings, returned as its value.
  template <class E, std::size_t N>
  E choice(std::string_view key, E fallback, const OptionName<E> (&names)[N]) {
    return value_of(string(key, option_name(names, fallback), names_of(names)), names);
  }
  template <class E, std::size_t N>
  E required_choice(std::string_view key, const OptionName<E> (&names)[N]) {
    return value_of(required_string(key, names_of(names)), names);
  }
  bool has(std::string_view key) const { return table_.contains(key); }
  // A sub-table; absent gives an empty one.
  TableReader table(std::string_view key);
  std::vector<TableReader> tables(std::string_view key);  // an array of tables ([[key]])

  void finish();
  [[noreturn]] void fail(std::string_view key, const std::string& value, const std::string& allowed) const;
  long line_of(std::string_view key) const;
  long line() const { return line_; }
  const std::string& file() const { return file_; }
  std::string key_path(std::string_view key) const;

 private:
  template <class E, std::size_t N>
  static std::vector<std::string> names_of(const OptionName<E> (&names)[N]) {
    std::vector<std::string> out;
    for (const auto& n : names) out.emplace_back(n.name);
    return out;
  }
  // The string was checked against the names.
  template <class E, std::size_t N>
  static E value_of(const std::string& text, const OptionName<E> (&names)[N]) {
    for (const auto& n : names)
      if (text == n.name) return n.value;
    return names[0].value;
  }
  const toml::node* find(std::string_view key);
  double as_number(std::string_view key, const toml::node& node, const Range& range) const;

  const toml::table& table_;
  std::string path_;
  std::string file_;
  long line_;
  std::set<std::string, std::less<>> known_;
};

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace hlpm
