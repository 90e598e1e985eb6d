#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/SimulationSettings.h"

namespace plowshare::dem {

// Digests of the static set-up that a checkpoint does not carry but a continuation needs
// unchanged: the checkpoint holds the state, the scenario brings the rest, and a scenario
// edited between the two would otherwise go on with other physics from the old state, silently.
// One 64-bit digest (FNV-1a over the values' bits) per part, so that a refusal can say which
// part differs. Names (of materials, walls, meshes, templates) are left out: they change
// nothing a run computes. So are the thread count and the skin, which change the bits of a
// continuation but not its physics, and everything a checkpoint holds (particles, clumps).
// The energy ledger counts only through the law's precision, which it can switch to double.
// Inflows are the caller's (RunController's), not the engine's set-up, and are not digested.
struct SetupDigest {
  std::uint64_t materials = 0;        // materials and the explicit pair coefficients
  std::uint64_t models = 0;           // the contact law's slots, their parameters, the precision used
  std::uint64_t walls = 0;            // analytic walls, their materials and motion
  std::uint64_t meshes = 0;           // mesh walls: vertices, triangles, labels, motion
  std::uint64_t clump_templates = 0;  // clump members and mass properties
  std::uint64_t stepping = 0;         // time step, gravity, start time

  // What this set-up and another differ in, as words for an error message ("the contact
  // models", ...), in the order of the fields; empty when they agree.
  std::vector<std::string> differences(const SetupDigest& other) const;
  bool operator==(const SetupDigest&) const = default;
  // The six in the order of the fields, as a checkpoint and a run hash store them.
  std::array<std::uint64_t, 6> values() const {
    return {materials, models, walls, meshes, clump_templates, stepping};
  }
};

// The time step is passed apart because the settings may leave it to the engine (0: its
// recommended step), whose choice is what the run used.
SetupDigest setup_digest(const SimulationSettings& settings, double time_step_s);

}  // namespace plowshare::dem
