#pragma once
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace hlpm::h5 {

// An HDF5 call that failed; the message names the file and what was being done.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Owns one HDF5 identifier and closes it with the call that fits its kind.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }  // NOLINT: passed straight to the C API
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
};

// The HDF5 type of each element type the project stores.
template <class T>
hid_t native_type();
template <> inline hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> inline hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> inline hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> inline hid_t native_type<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <> inline hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }

// A file opened for the duration of an object; errors name it.
class File {
 public:
  // CreateForAppends: chunk index nodes of 256 entries rather than 64, so that a series of a
  // few hundred records never splits a node. A split moves entries of earlier records, and a
  // flush cut short during one could lose them. (The HDF5 1.10 format, whose extensible-array
  // index never moves entries, marks the file as open for writing, and after a kill no reader
  // opens it without h5clear.)
  enum class Mode { Create, CreateForAppends, ReadWrite, ReadOnly };
  File(const std::filesystem::path& path, Mode mode);
  ~File();
  File(const File&) = delete;
  File& operator=(const File&) = delete;

  hid_t id() const { return file_; }
  const std::filesystem::path& path() const { return path_; }
  // Writes everything HDF5 holds in memory for this file to it.
  void flush();
  // Renames the open file (a file built under a temporary name goes into place).
  void move_to(const std::filesystem::path& to);
  void close();

  // Checks a status or identifier from the C API; throws Error naming the file and what.
  hid_t check(hid_t id, const std::string& what) const;
  void check_status(herr_t status, const std::string& what) const;

  // A group, and the groups above it, created when missing.
  Handle group(const std::string& name);
  bool exists(const std::string& name) const;

  // A whole 1-D or N-D dataset, written once (shape: its dimensions; empty: 1-D of the size).
  template <class T>
  void write(const std::string& name, const std::vector<T>& values, std::vector<hsize_t> shape = {},
             bool compress = false);
  template <class T>
  std::vector<T> read(const std::string& name) const;
  // Rewrites an existing dataset's values in place (same size).
  template <class T>
  void overwrite(const std::string& name, const std::vector<T>& values);

  // An extensible dataset whose first dimension grows by one record per append; row is the
  // shape of one record (empty: scalars). A compressed series holds records_per_chunk records
  // a chunk (0: one); its appends must fill whole chunks (see append).
  template <class T>
  void create_series(const std::string& name, std::vector<hsize_t> row, bool compress,
                     hsize_t records_per_chunk = 0);
  template <class T>
  void append(const std::string& name, const std::vector<T>& record);
  // A dataset that holds no data of its own: its elements are the hyperslab (start, count) of
  // source, in this file, seen with the given shape (an HDF5 virtual dataset). A readable name
  // for one record of a series, for readers that take a dataset but no hyperslab.
  void view(const std::string& name, const std::string& source, const std::vector<hsize_t>& start,
            const std::vector<hsize_t>& count, const std::vector<hsize_t>& shape);
  std::vector<hsize_t> shape(const std::string& name) const;
  // Records [first, first + count) of an extensible or fixed dataset.
  template <class T>
  std::vector<T> read_records(const std::string& name, hsize_t first, hsize_t count) const;

  void attribute(const std::string& object, const std::string& name, const std::string& value);
  void attribute(const std::string& object, const std::string& name, const std::vector<std::string>& values);
  void attribute(const std::string& object, const std::string& name, std::int64_t value);
  void attribute(const std::string& object, const std::string& name, const std::vector<std::int32_t>& values);
  void attribute(const std::string& object, const std::string& name, double value);
  // An object reference to target (H5MD's connectivity names its particles group so).
  void reference_attribute(const std::string& object, const std::string& name, const std::string& target);
  std::string string_attribute(const std::string& object, const std::string& name) const;
  std::int64_t int_attribute(const std::string& object, const std::string& name) const;
  double double_attribute(const std::string& object, const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;

  // Every dataset below the root, by its full name without the leading '/'.
  std::vector<std::string> datasets() const;

 private:
  std::filesystem::path path_;
  hid_t file_ = H5I_INVALID_HID;
};

// Silences HDF5's own printing of error stacks: every failure becomes an Error instead.
void quiet_errors();

}  // namespace hlpm::h5
