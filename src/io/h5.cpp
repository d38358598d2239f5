#include "io/h5.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <numeric>

namespace hlpm::h5 {

void Handle::reset() {
  if (id_ < 0) return;
  switch (H5Iget_type(id_)) {
    case H5I_FILE: H5Fclose(id_); break;
    case H5I_GROUP: H5Gclose(id_); break;
    case H5I_DATASET: H5Dclose(id_); break;
    case H5I_DATASPACE: H5Sclose(id_); break;
    case H5I_DATATYPE: H5Tclose(id_); break;
    case H5I_ATTR: H5Aclose(id_); break;
    case H5I_GENPROP_LST: H5Pclose(id_); break;
    default: break;
  }
  id_ = H5I_INVALID_HID;
}

void quiet_errors() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

namespace {
// Every file is closed by its owner. After a write failed (a full disk) HDF5 cannot close the
// file, and its exit handler, trying again, crashes inside the library: it is not installed.
// H5dont_atexit must come before any other HDF5 call.
void initialise_library() {
  static const bool done = [] {
    H5dont_atexit();
    quiet_errors();
    return true;
  }();
  (void)done;
}

// Objects created without their creation and modification times, which HDF5 otherwise writes
// into every object header: the same run gives the same bytes (docs/outputs.md).
Handle untimed_create_list(hid_t cls) {
  Handle list(H5Pcreate(cls));
  H5Pset_obj_track_times(list, 0);
  return list;
}
}  // namespace

File::File(const std::filesystem::path& path, Mode mode) : path_(path) {
  initialise_library();
  switch (mode) {
    case Mode::Create: file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT); break;
    case Mode::CreateForAppends: {
      Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
      H5Pset_istore_k(fcpl, 128);
      file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
      break;
    }
    case Mode::ReadWrite: file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT); break;
    case Mode::ReadOnly: file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); break;
  }
  if (file_ < 0)
    throw Error(path.string() + ": cannot " +
                (mode == Mode::Create || mode == Mode::CreateForAppends ? "create" : "open") + " as an HDF5 file");
}

File::~File() {
  if (file_ >= 0) H5Fclose(file_);
}

void File::flush() { check_status(H5Fflush(file_, H5F_SCOPE_GLOBAL), "flush"); }

void File::move_to(const std::filesystem::path& to) {
  std::error_code ec;
  std::filesystem::rename(path_, to, ec);
  if (ec) throw Error(path_.string() + ": cannot rename to " + to.string() + ": " + ec.message());
  path_ = to;
}

void File::close() {
  if (file_ < 0) return;
  const herr_t status = H5Fclose(file_);
  file_ = H5I_INVALID_HID;
  check_status(status, "close (the disk may be full)");
}

namespace {
// HDF5 reports a failed write as a failed call; the system's reason, when it is one a user
// can act on, is still in errno.
std::string reason() {
  const int e = errno;
  if (e == ENOSPC || e == EFBIG || e == EDQUOT || e == EIO || e == EROFS) return std::string(": ") + std::strerror(e);
  return {};
}
}  // namespace

hid_t File::check(hid_t id, const std::string& what) const {
  if (id < 0) throw Error(path_.string() + ": HDF5: " + what + " failed" + reason());
  return id;
}

void File::check_status(herr_t status, const std::string& what) const {
  if (status < 0) throw Error(path_.string() + ": HDF5: " + what + " failed" + reason());
}

bool File::exists(const std::string& name) const {
  // Each level must exist before the next is asked for.
  std::string path;
  std::size_t from = name.front() == '/' ? 1 : 0;
  while (from <= name.size()) {
    const std::size_t to = std::min(name.find('/', from), name.size());
    path += '/';
    path.append(name, from, to - from);
    if (H5Lexists(file_, path.c_str(), H5P_DEFAULT) <= 0) return false;
    from = to + 1;
  }
  return true;
}

Handle File::group(const std::string& name) {
  if (exists(name)) return Handle(check(H5Gopen2(file_, name.c_str(), H5P_DEFAULT), "open group " + name));
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl, 1);
  return Handle(check(H5Gcreate2(file_, name.c_str(), lcpl, untimed_create_list(H5P_GROUP_CREATE), H5P_DEFAULT),
                      "create group " + name));
}

namespace {

Handle link_create_list() {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE));
  H5Pset_create_intermediate_group(lcpl, 1);
  return lcpl;
}

// Shuffle and deflate: positions and velocities of neighbouring particles share their
// leading bytes, and masks and indices compress to almost nothing.
void compression(hid_t dcpl) {
  H5Pset_shuffle(dcpl);
  H5Pset_deflate(dcpl, 1);
}

}  // namespace

template <class T>
void File::write(const std::string& name, const std::vector<T>& values, std::vector<hsize_t> shape, bool compress) {
  if (shape.empty()) shape = {static_cast<hsize_t>(values.size())};
  Handle space(check(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), "dataspace " + name));
  Handle dcpl(untimed_create_list(H5P_DATASET_CREATE));
  if (compress && !values.empty()) {
    std::vector<hsize_t> chunk = shape;
    // Chunks of about a megabyte along the first dimension.
    const hsize_t row = std::accumulate(shape.begin() + 1, shape.end(), hsize_t{1}, std::multiplies<>()) * sizeof(T);
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(shape[0], (1u << 20) / std::max<hsize_t>(row, 1)));
    H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
    compression(dcpl);
  }
  Handle set(check(H5Dcreate2(file_, name.c_str(), native_type<T>(), space, link_create_list(), dcpl, H5P_DEFAULT),
                   "create " + name));
  if (!values.empty())
    check_status(H5Dwrite(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + name);
}

template <class T>
void File::overwrite(const std::string& name, const std::vector<T>& values) {
  Handle set(check(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), "open " + name));
  if (!values.empty())
    check_status(H5Dwrite(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + name);
}

std::vector<hsize_t> File::shape(const std::string& name) const {
  Handle set(check(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), "open " + name));
  Handle space(check(H5Dget_space(set), "dataspace of " + name));
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  return dims;
}

template <class T>
std::vector<T> File::read(const std::string& name) const {
  Handle set(check(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), "open " + name));
  Handle space(check(H5Dget_space(set), "dataspace of " + name));
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<T> out(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
  if (!out.empty())
    check_status(H5Dread(set, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read " + name);
  return out;
}

// A compressed chunk that is written again grows, so HDF5 moves it and frees its old place,
// which the next allocation may fill before the chunk index that still points there reaches
// the disk: a kill in between leaves earlier, complete records unreadable (seen: "inflate()
// failed" on a snapshot that complete_snapshots counted). So a compressed chunk is written once:
// a series of particle arrays holds one record a chunk, and appends to a compressed series fill
// whole chunks. Uncompressed chunks keep their size and are written in place.
template <class T>
void File::create_series(const std::string& name, std::vector<hsize_t> row, bool compress,
                         hsize_t records_per_chunk) {
  std::vector<hsize_t> dims{0}, max{H5S_UNLIMITED}, chunk{1};
  for (hsize_t r : row) {
    dims.push_back(r);
    max.push_back(r);
    chunk.push_back(std::max<hsize_t>(r, 1));
  }
  // Uncompressed: a chunk of about 64 KiB (one record of a particle array, many bond pairs);
  // 2 KiB of scalars.
  const hsize_t row_bytes = std::accumulate(row.begin(), row.end(), hsize_t{sizeof(T)}, std::multiplies<>());
  if (compress)
    chunk[0] = std::max<hsize_t>(records_per_chunk, 1);
  else
    chunk[0] = row.empty() ? 256 : std::max<hsize_t>(1, (hsize_t{1} << 16) / row_bytes);
  Handle space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), "dataspace " + name));
  Handle dcpl(untimed_create_list(H5P_DATASET_CREATE));
  H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  if (compress) compression(dcpl);
  Handle set(check(H5Dcreate2(file_, name.c_str(), native_type<T>(), space, link_create_list(), dcpl, H5P_DEFAULT),
                   "create " + name));
}

namespace {

hsize_t chunk_records_of(const File& f, hid_t dcpl, const std::string& name) {
  const int rank = H5Pget_chunk(dcpl, 0, nullptr);
  if (rank < 1) throw Error(f.path().string() + ": " + name + " is not chunked");
  std::vector<hsize_t> chunk(static_cast<std::size_t>(rank));
  H5Pget_chunk(dcpl, rank, chunk.data());
  return chunk[0];
}

}  // namespace

template <class T>
void File::append(const std::string& name, const std::vector<T>& record) {
  Handle set(check(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), "open " + name));
  std::vector<hsize_t> dims;
  {
    Handle space(check(H5Dget_space(set), "dataspace of " + name));
    dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  }
  const hsize_t per_record =
      std::accumulate(dims.begin() + 1, dims.end(), hsize_t{1}, std::multiplies<>());
  // A record may hold several rows (the intact bond pairs of a snapshot, one row per bond).
  const hsize_t records = static_cast<hsize_t>(record.size()) / per_record;
  if (records * per_record != record.size())
    throw Error(path_.string() + ": " + name + ": a record of " + std::to_string(record.size()) +
                " values is not a whole number of rows of " + std::to_string(per_record));
  {
    Handle dcpl(check(H5Dget_create_plist(set), "creation properties of " + name));
    if (H5Pget_nfilters(dcpl) > 0) {
      const hsize_t per_chunk = chunk_records_of(*this, dcpl, name);
      if (dims[0] % per_chunk != 0 || records % per_chunk != 0)
        throw Error(path_.string() + ": " + name + ": an append to a compressed series must fill whole chunks of " +
                    std::to_string(per_chunk) + " records");
    }
  }
  std::vector<hsize_t> grown = dims;
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = dims[0];
  count[0] = records;
  grown[0] += records;
  check_status(H5Dset_extent(set, grown.data()), "extend " + name);
  if (record.empty()) return;
  Handle file_space(check(H5Dget_space(set), "dataspace of " + name));
  check_status(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
               "select in " + name);
  Handle mem_space(check(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), "dataspace"));
  check_status(H5Dwrite(set, native_type<T>(), mem_space, file_space, H5P_DEFAULT, record.data()), "write " + name);
}

void File::view(const std::string& name, const std::string& source, const std::vector<hsize_t>& start,
                const std::vector<hsize_t>& count, const std::vector<hsize_t>& shape) {
  Handle src(check(H5Dopen2(file_, source.c_str(), H5P_DEFAULT), "open " + source));
  Handle type(check(H5Dget_type(src), "type of " + source));
  Handle vspace(check(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), "dataspace " + name));
  Handle dcpl(untimed_create_list(H5P_DATASET_CREATE));
  const hsize_t elements = std::accumulate(count.begin(), count.end(), hsize_t{1}, std::multiplies<>());
  if (elements > 0) {
    // The source's extent as it is now: the view names records that exist.
    std::vector<hsize_t> dims = this->shape(source);
    Handle src_space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), "dataspace"));
    check_status(H5Sselect_hyperslab(src_space, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr),
                 "select in " + source);
    check_status(H5Pset_virtual(dcpl, vspace, ".", source.c_str(), src_space), "map " + name + " to " + source);
  }
  Handle set(check(H5Dcreate2(file_, name.c_str(), type, vspace, link_create_list(), dcpl, H5P_DEFAULT),
                   "create " + name));
}

template <class T>
std::vector<T> File::read_records(const std::string& name, hsize_t first, hsize_t count) const {
  Handle set(check(H5Dopen2(file_, name.c_str(), H5P_DEFAULT), "open " + name));
  const std::vector<hsize_t> dims = shape(name);
  if (first + count > dims[0]) throw Error(path_.string() + ": " + name + ": records beyond its end");
  std::vector<hsize_t> start(dims.size(), 0), n = dims;
  start[0] = first;
  n[0] = count;
  Handle file_space(check(H5Dget_space(set), "dataspace of " + name));
  check_status(H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, n.data(), nullptr),
               "select in " + name);
  Handle mem_space(check(H5Screate_simple(static_cast<int>(n.size()), n.data(), nullptr), "dataspace"));
  const hsize_t total = std::accumulate(n.begin(), n.end(), hsize_t{1}, std::multiplies<>());
  std::vector<T> out(static_cast<std::size_t>(total));
  if (total > 0)
    check_status(H5Dread(set, native_type<T>(), mem_space, file_space, H5P_DEFAULT, out.data()), "read " + name);
  return out;
}

namespace {

Handle open_object(const File& f, const std::string& object) {
  return Handle(f.check(H5Oopen(f.id(), object.c_str(), H5P_DEFAULT), "open " + object));
}

// Replaces an attribute of the same name, so attributes can be updated (a snapshot count).
Handle fresh_attribute(const File& f, hid_t obj, const std::string& name, hid_t type, hid_t space) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  return Handle(f.check(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), "attribute " + name));
}

}  // namespace

void File::attribute(const std::string& object, const std::string& name, const std::string& value) {
  Handle obj = open_object(*this, object);
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr = fresh_attribute(*this, obj, name, type, space);
  check_status(H5Awrite(attr, type, value.c_str()), "write attribute " + name);
}

void File::attribute(const std::string& object, const std::string& name, const std::vector<std::string>& values) {
  Handle obj = open_object(*this, object);
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  std::string packed(width * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) packed.replace(i * width, values[i].size(), values[i]);
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type, width);
  H5Tset_strpad(type, H5T_STR_NULLPAD);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr));
  Handle attr = fresh_attribute(*this, obj, name, type, space);
  check_status(H5Awrite(attr, type, packed.data()), "write attribute " + name);
}

void File::attribute(const std::string& object, const std::string& name, std::int64_t value) {
  Handle obj = open_object(*this, object);
  // An existing count is rewritten in place: one small write, where deleting and creating it
  // again would change the object's header twice.
  if (H5Aexists(obj, name.c_str()) > 0) {
    Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open attribute " + name));
    Handle type(check(H5Aget_type(attr), "type of attribute " + name));
    Handle old_space(check(H5Aget_space(attr), "dataspace of attribute " + name));
    if (H5Tget_class(type) == H5T_INTEGER && H5Tget_size(type) == sizeof(std::int64_t) &&
        H5Sget_simple_extent_type(old_space) == H5S_SCALAR) {
      check_status(H5Awrite(attr, H5T_NATIVE_INT64, &value), "write attribute " + name);
      return;
    }
  }
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr = fresh_attribute(*this, obj, name, H5T_NATIVE_INT64, space);
  check_status(H5Awrite(attr, H5T_NATIVE_INT64, &value), "write attribute " + name);
}

void File::attribute(const std::string& object, const std::string& name, const std::vector<std::int32_t>& values) {
  Handle obj = open_object(*this, object);
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr));
  Handle attr = fresh_attribute(*this, obj, name, H5T_NATIVE_INT32, space);
  check_status(H5Awrite(attr, H5T_NATIVE_INT32, values.data()), "write attribute " + name);
}

void File::attribute(const std::string& object, const std::string& name, double value) {
  Handle obj = open_object(*this, object);
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr = fresh_attribute(*this, obj, name, H5T_NATIVE_DOUBLE, space);
  check_status(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "write attribute " + name);
}

void File::reference_attribute(const std::string& object, const std::string& name, const std::string& target) {
  Handle obj = open_object(*this, object);
  hobj_ref_t ref;
  check_status(H5Rcreate(&ref, file_, target.c_str(), H5R_OBJECT, -1), "reference to " + target);
  Handle space(H5Screate(H5S_SCALAR));
  Handle attr = fresh_attribute(*this, obj, name, H5T_STD_REF_OBJ, space);
  check_status(H5Awrite(attr, H5T_STD_REF_OBJ, &ref), "write attribute " + name);
}

bool File::has_attribute(const std::string& object, const std::string& name) const {
  if (!exists(object) && object != "/") return false;
  Handle obj = open_object(*this, object);
  return H5Aexists(obj, name.c_str()) > 0;
}

std::string File::string_attribute(const std::string& object, const std::string& name) const {
  Handle obj = open_object(*this, object);
  Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "attribute " + object + " " + name));
  Handle type(H5Aget_type(attr));
  const std::size_t size = H5Tget_size(type);
  std::string out(size, '\0');
  Handle mem(H5Tcopy(H5T_C_S1));
  H5Tset_size(mem, size);
  H5Tset_strpad(mem, H5T_STR_NULLPAD);
  check_status(H5Aread(attr, mem, out.data()), "read attribute " + name);
  out.erase(std::find(out.begin(), out.end(), '\0'), out.end());
  return out;
}

std::int64_t File::int_attribute(const std::string& object, const std::string& name) const {
  Handle obj = open_object(*this, object);
  Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "attribute " + object + " " + name));
  std::int64_t v = 0;
  check_status(H5Aread(attr, H5T_NATIVE_INT64, &v), "read attribute " + name);
  return v;
}

double File::double_attribute(const std::string& object, const std::string& name) const {
  Handle obj = open_object(*this, object);
  Handle attr(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "attribute " + object + " " + name));
  double v = 0;
  check_status(H5Aread(attr, H5T_NATIVE_DOUBLE, &v), "read attribute " + name);
  return v;
}

namespace {
herr_t collect_dataset(hid_t, const char* name, const H5O_info_t* info, void* out) {
  if (info->type == H5O_TYPE_DATASET) static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> File::datasets() const {
  std::vector<std::string> names;
  check_status(H5Ovisit2(file_, H5_INDEX_NAME, H5_ITER_INC, collect_dataset, &names, H5O_INFO_BASIC), "list datasets");
  return names;
}

#define HLPM_H5_INSTANTIATE(T)                                                                             \
  template void File::write<T>(const std::string&, const std::vector<T>&, std::vector<hsize_t>, bool);   \
  template std::vector<T> File::read<T>(const std::string&) const;                                        \
  template void File::overwrite<T>(const std::string&, const std::vector<T>&);                            \
  template void File::create_series<T>(const std::string&, std::vector<hsize_t>, bool, hsize_t);          \
  template void File::append<T>(const std::string&, const std::vector<T>&);                               \
  template std::vector<T> File::read_records<T>(const std::string&, hsize_t, hsize_t) const;
HLPM_H5_INSTANTIATE(double)
HLPM_H5_INSTANTIATE(std::int64_t)
HLPM_H5_INSTANTIATE(std::int32_t)
HLPM_H5_INSTANTIATE(std::uint32_t)
HLPM_H5_INSTANTIATE(std::uint8_t)
#undef HLPM_H5_INSTANTIATE

}  // namespace hlpm::h5
