#include "dem/LiggghtsPairHistories.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace plowshare::dem {
namespace {

// Atom ids are written as numbers; they must be whole and exactly representable.
bool as_atom_id(double v, long& id) {
  if (!(v >= 1.0 && v < 9007199254740992.0) || v != std::floor(v)) return false;
  id = long(v);
  return true;
}

}  // namespace

Result<std::vector<LiggghtsPairHistory>> read_liggghts_pair_histories(const std::string& path) {
  using R = Result<std::vector<LiggghtsPairHistory>>;
  std::ifstream in(path);
  if (!in) return R::failure(path + ": cannot open");
  std::vector<LiggghtsPairHistory> out;
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) { return R::failure(path + ":" + std::to_string(line_no) + ": " + what); };
  bool seen_snapshot = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.rfind("ITEM: NUMBER OF ENTRIES", 0) != 0) continue;
    if (!std::getline(in, line)) return fail("missing the number of entries");
    ++line_no;
    long entries = -1;
    if (!(std::istringstream(line) >> entries) || entries < 0) return fail("expected the number of entries");
    // Skip to the column header.
    while (std::getline(in, line)) {
      ++line_no;
      if (line.rfind("ITEM: ENTRIES", 0) == 0) break;
    }
    if (line.rfind("ITEM: ENTRIES", 0) != 0) return fail("missing 'ITEM: ENTRIES'");
    std::istringstream header(line.substr(13));
    int columns = 0;
    for (std::string w; header >> w;) ++columns;
    if (columns != 6)
      return fail("expected 6 columns (compute pair/gran/local id history with a 3-value shear "
                  "history), found " + std::to_string(columns));
    out.clear();  // a later snapshot replaces an earlier one
    out.reserve(std::size_t(entries));
    for (long k = 0; k < entries; ++k) {
      if (!std::getline(in, line)) return fail("file ends after " + std::to_string(k) + " of " + std::to_string(entries) + " entries");
      ++line_no;
      std::istringstream words(line);
      double a = 0, b = 0, periodic = 0;
      LiggghtsPairHistory h;
      if (!(words >> a >> b >> periodic >> h.shear_m.x >> h.shear_m.y >> h.shear_m.z))
        return fail("expected 'id1 id2 periodic shearx sheary shearz'");
      if (!as_atom_id(a, h.atom_a) || !as_atom_id(b, h.atom_b) || h.atom_a == h.atom_b)
        return fail("atom ids must be two different whole numbers >= 1");
      if (!std::isfinite(h.shear_m.x) || !std::isfinite(h.shear_m.y) || !std::isfinite(h.shear_m.z))
        return fail("shear history is not finite");
      out.push_back(h);
    }
    seen_snapshot = true;
  }
  if (!seen_snapshot) return R::failure(path + ": no 'ITEM: NUMBER OF ENTRIES' (not a LAMMPS dump local file)");
  return out;
}

}  // namespace plowshare::dem
