#pragma once
// Small HDF5 helpers shared by the run output and the result tables (inside dem/ only).
#include <hdf5.h>

#include <string>

namespace plowshare::dem::detail {

// A scalar string attribute on a file object; false when HDF5 refused it.
bool write_string_attribute(hid_t object, const std::string& name, const std::string& value);

}  // namespace plowshare::dem::detail
