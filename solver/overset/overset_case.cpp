#include "solver/overset/overset_case.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "shared/error.hpp"
#include "suggar_like/assembly_file.hpp"

namespace towtank::overset {

config::SectionSpec overset_spec() {
  using namespace config;
  SectionSpec s;
  s.keys = {path("assembly", "the assembly file (suggar_like's): the grids the flow runs on, their objects and faces, relative to the case file").required(),
            choice("connectivity", {"inprocess", "daemon", "replay"},
                   "where the domain connectivity comes from: the connectivity library in this process, the suggar_like daemon "
                   "(suggar_like serve ASSEMBLY --run-dir DIR; scripts/run.sh starts it), or DCI files recorded by an earlier run")
                .with_default(std::string("inprocess")),
            text("run_dir", "daemon: the run directory shared with suggar_like serve, relative to the output folder").with_default(std::string("run")),
            choice("carrier", {"file", "shm"}, "daemon: how the DCI travels, an HDF5 file or shared memory").with_default(std::string("file")),
            real("timeout", "daemon: seconds to wait for it to connect and for each answer").above(0).with_default(120.0),
            path("replay", "replay: the folder of recorded DCI files (dci_s<step>_i<iteration>.h5)"),
            path("record", "also write every DCI the run gets into this folder (for a replay)"),
            choice("donors", {"quadratic", "linear"},
                   "receptor interpolation: Lagrange over 3 points per direction (the default; second order across an overlap) "
                   "or the DCI's bilinear (trilinear) weights")
                .with_default(std::string("quadratic"))};
  return s;
}

OversetCase overset_case(const config::Section& o, const std::filesystem::path& output, const BackendOverrides& overrides) {
  OversetCase c;
  c.assembly_file = o.get_path("assembly");
  c.assembly = connectivity::load_assembly(c.assembly_file);
  BackendOptions& b = c.backend;
  b.kind = overrides.kind.empty() ? o.get_text("connectivity") : overrides.kind;
  if (b.kind != "inprocess" && b.kind != "daemon" && b.kind != "replay")
    throw InputError("--connectivity " + b.kind + ": choose inprocess, daemon or replay");
  b.run_dir = !overrides.run_dir.empty() ? overrides.run_dir : (output / o.get_text("run_dir")).string();
  b.carrier = o.get_text("carrier");
  b.timeout = o.get_real("timeout");
  b.replay_dir = !overrides.replay_dir.empty() ? overrides.replay_dir : o.has("replay") ? o.get_path("replay") : "";
  b.record_dir = !overrides.record_dir.empty() ? overrides.record_dir : o.has("record") ? o.get_path("record") : "";
  if (b.kind == "replay" && b.replay_dir.empty()) o.fail("connectivity", "a replay needs the folder of recorded DCI files: overset.replay or --replay");
  c.donors = o.get_text("donors") == "linear" ? DonorOrder::Linear : DonorOrder::Quadratic;
  return c;
}

AssemblyBlocks assembly_blocks(const connectivity::Assembly& a) {
  AssemblyBlocks out;
  const std::vector<RigidTransform> placed = connectivity::grid_transforms(a);
  std::vector<std::string> entries;
  for (std::size_t g = 0; g < a.grids.size(); ++g) {
    StructuredBlock b = a.grids[g].block;
    for (std::size_t n = 0; n < b.point_count(); ++n) {
      const Eigen::Vector3d x = placed[g].apply(b.point(n));
      b.x()[n] = x.x(), b.y()[n] = x.y(), b.z()[n] = x.z();
    }
    b.clear_iblank();
    out.blocks.push_back(std::move(b));
    const auto e = std::find(entries.begin(), entries.end(), a.grids[g].entry);
    out.groups.push_back(static_cast<int>(e - entries.begin()));
    if (e == entries.end()) entries.push_back(a.grids[g].entry);
  }
  return out;
}

std::vector<std::array<bool, 6>> overset_sides(const connectivity::Assembly& a) {
  std::vector<std::array<bool, 6>> sides;
  for (const auto& g : a.grids) {
    std::array<bool, 6> s{};
    for (std::size_t f = 0; f < 6; ++f) s[f] = g.faces[f] == connectivity::FaceKind::Overset;
    sides.push_back(s);
  }
  return sides;
}

std::string lost_hint(const OversetCase& c) {
  return c.backend.kind == "daemon" ? " (start the daemon first: suggar_like serve " + c.assembly_file + " --run-dir " + c.backend.run_dir +
                                          "; scripts/run.sh does; or run with --connectivity inprocess)"
                                    : "";
}

std::unique_ptr<ConnectivityBackend> open_backend(OversetCase& c) {
  if (!c.backend.record_dir.empty()) std::filesystem::create_directories(c.backend.record_dir);
  try {
    return make_backend(c.backend, c.assembly);
  } catch (const ConnectivityLost& e) {
    throw ConnectivityLost(e.what() + lost_hint(c));
  }
}

template <int D>
void log_overset(const OversetCase& c, const IncompressibleFlow<D>& flow, double seconds) {
  const OversetNodes& o = flow.overset();
  spdlog::info("overset ({} connectivity, {} donors): {} field nodes, {} receptors, {} holes{}; {:.3f} s", c.backend.kind,
               c.donors == DonorOrder::Quadratic ? "quadratic" : "linear", o.count(NodeRole::Field), o.count(NodeRole::Receptor),
               o.count(NodeRole::Hole), o.orphans ? ", " + std::to_string(o.orphans) + " orphans kept as holes" : std::string(), seconds);
}

template <int D>
std::unique_ptr<ConnectivityBackend> connect_overset(OversetCase& c, const DualMesh<D>& mesh, IncompressibleFlow<D>& flow) {
  std::unique_ptr<ConnectivityBackend> backend = open_backend(c);
  try {
    ConnectivityRequest r;
    for (const std::string& name : c.assembly.objects.names()) r.objects.push_back({name, c.assembly.objects.local(name)});
    const connectivity::DomainConnectivity dci = backend->update(r);
    flow.set_overset(overset_nodes(mesh, dci, c.assembly_file, c.assembly.accept_orphans, c.donors));
  } catch (const ConnectivityLost& e) {
    throw ConnectivityLost(e.what() + lost_hint(c));
  }
  log_overset(c, flow, backend->wait_seconds());
  return backend;
}

template std::unique_ptr<ConnectivityBackend> connect_overset<2>(OversetCase&, const DualMesh<2>&, IncompressibleFlow<2>&);
template std::unique_ptr<ConnectivityBackend> connect_overset<3>(OversetCase&, const DualMesh<3>&, IncompressibleFlow<3>&);
template void log_overset<2>(const OversetCase&, const IncompressibleFlow<2>&, double);
template void log_overset<3>(const OversetCase&, const IncompressibleFlow<3>&, double);

}  // namespace towtank::overset
