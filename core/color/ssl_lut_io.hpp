// SSL-Vision's YUV lookup table: the YUVLUT(4,6,6) of src/shared/util/lut3d.h,
// one byte per (Y>>4, U>>2, V>>2) cell at index (Y>>4)<<12 | (U>>2)<<6 | V>>2,
// holding a channel number (numeric mode): 0 Clear, 1 Field Green, 2 Orange,
// 3 Yellow, 4 Blue, 5 Pink, 6 Cyan, 7 Green (team marker), 8 White, 9 Black.
// SSL-Vision allocates 2^17 bytes (its LUT_SIZE has one extra index bit; the
// upper half is never indexed) and stores them base64 in the camera's
// `<camera>-lut-yuv.xml` settings file:
//   <VarXML><Var name="LUT Data" type="blob">BASE64</Var></VarXML>
// One SSL cell covers 8 x 2 x 2 = 32 of our cells; it gets the channel most of
// them map to, and a tie for the most goes to 0 Clear.
#pragma once

#include <string>
#include <vector>

#include "chromaplan/color/map_bundle.hpp"

namespace cp::color {

constexpr size_t kSslLutCells = size_t{1} << 16;  // 16 x 64 x 64
constexpr size_t kSslLutBytes = size_t{1} << 17;  // the blob SSL-Vision reads and writes
constexpr int kSslChannels = 10;                  // 0 Clear .. 9 Black

// SSL-Vision's channel labels, index = channel number.
const std::vector<std::string>& sslChannelNames();
// Channel for one of our color names (nameKey: "green"/"field_green" 1, orange 2,
// yellow 3, blue 4, pink 5, cyan 6, team_green 7, white 8, black 9); -1 if none.
int sslChannelNumber(const std::string& name);

// channelOf[label] = SSL channel (0 = Clear) for every label 0..N of the map.
std::vector<uint8_t> encodeSslLut(const MapBundle& b, const std::vector<uint8_t>& channelOf);
std::string sslLutXml(const std::vector<uint8_t>& lut, YcbcrConvention convention);

// Reads the XML (InputError naming `source` on anything malformed). Colors are
// the channels 1..9 under our names (field_green, orange, yellow, blue, pink,
// cyan, team_green, white, black), label = channel number; every one of our
// cells gets its SSL cell's channel.
MapBundle decodeSslLutXml(const std::string& xml, const std::string& source, std::vector<std::string>* warnings);

}  // namespace cp::color
