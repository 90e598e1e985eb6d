#include "Hdf5Attributes.h"

namespace plowshare::dem::detail {

// HDF5's clean-up at exit closes every file still open, and on one whose close failed (a full
// disk) it crashes (in H5F__close_cb). Every file of the engine and the study is closed
// explicitly before exit, so that clean-up is switched off, before any other HDF5 call: this
// file is linked wherever the engine writes HDF5.
[[maybe_unused]] const herr_t kNoHdf5CleanUpAtExit = H5dont_atexit();

bool write_string_attribute(hid_t object, const std::string& name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const bool ok = attr >= 0 && H5Awrite(attr, type, value.c_str()) >= 0;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return ok;
}

}  // namespace plowshare::dem::detail
