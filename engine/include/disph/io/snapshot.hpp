// HDF5 snapshots in the SWIFT layout (docs/snapshots.md) and their reader.
#pragma once

#include "disph/core/particles.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace disph::io {

struct SnapshotInfo {
    double time = 0.0;                 // simulation time [s]
    std::uint64_t step = 0;
    int index = 0;                     // NNNN of snapshot_NNNN.hdf5
    int dimension = 3;                 // read_snapshot sets it; write_snapshot writes its Dim instead
    std::string run_name;
    std::string parameters_json;       // the normalised spec (stored in /Parameters; empty is stored as "{}")
    std::string code_version;          // empty: this build's disph::code_version
    std::vector<std::string> material_names;   // no commas (stored comma-separated in /Header MaterialNames)
    std::array<double, 3> box_lo{}, box_hi{};
    std::array<bool, 3> periodic{};
    int compression = 4;               // deflate level, 0 = none
    // The diagnostics' thermal-energy integral and the rate it was last advanced with (Simulation::ThermalLedger),
    // so that a restart continues it; absent in snapshots written before they were stored.
    std::optional<double> thermal_integrated, thermal_rate;  // [J], [W]
    std::optional<double> closed_volume;  // Simulation::closed_volume() [m^Dim], where it applies
    std::optional<double> pressure_reference;  // Simulation::pressure_reference() [Pa], where it applies
    // read_snapshot sets these: whether disph wrote the file (else it is SWIFT/GADGET initial conditions), and the
    // /PartType0 fields it holds, by their names in the layout (a GADGET "MaterialID" counts as "MaterialIDs").
    bool written_by_disph = false;
    std::vector<std::string> fluid_datasets;
};

// Writes file (via file.tmp, fsync, rename). Besides the contract datasets it stores the state a bitwise
// restart needs (accelerations, rates, EOS pressure, smoothed pressure, ...) under /PartType0 and /PartType2 (walls).
// A field vector left empty (not allocated) is stored as zeros; any other size mismatch throws.
// Throws std::runtime_error naming the file and the object on any failure (the .tmp is removed).
template <int Dim>
void write_snapshot(const std::filesystem::path& file, const Particles<Dim>& p, const SnapshotInfo& info);

// Reads a snapshot written by write_snapshot: fluid rows (/PartType0) then walls (/PartType2), bit-identical.
// Also reads SWIFT/GADGET initial conditions (any file that /Code Code or, in older snapshots, /Header Code
// does not name "disph"), which need only
//   /Header                 (BoxSize and Dimension optional; Dimension, when present, must equal Dim)
//   /PartType0/Coordinates  [N,3] or [N,Dim]; in 2-D the z column must be 0
//   /PartType0/Velocities   [N,3] or [N,Dim]
//   /PartType0/Masses       [N]  (or a non-zero /Header MassTable[0])
//   /PartType0/SmoothingLength, /PartType0/ParticleIDs  [N]
// and optionally Density, InternalEnergy, Temperature, MaterialIDs (or GADGET's MaterialID) and every other
// dataset of the layout; /PartType2 (walls) is optional. Fields not in the file are zero (info->fluid_datasets
// says which were read; sim/initial_conditions.hpp completes them). Any numeric type is converted. Values are
// converted to SI from the units of /Units ("Unit length in cgs (U_L)" …; every one of the five when the group
// is there, SI without it), the box too.
// Throws std::runtime_error naming the file and dataset (missing file or dataset, wrong shape or dimension).
template <int Dim>
Particles<Dim> read_snapshot(const std::filesystem::path& file, SnapshotInfo* info = nullptr);

// The metadata of a snapshot (or initial-conditions file) without its particles.
SnapshotInfo read_snapshot_info(const std::filesystem::path& file);

// "snapshot_NNNN.hdf5" (at least four digits).
std::string snapshot_file_name(int index);

// snapshot_NNNN.xmf beside snapshot_NNNN.hdf5 (relative paths), for ParaView/VisIt. Written atomically.
void write_xdmf(const std::filesystem::path& snapshot_file);

// snapshots.xmf: a temporal collection of the given snapshot files (written atomically; paths relative to it).
void write_xdmf_series(const std::filesystem::path& series_file,
                       const std::vector<std::filesystem::path>& snapshot_files);

}  // namespace disph::io
