#pragma once
// The `overset:` section of a case file (docs/flow-solver.md, "Overset grids"): the flow runs on
// the grids of an assembly file (suggar_like's, docs/connectivity.md), and takes their domain
// connectivity from a backend (daemon, inprocess, replay). The grids' sides are named
// <grid>.<side> in `boundaries:` and `forces:`; overset sides take no condition.
#include <filesystem>
#include <string>
#include <vector>

#include "shared/config_schema.hpp"
#include "solver/flow/incompressible_flow.hpp"
#include "solver/overset/connectivity_backend.hpp"
#include "solver/overset/overset_nodes.hpp"
#include "suggar_like/assembly.hpp"

namespace towtank::overset {

config::SectionSpec overset_spec();

struct OversetCase {
  std::string assembly_file;
  connectivity::Assembly assembly;
  BackendOptions backend;
  DonorOrder donors = DonorOrder::Quadratic;
};

// What the command line may change: --connectivity, --run-dir, --record, --replay ("": the case's).
struct BackendOverrides {
  std::string kind, run_dir, record_dir, replay_dir;
};

// Reads the section and the assembly file (InputError naming file and line). The daemon's run
// directory is <output>/run unless given.
OversetCase overset_case(const config::Section& overset, const std::filesystem::path& output, const BackendOverrides& overrides);

// The assembly's grids as the mesh's blocks, placed where their objects are (the file's
// placements), with one group per grids[] entry: blocks of an entry join where their points
// coincide, blocks of different entries never do.
struct AssemblyBlocks {
  std::vector<StructuredBlock> blocks;
  std::vector<int> groups;
};
AssemblyBlocks assembly_blocks(const connectivity::Assembly& assembly);

// Per block, per side (i_min, i_max, j_min, j_max, k_min, k_max): whether the assembly makes it
// an overset side.
std::vector<std::array<bool, 6>> overset_sides(const connectivity::Assembly& assembly);

// Connects the case's backend, asks it for the connectivity of the assembly as placed in its file
// (step 0) and gives it to the flow; logs the node counts and the time it took. The backend is
// kept for the run's later requests and for the report at its end. ConnectivityLost (with what
// to do) when the backend gives nothing: no daemon, a missing replay file.
// The case's backend, connected; ConnectivityLost says what to do (lost_hint) when it cannot be.
std::unique_ptr<ConnectivityBackend> open_backend(OversetCase& c);
// What to do when the connectivity is lost: how to start the daemon ("" for the other backends).
std::string lost_hint(const OversetCase& c);
// The node counts of the flow's connectivity, and how long it took.
template <int D>
void log_overset(const OversetCase& c, const IncompressibleFlow<D>& flow, double seconds);

template <int D>
std::unique_ptr<ConnectivityBackend> connect_overset(OversetCase& c, const DualMesh<D>& mesh, IncompressibleFlow<D>& flow);

}  // namespace towtank::overset
