#include "dem/Hdf5Tables.h"

#include <hdf5.h>

namespace plowshare::dem {
namespace {

void string_attribute(hid_t object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(attr, type, value.c_str());
  H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
}

}  // namespace

ErrorText append_hdf5_group(const std::string& path, const std::string& group,
                            const std::vector<Hdf5Dataset>& datasets,
                            const std::vector<std::pair<std::string, std::string>>& attributes) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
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
    for (const auto& [name, value] : attributes) string_attribute(g, name, value);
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
      if (count > 0) {
        H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                 is_index ? static_cast<const void*>(d.index.data()) : static_cast<const void*>(d.real.data()));
      }
      string_attribute(ds, "unit", d.unit.empty() ? "1" : d.unit);
      H5Dclose(ds);
      H5Sclose(space);
    }
    H5Gclose(g);
  }
  if (H5Fclose(file) < 0 && !error) error = path + ": closing the file failed";
  return error;
}

}  // namespace plowshare::dem
