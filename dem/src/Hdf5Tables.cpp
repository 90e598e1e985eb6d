#include "dem/Hdf5Tables.h"

#include <hdf5.h>

#include <filesystem>

#include "Hdf5Attributes.h"

namespace plowshare::dem {
namespace {

// HDF5 prints its own error stack by default; we report errors ourselves, and put the
// library's handler back afterwards.
class QuietHdf5Errors {
 public:
  QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }
  QuietHdf5Errors(const QuietHdf5Errors&) = delete;
  QuietHdf5Errors& operator=(const QuietHdf5Errors&) = delete;

 private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

}  // namespace

ErrorText append_hdf5_group(const std::string& path, const std::string& group,
                            const std::vector<Hdf5Dataset>& datasets,
                            const std::vector<std::pair<std::string, std::string>>& attributes) {
  const QuietHdf5Errors quiet;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (file < 0) return "cannot open HDF5 file '" + path + "' for writing";
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t g = H5Gcreate2(file, group.c_str(), lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Pclose(lcpl);
  ErrorText error;
  if (g < 0) {
    error = path + ": cannot create group '" + group + "' (does it exist already?)";
  } else {
    for (const auto& [name, value] : attributes) {
      if (!detail::write_string_attribute(g, name, value) && !error) error = path + ": cannot write attribute '" + name + "' of '" + group + "'";
    }
    for (const auto& d : datasets) {
      const bool is_index = d.real.empty() && !d.index.empty();
      const std::size_t count = is_index ? d.index.size() : d.real.size();
      const std::size_t columns = d.columns == 0 ? 1 : d.columns;
      if (count % columns != 0) {
        error = path + ": dataset '" + group + "/" + d.name + "' has a partial row";
        break;
      }
      const hsize_t dims[2] = {hsize_t(count / columns), hsize_t(columns)};
      const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
      const hid_t type = is_index ? H5T_NATIVE_UINT32 : H5T_NATIVE_DOUBLE;
      const hid_t ds = H5Dcreate2(g, d.name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      if (ds < 0) {
        H5Sclose(space);
        error = path + ": cannot create dataset '" + group + "/" + d.name + "'";
        break;
      }
      const bool written =
          count == 0 || H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                 is_index ? static_cast<const void*>(d.index.data())
                                          : static_cast<const void*>(d.real.data())) >= 0;
      const bool unit_written = detail::write_string_attribute(ds, "unit", d.unit.empty() ? "1" : d.unit);
      H5Dclose(ds);
      H5Sclose(space);
      if (!written || !unit_written) {
        error = path + ": cannot write dataset '" + group + "/" + d.name + "'";
        break;
      }
    }
    H5Gclose(g);
  }
  if (H5Fclose(file) < 0 && !error) error = path + ": closing the file failed";
  return error;
}

namespace {

// Closes an HDF5 identifier when it goes out of scope (negative ones are failures, not ids).
class Hdf5Id {
 public:
  Hdf5Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Hdf5Id() {
    if (id_ >= 0) close_(id_);
  }
  Hdf5Id(const Hdf5Id&) = delete;
  Hdf5Id& operator=(const Hdf5Id&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

std::optional<std::string> string_attribute(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) <= 0) return std::nullopt;
  const Hdf5Id attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) return std::nullopt;
  const Hdf5Id type(H5Aget_type(attr.get()), H5Tclose);
  if (!type.ok() || H5Tget_class(type.get()) != H5T_STRING) return std::nullopt;
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    const Hdf5Id memory(H5Tget_native_type(type.get(), H5T_DIR_ASCEND), H5Tclose);
    if (H5Aread(attr.get(), memory.get(), &text) < 0 || text == nullptr) return std::nullopt;
    std::string value(text);
    H5free_memory(text);
    return value;
  }
  std::string value(H5Tget_size(type.get()), '\0');
  if (H5Aread(attr.get(), type.get(), value.data()) < 0) return std::nullopt;
  value.resize(value.find('\0') == std::string::npos ? value.size() : value.find('\0'));
  return value;
}

std::optional<double> number_attribute(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) <= 0) return std::nullopt;
  const Hdf5Id attr(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) return std::nullopt;
  const Hdf5Id type(H5Aget_type(attr.get()), H5Tclose);
  const Hdf5Id space(H5Aget_space(attr.get()), H5Sclose);
  const H5T_class_t kind = H5Tget_class(type.get());
  if ((kind != H5T_FLOAT && kind != H5T_INTEGER) || H5Sget_simple_extent_npoints(space.get()) != 1) return std::nullopt;
  double value = 0.0;
  if (H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &value) < 0) return std::nullopt;
  return value;
}

}  // namespace

Result<Hdf5Dataset> read_hdf5_dataset(const std::string& path, const std::string& dataset) {
  using R = Result<Hdf5Dataset>;
  const QuietHdf5Errors quiet;
  const Hdf5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) return R::failure("cannot open HDF5 file '" + path + "' for reading");
  if (H5Lexists(file.get(), dataset.c_str(), H5P_DEFAULT) <= 0)
    return R::failure(path + ": no dataset '" + dataset + "'");
  const Hdf5Id ds(H5Dopen2(file.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!ds.ok()) return R::failure(path + ": '" + dataset + "' is not a dataset");
  const Hdf5Id space(H5Dget_space(ds.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) return R::failure(path + ": dataset '" + dataset + "' is not a table of one or two dimensions");
  hsize_t dims[2] = {0, 1};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  // A damaged file may claim any size: no dataset holds more values than its file has bytes.
  const hssize_t points = H5Sget_simple_extent_npoints(space.get());
  std::error_code size_error;
  const auto file_bytes = std::filesystem::file_size(path, size_error);
  if (points < 0 || size_error || std::uintmax_t(points) > file_bytes)
    return R::failure(path + ": dataset '" + dataset + "' claims more values than the file holds");
  Hdf5Dataset d;
  const auto slash = dataset.find_last_of('/');
  d.name = slash == std::string::npos ? dataset : dataset.substr(slash + 1);
  d.columns = rank == 2 ? std::size_t(dims[1]) : 1;
  d.unit = string_attribute(ds.get(), "unit").value_or("");
  const std::size_t count = std::size_t(points);
  const Hdf5Id type(H5Dget_type(ds.get()), H5Tclose);
  herr_t status = 0;
  // Unsigned integers (indices) into `index`; signed ones (a body's -1) keep their sign in `real`.
  if (H5Tget_class(type.get()) == H5T_INTEGER && H5Tget_sign(type.get()) == H5T_SGN_NONE) {
    d.index.resize(count);
    if (count) status = H5Dread(ds.get(), H5T_NATIVE_UINT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.index.data());
  } else {
    d.real.resize(count);
    if (count) status = H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.real.data());
  }
  if (status < 0) return R::failure(path + ": cannot read dataset '" + dataset + "'");
  return d;
}

std::optional<double> read_hdf5_number_attribute(const std::string& path, const std::string& object,
                                                 const std::string& attribute) {
  const QuietHdf5Errors quiet;
  const Hdf5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) return std::nullopt;
  if (object != "/" && H5Lexists(file.get(), object.c_str(), H5P_DEFAULT) <= 0) return std::nullopt;
  const Hdf5Id o(H5Oopen(file.get(), object.c_str(), H5P_DEFAULT), H5Oclose);
  if (!o.ok()) return std::nullopt;
  return number_attribute(o.get(), attribute);
}

bool hdf5_has_dataset(const std::string& path, const std::string& dataset) {
  const QuietHdf5Errors quiet;
  const Hdf5Id file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok() || H5Lexists(file.get(), dataset.c_str(), H5P_DEFAULT) <= 0) return false;
  const Hdf5Id ds(H5Dopen2(file.get(), dataset.c_str(), H5P_DEFAULT), H5Dclose);
  return ds.ok();
}

}  // namespace plowshare::dem
