#pragma once
// The DCI and the level set as flat byte blobs, for the shared-memory carrier: little-endian
// header fields, then the arrays as they are in memory (the build requires a little-endian host).
// Decoding checks every count against the blob's size.
#include <cstdint>
#include <vector>

#include "shared/domain_connectivity.hpp"

namespace towtank::protocol {

std::vector<std::uint8_t> dci_to_blob(const connectivity::DomainConnectivity& d);
connectivity::DomainConnectivity dci_from_blob(const std::uint8_t* data, std::size_t size);

std::vector<std::uint8_t> level_set_to_blob(const std::vector<std::vector<double>>& phi);
std::vector<std::vector<double>> level_set_from_blob(const std::uint8_t* data, std::size_t size);

}  // namespace towtank::protocol
