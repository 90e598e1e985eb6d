#pragma once
// Reading back what a run wrote, for tests of the HDF5 output in every room.
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

namespace plowshare::test {

// Every value of a dataset, row by row; empty when the file or the dataset is missing.
inline std::vector<double> read_h5_doubles(const std::filesystem::path& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return {};
  std::vector<double> v;
  const hid_t ds = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  if (ds >= 0) {
    const hid_t space = H5Dget_space(ds);
    v.resize(std::size_t(H5Sget_simple_extent_npoints(space)));
    if (!v.empty()) H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(ds);
  }
  H5Fclose(f);
  return v;
}

inline bool h5_has(const std::filesystem::path& file, const std::string& path) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const bool found = H5Lexists(f, path.c_str(), H5P_DEFAULT) > 0;
  H5Fclose(f);
  return found;
}

}  // namespace plowshare::test
