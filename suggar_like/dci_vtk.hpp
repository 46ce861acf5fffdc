#pragma once
// The assembly as ParaView shows it: every block at its transformed position, holes hidden (VTK
// ghost flags), with point arrays iblank, orphan (1 at orphans) and donor_grid (the grid number a
// receptor's donor cell belongs to, -1 elsewhere).
#include <filesystem>

#include "suggar_like/assembly.hpp"
#include "shared/domain_connectivity.hpp"

namespace towtank::connectivity {

// Writes DIR/NAME.vtm and DIR/NAME/<block>.vts; returns the .vtm path.
std::filesystem::path write_dci_vtk(const std::filesystem::path& dir, const std::string& name, const Assembly& assembly,
                                    const DomainConnectivity& dci);

}  // namespace towtank::connectivity
