#include "scene/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scene/scene_error.hpp"

namespace hlpm {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = low_open ? v > low : v >= low;
  const bool below = high_open ? v < high : v <= high;
  return above && below;
}

std::string Range::text() const {
  std::ostringstream s;
  s << "allowed range " << (low_open ? "(" : "[") << low << ", " << high << (high_open ? ")" : "]");
  return s.str();
}

Range open_closed(double low, double high) { return {low, high, true, false}; }
Range closed(double low, double high) { return {low, high, false, false}; }
Range open(double low, double high) { return {low, high, true, true}; }
Range positive() { return {0.0, 1e30, true, false}; }

namespace {

std::string render(const toml::node& node) {
  std::ostringstream s;
  if (auto v = node.as_string()) s << '"' << v->get() << '"';
  else if (auto i = node.as_integer()) s << i->get();
  else if (auto f = node.as_floating_point()) s << f->get();
  else if (auto b = node.as_boolean()) s << (b->get() ? "true" : "false");
  else if (node.is_table()) s << "(a table)";
  else if (node.is_array()) s << "(an array)";
  else s << "(a date or time)";
  return s.str();
}

std::string list(const std::vector<std::string>& allowed) {
  std::string s = "one of";
  for (std::size_t i = 0; i < allowed.size(); ++i) s += (i ? ", \"" : " \"") + allowed[i] + "\"";
  return s;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

TableReader::TableReader(const toml::table& table, std::string path, std::string file)
    : table_(table), path_(std::move(path)), file_(std::move(file)), line_(static_cast<long>(table.source().begin.line)) {
  if (line_ <= 0) line_ = 1;
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

long TableReader::line_of(std::string_view key) const {
  if (const toml::node* n = table_.get(key)) {
    const long l = static_cast<long>(n->source().begin.line);
    if (l > 0) return l;
  }
  return line_;
}

void TableReader::fail(std::string_view key, const std::string& value, const std::string& allowed) const {
  throw SceneError(file_, line_of(key), key_path(key), value, allowed);
}

const toml::node* TableReader::find(std::string_view key) {
  known_.emplace(key);
  return table_.get(key);
}

double TableReader::as_number(std::string_view key, const toml::node& node, const Range& range) const {
  double v = 0;
  if (auto i = node.as_integer()) v = static_cast<double>(i->get());
  else if (auto f = node.as_floating_point()) v = f->get();
  else fail(key, render(node), "a number, " + range.text());
  if (!range.contains(v)) fail(key, render(node), range.text());
  return v;
}

double TableReader::number(std::string_view key, double fallback, const Range& range) {
  const toml::node* n = find(key);
  return n ? as_number(key, *n, range) : fallback;
}

std::optional<double> TableReader::optional_number(std::string_view key, const Range& range) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  return as_number(key, *n, range);
}

double TableReader::required_number(std::string_view key, const Range& range) {
  const toml::node* n = find(key);
  if (!n) fail(key, "(missing)", "required, a number, " + range.text());
  return as_number(key, *n, range);
}

std::optional<std::array<double, 2>> TableReader::optional_pair(std::string_view key, const Range& range) {
  const toml::node* n = find(key);
  if (!n) return std::nullopt;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 2) fail(key, render(*n), "an array of two numbers, each in " + range.text());
  return std::array<double, 2>{as_number(key, *a->get(0), range), as_number(key, *a->get(1), range)};
}

std::array<double, 2> TableReader::pair(std::string_view key, std::array<double, 2> fallback, const Range& range) {
  return optional_pair(key, range).value_or(fallback);
}

std::array<double, 2> TableReader::required_pair(std::string_view key, const Range& range) {
  auto p = optional_pair(key, range);
  if (!p) fail(key, "(missing)", "required, an array of two numbers, each in " + range.text());
  return *p;
}

std::string TableReader::string(std::string_view key, std::string fallback, const std::vector<std::string>& allowed) {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const auto* s = n->as_string();
  if (!s) fail(key, render(*n), allowed.empty() ? "a string" : "a string, " + list(allowed));
  std::string v = s->get();
  if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), v) == allowed.end())
    fail(key, render(*n), list(allowed));
  return v;
}

std::string TableReader::required_string(std::string_view key, const std::vector<std::string>& allowed) {
  if (!table_.contains(key)) {
    known_.emplace(key);
    fail(key, "(missing)", allowed.empty() ? "required, a string" : "required, " + list(allowed));
  }
  return string(key, "", allowed);
}

bool TableReader::boolean(std::string_view key, bool fallback) {
  const toml::node* n = find(key);
  if (!n) return fallback;
  const auto* b = n->as_boolean();
  if (!b) fail(key, render(*n), "true or false");
  return b->get();
}

TableReader TableReader::table(std::string_view key) {
  static const toml::table empty;
  const toml::node* n = find(key);
  if (!n) return TableReader(empty, key_path(key), file_);
  const toml::table* t = n->as_table();
  if (!t) fail(key, render(*n), "a table ([" + key_path(key) + "])");
  return TableReader(*t, key_path(key), file_);
}

std::vector<TableReader> TableReader::tables(std::string_view key) {
  std::vector<TableReader> out;
  const toml::node* n = find(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) fail(key, render(*n), "an array of tables ([[" + key_path(key) + "]])");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table* t = a->get(i)->as_table();
    if (!t) fail(key, render(*a->get(i)), "an array of tables ([[" + key_path(key) + "]])");
    out.emplace_back(*t, key_path(key) + "[" + std::to_string(i) + "]", file_);
  }
  return out;
}

void TableReader::finish() {
  for (const auto& [k, node] : table_) {
    const std::string_view key = k.str();
    if (known_.count(key)) continue;
    std::string nearest;
    std::size_t best = ~std::size_t{0};
    for (const std::string& candidate : known_) {
      const std::size_t d = edit_distance(key, candidate);
      if (d < best) {
        best = d;
        nearest = candidate;
      }
    }
    const long l = static_cast<long>(k.source().begin.line) > 0 ? static_cast<long>(k.source().begin.line) : line_;
    std::string allowed = "unknown key";
    if (!nearest.empty()) allowed += " (did you mean \"" + nearest + "\"?)";
    throw SceneError(file_, l, key_path(key), render(node), allowed);
  }
}

}  // namespace hlpm
