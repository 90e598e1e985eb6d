#include "dem/Hdf5Tables.h"

#include <hdf5.h>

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

}  // namespace plowshare::dem
