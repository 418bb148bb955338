// CRC-32 (IEEE 802.3, reflected, poly 0xEDB88320) for file and record checksums.
#pragma once

#include <cstddef>
#include <cstdint>

namespace cp {

// Continue a running CRC: start with crc = 0.
uint32_t crc32(const void* data, size_t size, uint32_t crc = 0);

}  // namespace cp
