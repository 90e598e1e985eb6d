#pragma once
// Adds finished results (tables computed after a run, a force map with its mesh) to an HDF5
// file that a run has written and closed, so that one file holds a run's whole record.
#include <cstdint>
#include <string>
#include <vector>

#include "dem/Result.h"

namespace plowshare::dem {

struct Hdf5Dataset {
  std::string name;                 // relative to the group
  std::string unit;                 // "1" when dimensionless
  std::size_t columns = 1;          // rows = values / columns
  std::vector<double> real;         // either real ...
  std::vector<std::uint32_t> index; // ... or index values (triangle corners)
};

// Creates `group` (with its parents) in the existing file at `path` and writes the datasets
// into it, each with a "unit" attribute; string attributes go on the group. Fails, naming the
// file, when it cannot be opened or a dataset already exists.
ErrorText append_hdf5_group(const std::string& path, const std::string& group,
                            const std::vector<Hdf5Dataset>& datasets,
                            const std::vector<std::pair<std::string, std::string>>& attributes = {});

}  // namespace plowshare::dem
