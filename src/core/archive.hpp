#pragma once
#include <algorithm>
#include <array>
#include <concepts>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

namespace hlpm {

// A run's whole state as named flat arrays, so that a run can be stopped and continued with
// bitwise the same result. Each part of the run (simulation, effects, tracker, run loop,
// recorders) lists its fields once, in a transfer() that both saves and restores them
// (Transfer below); src/io stores the archive in a file. The core never sees the file.
class Archive {
 public:
  using Array = std::variant<std::vector<double>, std::vector<std::int64_t>, std::vector<std::int32_t>,
                             std::vector<std::uint32_t>, std::vector<std::uint8_t>>;

  // Thrown when a name is missing or holds another type or size than the reader expects:
  // the archive was written by another scene or another version. The message names the field.
  class Mismatch : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
  };

  template <class T>
  void put(const std::string& name, const std::vector<T>& values) {
    arrays_[name] = values;
  }
  void put_int(const std::string& name, std::int64_t v) { arrays_[name] = std::vector<std::int64_t>{v}; }

  // The values under name; throws Mismatch when they are missing or of another type.
  template <class T>
  const std::vector<T>& get(const std::string& name) const {
    return typed<T>(name);
  }
  double get_double(const std::string& name) const { return scalar<double>(name); }
  std::int64_t get_int(const std::string& name) const { return scalar<std::int64_t>(name); }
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

// How a restored vector's length is checked: one the object was built with (a per-particle or
// per-slot array: another length means another body), or any (a list that grows in a run).
enum class Length { AsBuilt, Any };

class Transfer;

// A struct whose fields a Transfer can carry: it lists them in transfer(Transfer&).
template <class T>
concept Transferable = requires(T& object, Transfer& t) { object.transfer(t); };

// One list of a struct's named fields that both saves and restores it, as cereal's
// ar(CEREAL_NVP(x)) does, so that a field added to a struct cannot be saved and forgotten on
// restore, or the other way round:
//   void transfer(Transfer& t) { t("x", x_); t("times", times_, Length::Any); t("energy", energy_); }
// Saving writes each field under prefix + name; restoring reads it back in place and throws
// Archive::Mismatch naming a field that is missing, of another type or of another length. A
// field of a Transferable type is its own fields under name + "/". Scalars are one-value
// arrays: doubles as doubles, integers and bools as int64; an optional is a flag name + ".set"
// and its value (0 when unset, so equal states give equal archives).
class Transfer {
 public:
  static Transfer save_to(Archive& a, std::string prefix = {}) { return Transfer(&a, &a, std::move(prefix)); }
  static Transfer restore_from(const Archive& a, std::string prefix = {}) {
    return Transfer(nullptr, &a, std::move(prefix));
  }
  bool restoring() const { return out_ == nullptr; }
  // The same direction and archive, under prefix + name + "/".
  Transfer nested(const std::string& name) const { return Transfer(out_, in_, prefix_ + name + "/"); }

  template <class T>
    requires std::is_arithmetic_v<T>
  void operator()(const std::string& name, T& value) {
    using Stored = std::conditional_t<std::is_floating_point_v<T>, double, std::int64_t>;
    if (!restoring()) return out_->put(prefix_ + name, std::vector<Stored>{static_cast<Stored>(value)});
    const std::vector<Stored>& v = read<Stored>(name, 1);
    value = static_cast<T>(v.front());
  }
  template <class T>
  void operator()(const std::string& name, std::vector<T>& values, Length length = Length::AsBuilt) {
    // A count per item (std::size_t) is kept as int64, the archive's integer.
    using Stored = std::conditional_t<std::is_same_v<T, std::size_t>, std::int64_t, T>;
    if (!restoring()) {
      if constexpr (std::is_same_v<Stored, T>) out_->put(prefix_ + name, values);
      else out_->put(prefix_ + name, std::vector<Stored>(values.begin(), values.end()));
      return;
    }
    const std::vector<Stored>& v = read<Stored>(name, length == Length::AsBuilt ? values.size() : kAnyLength);
    values.assign(v.begin(), v.end());
  }
  template <class T, std::size_t N>
  void operator()(const std::string& name, std::array<T, N>& values) {
    if (!restoring()) return out_->put(prefix_ + name, std::vector<T>(values.begin(), values.end()));
    const std::vector<T>& v = read<T>(name, N);
    std::copy(v.begin(), v.end(), values.begin());
  }
  template <class T>
  void operator()(const std::string& name, std::optional<T>& value) {
    bool set = value.has_value();
    T v = value.value_or(T{});
    (*this)(name + ".set", set);
    (*this)(name, v);
    if (restoring()) value = set ? std::optional<T>(v) : std::nullopt;
  }
  void operator()(const std::string& name, std::string& text) {
    if (!restoring()) return out_->put(prefix_ + name, std::vector<std::uint8_t>(text.begin(), text.end()));
    const std::vector<std::uint8_t>& v = read<std::uint8_t>(name, kAnyLength);
    text.assign(v.begin(), v.end());
  }
  template <Transferable T>
  void operator()(const std::string& name, T& object) {
    Transfer inner = nested(name);
    object.transfer(inner);
  }
  // A sequence of fixed-size arrays (a deque of (time, value) pairs) as one flat array.
  template <class Sequence>
    requires requires { std::tuple_size<typename Sequence::value_type>::value; }
  void operator()(const std::string& name, Sequence& sequence) {
    using Item = typename Sequence::value_type;
    constexpr std::size_t n = std::tuple_size_v<Item>;
    using T = typename Item::value_type;
    if (!restoring()) {
      std::vector<T> flat;
      for (const Item& item : sequence) flat.insert(flat.end(), item.begin(), item.end());
      return out_->put(prefix_ + name, flat);
    }
    const std::vector<T>& flat = read_tuples<T>(name, n);
    sequence.clear();
    for (std::size_t i = 0; i < flat.size(); i += n) {
      Item item{};
      std::copy(flat.begin() + static_cast<std::ptrdiff_t>(i), flat.begin() + static_cast<std::ptrdiff_t>(i + n),
                item.begin());
      sequence.push_back(item);
    }
  }
  // A vector of records, each the given members in turn, as one flat array.
  template <class Record, class T, class... Members>
  void records(const std::string& name, std::vector<Record>& list, T Record::*first, Members... rest) {
    constexpr std::size_t n = 1 + sizeof...(Members);
    if (!restoring()) {
      std::vector<T> flat;
      flat.reserve(n * list.size());
      for (const Record& r : list) {
        flat.push_back(r.*first);
        (flat.push_back(r.*rest), ...);
      }
      return out_->put(prefix_ + name, flat);
    }
    const std::vector<T>& flat = read_tuples<T>(name, n);
    list.resize(flat.size() / n);
    for (std::size_t i = 0, c = 0; i < list.size(); ++i) {
      list[i].*first = flat[c++];
      ((list[i].*rest = flat[c++]), ...);
    }
  }

 private:
  static constexpr std::size_t kAnyLength = static_cast<std::size_t>(-1);
  Transfer(Archive* out, const Archive* in, std::string prefix) : out_(out), in_(in), prefix_(std::move(prefix)) {}
  template <class T>
  const std::vector<T>& read(const std::string& name, std::size_t expected) const {
    const std::string key = prefix_ + name;
    const std::vector<T>& v = in_->get<T>(key);
    if (expected != kAnyLength && v.size() != expected)
      throw Archive::Mismatch("checkpoint: '" + key + "' holds " + std::to_string(v.size()) + " values, expected " +
                              std::to_string(expected));
    return v;
  }
  template <class T>
  const std::vector<T>& read_tuples(const std::string& name, std::size_t n) const {
    const std::vector<T>& v = read<T>(name, kAnyLength);
    if (v.size() % n != 0)
      throw Archive::Mismatch("checkpoint: '" + prefix_ + name + "' holds " + std::to_string(v.size()) +
                              " values, not a list of " + std::to_string(n) + "-tuples");
    return v;
  }

  Archive* out_;
  const Archive* in_;
  std::string prefix_;
};

// Saves an object through its transfer(), the same list that restores it. A save only reads
// the fields, so an object its owner holds const may be saved.
template <Transferable T>
void save_fields(const T& object, Archive& a, const std::string& prefix = {}) {
  Transfer t = Transfer::save_to(a, prefix);
  const_cast<T&>(object).transfer(t);
}
template <Transferable T>
void restore_fields(T& object, const Archive& a, const std::string& prefix = {}) {
  Transfer t = Transfer::restore_from(a, prefix);
  object.transfer(t);
}

}  // namespace hlpm
