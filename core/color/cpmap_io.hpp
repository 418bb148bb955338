// chromaplan's own color-map file (.cpmap): header, color records with their
// Gaussian parameters, the map corrections, the 2 MiB table and a CRC-32. Byte layout in
// docs/color-maps.md. Decoding validates everything and throws InputError
// naming the file and the faulty field.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

// 4 adds the intensity spread, 3 the corrections section, 2 the luma variance floor;
// 1 to 3 are still read (their spread is 0).
constexpr uint16_t kCpmapVersion = 4;

std::vector<uint8_t> encodeCpmap(const MapBundle& bundle);
MapBundle decodeCpmap(const std::vector<uint8_t>& bytes, const std::string& source);
// The same two, writing into `out` and reusing its storage, so a loop over many
// maps (the fuzz target) allocates no 2 MiB block per map. If decoding throws,
// `out` holds no usable map.
void encodeCpmap(const MapBundle& bundle, std::vector<uint8_t>& out);
void decodeCpmap(const std::vector<uint8_t>& bytes, const std::string& source, MapBundle& out);

void saveCpmap(const std::string& path, const MapBundle& bundle);  // atomic
MapBundle loadCpmap(const std::string& path);

}  // namespace cp::color
