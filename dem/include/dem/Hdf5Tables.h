#pragma once
// Adds finished results (tables computed after a run, a force map with its mesh) to an HDF5
// file that a run has written and closed, so that one file holds a run's whole record, and
// reads such datasets back for whatever presents them later.
#include <cstdint>
#include <optional>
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

// One dataset of a closed file: unsigned integer datasets into `index`, every other (signed
// integers too) into `real`; rows
// of two-dimensional datasets in `columns`; the "unit" attribute when there is one. Fails,
// naming the file and the dataset, when either is missing or unreadable.
Result<Hdf5Dataset> read_hdf5_dataset(const std::string& path, const std::string& dataset);

// A numeric scalar attribute of a group or dataset; nothing when it is missing or not a number.
std::optional<double> read_hdf5_number_attribute(const std::string& path, const std::string& object,
                                                 const std::string& attribute);

// Whether the file opens and holds that dataset (nothing is read).
bool hdf5_has_dataset(const std::string& path, const std::string& dataset);

}  // namespace plowshare::dem
