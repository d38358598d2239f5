#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace hlpm {

// A run's whole state as named flat arrays, so that a run can be stopped and continued with
// bitwise the same result. Each part of the run (simulation, effects, tracker, run loop,
// recorders) writes and reads its own names; src/io stores the archive in a file. The core
// never sees the file.
class Archive {
 public:
  using Array = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::int32_t>,
                             std::vector<std::uint32_t>, std::vector<std::uint8_t>>;

  // Thrown when a name is missing or holds another type or size than the reader expects:
  // the archive was written by another scene or another version.
  class Mismatch : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };

  template <class T>
  void put(const std::string& name, const std::vector<T>& values) {
    arrays_[name] = values;
  }
  void put(const std::string& name, double v) { arrays_[name] = std::vector<double>{v}; }
  void put_int(const std::string& name, std::int64_t v) { arrays_[name] = std::vector<std::int64_t>{v}; }
  void put(const std::string& name, const std::string& text) {
    arrays_[name] = std::vector<std::uint8_t>(text.begin(), text.end());
  }

  // Reads into out, which must already have the size the archive holds unless resize is set.
  template <class T>
  void get(const std::string& name, std::vector<T>& out, bool resize = false) const {
    const auto& v = typed<T>(name);
    if (!resize && v.size() != out.size())
      throw Mismatch("checkpoint: '" + name + "' holds " + std::to_string(v.size()) + " values, expected " +
                     std::to_string(out.size()));
    out = v;
  }
  double get_double(const std::string& name) const { return scalar<double>(name); }
  std::int64_t get_int(const std::string& name) const { return scalar<std::int64_t>(name); }
  std::string get_string(const std::string& name) const {
    const auto& v = typed<std::uint8_t>(name);
    return std::string(v.begin(), v.end());
  }
  bool has(const std::string& name) const { return arrays_.count(name) > 0; }

  const std::map<std::string, Array>& arrays() const { return arrays_; }
  void set(const std::string& name, Array a) { arrays_[name] = std::move(a); }

 private:
  template <class T>
  const std::vector<T>& typed(const std::string& name) const {
    const auto it = arrays_.find(name);
    if (it == arrays_.end()) throw Mismatch("checkpoint: '" + name + "' is missing");
    const auto* v = std::get_if<std::vector<T>>(&it->second);
    if (!v) throw Mismatch("checkpoint: '" + name + "' has another type");
    return *v;
  }
  template <class T>
  T scalar(const std::string& name) const {
    const auto& v = typed<T>(name);
    if (v.size() != 1) throw Mismatch("checkpoint: '" + name + "' is not a single value");
    return v.front();
  }

  std::map<std::string, Array> arrays_;
};

// An optional value as two entries: a flag and the value (NaN-free, so equal states compare equal).
inline void put_optional(Archive& a, const std::string& name, const std::optional<double>& v) {
  a.put_int(name + ".set", v ? 1 : 0);
  a.put(name, v ? *v : 0.0);
}
inline std::optional<double> get_optional(const Archive& a, const std::string& name) {
  if (a.get_int(name + ".set") == 0) return std::nullopt;
  return a.get_double(name);
}

}  // namespace hlpm
