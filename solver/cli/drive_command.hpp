#pragma once
// `towtank drive ASSEMBLY.yaml`: the motion driver of the protocol issue. Until the flow solver
// runs overset grids, it plays a prescribed motion of every object of an assembly (a sinusoidal
// displacement and yaw on top of the file's placement) through a connectivity backend, step by
// step, and writes one line per step: step, iteration, CRC-32 of the DCI, receptors, holes,
// orphans (so two backends can be compared with diff). --fault sends a bad first frame instead
// (fault tests). Exit 0 when done; 1 when the connectivity was lost (the message names the step).
#include <CLI/CLI.hpp>
#include <functional>

namespace towtank {

void add_drive_command(CLI::App& app, std::function<int()>& run);

}  // namespace towtank
