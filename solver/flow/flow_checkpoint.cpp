// The flow solver's checkpoint: the whole state a step starts from, gathered from every rank,
// written under a group of an HDF5 checkpoint and read back (docs/flow-solver.md, "Checkpoint and
// restart"). The rest of IncompressibleFlow is in incompressible_flow.cpp.
#include "shared/error.hpp"
#include "solver/flow/incompressible_flow.hpp"

namespace towtank {

namespace {
const char* const kComponent[] = {"u", "v", "w"};
}

template <int D>
void IncompressibleFlow<D>::gather_state() {
  gather_fields();
  for (Components* f : {&vel_old_, &vel_prev_})
    for (auto& c : *f) part_->gather(c);
  part_->gather(flux_, [&](std::size_t f) { return mesh_.faces()[f].a; });
  part_->gather(flux_b_, [&](std::size_t e) { return mesh_.boundary_faces()[e].node; });
  part_->gather(flux_prev_, [&](std::size_t f) { return mesh_.faces()[f].a; });
  part_->gather(flux_b_prev_, [&](std::size_t e) { return mesh_.boundary_faces()[e].node; });
  part_->gather(smoothing_old_, [&](std::size_t f) { return mesh_.faces()[f].a; });
  part_->gather(smoothing_prev_, [&](std::size_t f) { return mesh_.faces()[f].a; });
}

// The checkpoint's fields: u, v (w), p, then u_old ..., u_prev ..., the fluxes and their smoothing parts.
template <int D>
template <class Self>
auto IncompressibleFlow<D>::checkpoint_fields(Self& self) {
  std::vector<std::pair<std::string, decltype(&self.p_)>> fields;
  for (std::size_t c = 0; c < D; ++c) fields.push_back({kComponent[c], &self.vel_[c]});
  fields.push_back({"p", &self.p_});
  for (std::size_t c = 0; c < D; ++c) fields.push_back({std::string(kComponent[c]) + "_old", &self.vel_old_[c]});
  for (std::size_t c = 0; c < D; ++c) fields.push_back({std::string(kComponent[c]) + "_prev", &self.vel_prev_[c]});
  fields.push_back({"flux", &self.flux_});
  fields.push_back({"flux_boundary", &self.flux_b_});
  fields.push_back({"flux_previous", &self.flux_prev_});
  fields.push_back({"flux_boundary_previous", &self.flux_b_prev_});
  fields.push_back({"smoothing", &self.smoothing_old_});
  fields.push_back({"smoothing_previous", &self.smoothing_prev_});
  return fields;
}

template <int D>
void IncompressibleFlow<D>::save(CheckpointWriter& w, const std::string& group) const {
  w.write(group + "/time", std::vector<double>{time_});
  w.write(group + "/steps", std::vector<std::int64_t>{steps_});
  w.write(group + "/time_consistent_smoothing", std::vector<std::int64_t>{opt_.time_consistent_smoothing ? 1 : 0});
  for (const auto& [name, values] : checkpoint_fields(*this)) w.write(group + "/" + name, *values);
}

namespace {

// Which smoothing wrote a checkpoint: its record, or (written before 2026-12-22, when the record
// came) its smoothing parts, all zero with the option off.
bool written_time_consistent(const CheckpointReader& r, const std::string& group) {
  if (r.has(group + "/time_consistent_smoothing")) return r.integers(group + "/time_consistent_smoothing").at(0) != 0;
  for (const char* name : {"/smoothing", "/smoothing_previous"})
    for (double v : r.doubles(group + name))
      if (v != 0) return true;
  return false;
}

}  // namespace

template <int D>
void IncompressibleFlow<D>::restore(const CheckpointReader& r, const std::string& group, const std::string& file) {
  const std::vector<double> t = r.doubles(group + "/time");
  const std::vector<std::int64_t> n = r.integers(group + "/steps");
  if (t.size() != 1 || n.size() != 1) throw InputError(file + ": the checkpoint's " + group + "/time or steps is damaged");
  if (!r.has(group + "/flux_previous"))
    throw InputError(file + ": the checkpoint has no " + group + "/flux_previous (written by a towtank before the second-order convecting flux); "
                     "start the run again from the beginning");
  const bool has_smoothing = r.has(group + "/smoothing_previous");
  if (!has_smoothing && opt_.time_consistent_smoothing)
    throw InputError(file + ": the checkpoint has no " + group + "/smoothing_previous (written by a towtank before the time-consistent "
                     "Rhie-Chow smoothing), which solver.time_consistent_smoothing needs; restart without it, or from the beginning");
  // A run continues exactly only with the smoothing that wrote its checkpoint (the default of
  // time-accurate runs changed on 2026-12-22).
  if (has_smoothing && written_time_consistent(r, group) != opt_.time_consistent_smoothing) {
    const std::string written = opt_.time_consistent_smoothing ? "false" : "true";
    throw InputError(file + ": the checkpoint was written with solver.time_consistent_smoothing: " + written +
                     ", this run has the other; add `time_consistent_smoothing: " + written +
                     "` to the case's solver section to continue it exactly, or start from the beginning");
  }
  if (D == 2 && r.has(group + "/w")) throw InputError(file + ": the checkpoint is of a 3D flow (it has " + group + "/w); this case is 2D");
  if (D == 3 && !r.has(group + "/w")) throw InputError(file + ": the checkpoint is of a 2D flow (it has no " + group + "/w); this case is 3D");
  for (const auto& [name, values] : checkpoint_fields(*this)) {
    if (!has_smoothing && name.rfind("smoothing", 0) == 0) {  // unused with the option off
      std::fill(values->begin(), values->end(), 0.0);
      continue;
    }
    std::vector<double> v = r.doubles(group + "/" + name);
    if (v.size() != values->size())
      throw InputError(file + ": the checkpoint's " + name + " has " + std::to_string(v.size()) + " values, this grid needs " +
                       std::to_string(values->size()) + " (a checkpoint of another grid?)");
    *values = std::move(v);
  }
  time_ = t[0];
  steps_ = static_cast<int>(n[0]);
}

// This file's members of both instantiations (the class is instantiated in incompressible_flow.cpp).
#define TOWTANK_CHECKPOINT_MEMBERS(D)                                                                      \
  template void IncompressibleFlow<D>::gather_state();                                                    \
  template void IncompressibleFlow<D>::save(CheckpointWriter&, const std::string&) const;                 \
  template void IncompressibleFlow<D>::restore(const CheckpointReader&, const std::string&, const std::string&);
TOWTANK_CHECKPOINT_MEMBERS(2)
TOWTANK_CHECKPOINT_MEMBERS(3)
#undef TOWTANK_CHECKPOINT_MEMBERS

}  // namespace towtank
