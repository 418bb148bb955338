#include "chromaplan/color/ssl_lut_io.hpp"

#include <array>
#include <cstdio>

#include "chromaplan/color/color_formats.hpp"
#include "chromaplan/color/table_pass.hpp"
#include "chromaplan/util/errors.hpp"

namespace cp::color {

namespace {

constexpr const char* kB64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr const char* kBlobName = "LUT Data";

std::string base64(const std::vector<uint8_t>& in) {
  std::string out;
  size_t groups = 0;
  for (size_t i = 0; i < in.size(); i += 3) {
    const uint32_t b0 = in[i], b1 = i + 1 < in.size() ? in[i + 1] : 0, b2 = i + 2 < in.size() ? in[i + 2] : 0;
    const uint32_t v = b0 << 16 | b1 << 8 | b2;
    out += kB64[v >> 18];
    out += kB64[(v >> 12) & 63];
    out += i + 1 < in.size() ? kB64[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? kB64[v & 63] : '=';
    if (++groups % 18 == 0) out += '\n';  // 72 characters a line, as SSL-Vision writes
  }
  return out;
}

std::vector<uint8_t> unbase64(const std::string& s, size_t begin, size_t end, const std::string& source) {
  std::array<int, 256> val;
  val.fill(-1);
  for (int i = 0; i < 64; ++i) val[static_cast<unsigned char>(kB64[i])] = i;
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  size_t pad = 0;
  for (size_t i = begin; i < end; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c == '=') {
      ++pad;
      continue;
    }
    if (val[c] < 0 || pad > 0)
      throw InputError(source + ": byte " + std::to_string(i) + ": '" + std::string(1, static_cast<char>(c)) +
                       "' is not base64 (in the LUT Data blob)");
    acc = (acc << 6) | static_cast<uint32_t>(val[c]);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>((acc >> bits) & 0xff));
    }
  }
  if (pad > 2) throw InputError(source + ": malformed base64 padding in the LUT Data blob");
  return out;
}

// Attribute value of an XML start tag [tag, tagEnd); empty if absent.
std::string attribute(const std::string& xml, size_t tag, size_t tagEnd, const std::string& name) {
  for (size_t p = xml.find(name + "=", tag); p != std::string::npos && p < tagEnd; p = xml.find(name + "=", p + 1)) {
    if (p > 0 && xml[p - 1] != ' ' && xml[p - 1] != '\t' && xml[p - 1] != '\n') continue;
    const char q = xml[p + name.size() + 1];
    if (q != '"' && q != '\'') continue;
    const size_t e = xml.find(q, p + name.size() + 2);
    if (e == std::string::npos || e > tagEnd) return "";
    return xml.substr(p + name.size() + 2, e - (p + name.size() + 2));
  }
  return "";
}

}  // namespace

const std::vector<std::string>& sslChannelNames() {
  static const std::vector<std::string> names = {"<Clear>", "Field Green", "Orange", "Yellow", "Blue",
                                                 "Pink",    "Cyan",        "Green",  "White",  "Black"};
  return names;
}

int sslChannelNumber(const std::string& name) {
  static const std::array<std::pair<const char*, int>, 11> table = {{{"clear", 0},
                                                                     {"fieldgreen", 1},
                                                                     {"green", 1},
                                                                     {"orange", 2},
                                                                     {"yellow", 3},
                                                                     {"blue", 4},
                                                                     {"pink", 5},
                                                                     {"cyan", 6},
                                                                     {"teamgreen", 7},
                                                                     {"white", 8},
                                                                     {"black", 9}}};
  const std::string key = nameKey(name);
  for (const auto& [n, v] : table)
    if (key == n) return v;
  return -1;
}

std::vector<uint8_t> encodeSslLut(const MapBundle& b, const std::vector<uint8_t>& channelOf) {
  std::vector<uint8_t> lut(kSslLutBytes, 0);
  for (int y4 = 0; y4 < 16; ++y4)
    for (int u6 = 0; u6 < 64; ++u6)
      for (int v6 = 0; v6 < 64; ++v6) {
        std::array<int, 256> votes{};
        for (int dy = 0; dy < 8; ++dy)
          for (int du = 0; du < 2; ++du)
            for (int dv = 0; dv < 2; ++dv) ++votes[channelOf[b.map.cell(8 * y4 + dy, 2 * u6 + du, 2 * v6 + dv)]];
        int best = 0, bestVotes = -1;
        bool tie = false;
        for (int ch = 0; ch < kSslChannels; ++ch) {
          if (votes[ch] > bestVotes)
            best = ch, bestVotes = votes[ch], tie = false;
          else if (votes[ch] == bestVotes)
            tie = true;
        }
        lut[static_cast<size_t>(y4) << 12 | static_cast<size_t>(u6) << 6 | static_cast<size_t>(v6)] =
            static_cast<uint8_t>(tie ? 0 : best);
      }
  return lut;
}

std::string sslLutXml(const std::vector<uint8_t>& lut, YcbcrConvention convention) {
  std::string channels;
  for (int ch = 0; ch < kSslChannels; ++ch)
    channels += (ch ? ", " : "") + std::to_string(ch) + " " + (ch ? sslChannelNames()[ch] : std::string("Clear"));
  return "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n"
         "<!-- chromaplan color map as SSL-Vision YUVLUT(4,6,6), index (Y>>4)<<12 | (U>>2)<<6 | V>>2; " +
         rangeComment(convention) + "; channels: " + channels + " -->\n<VarXML>\n  <Var name=\"" + kBlobName +
         "\" type=\"blob\">\n" + base64(lut) + "\n  </Var>\n</VarXML>\n";
}

MapBundle decodeSslLutXml(const std::string& xml, const std::string& source, std::vector<std::string>* warnings) {
  if (xml.find("<VarXML") == std::string::npos) throw InputError(source + ": no <VarXML> root element");
  size_t open = std::string::npos, tagEnd = 0;
  for (size_t p = xml.find("<Var "); p != std::string::npos; p = xml.find("<Var ", p + 1)) {
    const size_t e = xml.find('>', p);
    if (e == std::string::npos) break;
    if (attribute(xml, p, e, "name") == kBlobName) {
      if (attribute(xml, p, e, "type") != "blob")
        throw InputError(source + ": <Var name=\"LUT Data\"> is not of type \"blob\"");
      open = p, tagEnd = e;
      break;
    }
  }
  if (open == std::string::npos) throw InputError(source + ": no <Var name=\"LUT Data\" type=\"blob\"> element");
  const size_t close = xml.find("</Var>", tagEnd);
  if (close == std::string::npos || xml[tagEnd - 1] == '/')
    throw InputError(source + ": the LUT Data element has no content or no </Var>");
  const std::vector<uint8_t> lut = unbase64(xml, tagEnd + 1, close, source);
  if (lut.size() != kSslLutBytes)
    throw InputError(source + ": the LUT Data blob holds " + std::to_string(lut.size()) +
                     " bytes; a YUVLUT(4,6,6) has 131072");
  for (size_t i = 0; i < kSslLutCells; ++i)
    if (lut[i] >= kSslChannels)
      throw InputError(source + ": LUT entry " + std::to_string(i) + " is channel " + std::to_string(lut[i]) +
                       " (RoboCup channels are 0..9)");
  for (size_t i = kSslLutCells; i < kSslLutBytes; ++i)
    if (lut[i] != 0 && warnings) {
      warnings->push_back(source + ": bytes 65536.. of the blob are not 0; SSL-Vision never reads them");
      break;
    }
  MapBundle b;
  if (xml.find("ycbcr-bt601-limited") != std::string::npos) b.set.convention = YcbcrConvention::kBt601Limited;
  for (const char* n : {"field_green", "orange", "yellow", "blue", "pink", "cyan", "team_green", "white", "black"})
    b.set.add(n, defaultDisplayColor(n));
  for (int iy = 0; iy < ColorMap::kSide; ++iy)
    for (int icb = 0; icb < ColorMap::kSide; ++icb)
      for (int icr = 0; icr < ColorMap::kSide; ++icr)
        b.map.cell(iy, icb, icr) = lut[static_cast<size_t>(iy >> 3) << 12 | static_cast<size_t>(icb >> 1) << 6 |
                                       static_cast<size_t>(icr >> 1)];
  return b;
}

ColorFormat sslLutFormat() {
  ColorFormat f;
  f.name = "ssl-lut";
  f.runFile = "robocup-ssl-cam-0-lut-yuv.xml";
  f.summary = "SSL-Vision YUVLUT(4,6,6) settings file (<camera>-lut-yuv.xml); colors mapped by name to its channels";
  f.exportOptions = {
      {"ssl-channels", "NAME=K,...", "SSL channel K (0..9) for our color NAME, overriding the names"},
      {"ssl-unmapped", "error|clear", "learnt colors without a channel: fail (default) or write 0 Clear"}};
  f.runOptions = {{"ssl-unmapped", "clear"}};
  f.encode = [](const MapBundle& b, const FormatOptions& o) {
    const bool clear = optionChoice(o, "ssl-unmapped", {"error", "clear"}) == "clear";
    std::vector<uint8_t> channelOf(256, 0);
    std::vector<int> given(b.set.size() + 1, -1);
    for (const std::string& item : optionList(o, "ssl-channels")) {
      const size_t eq = item.rfind('=');
      const std::string k = eq == std::string::npos ? "" : item.substr(eq + 1);
      if (k.size() != 1 || k[0] < '0' || k[0] > '9')
        throw InputError("--ssl-channels: '" + item + "' is not NAME=K with K 0..9");
      const Label l = b.set.find(item.substr(0, eq));
      if (l == 0) throw InputError("--ssl-channels: the map has no color '" + item.substr(0, eq) + "'");
      given[l] = k[0] - '0';
    }
    Encoded out;
    const std::vector<size_t> cells = labelCellCounts(b.map);
    for (size_t l = 1; l <= b.set.size(); ++l) {
      const std::string& name = b.set.at(static_cast<Label>(l)).name;
      const int ch = given[l] >= 0 ? given[l] : sslChannelNumber(name);
      if (ch < 0 && cells[l] > 0) {
        if (!clear)
          throw InputError("color '" + name + "' has no SSL-Vision channel; use --ssl-channels " + name +
                           "=K or --ssl-unmapped clear");
        out.notes.push_back("'" + name + "' has no SSL-Vision channel and is written as 0 Clear");
      }
      channelOf[l] = static_cast<uint8_t>(ch < 0 ? 0 : ch);
    }
    const std::string xml = sslLutXml(encodeSslLut(b, channelOf), b.set.convention);
    out.bytes.assign(xml.begin(), xml.end());
    return out;
  };
  f.decode = [](const std::vector<uint8_t>& bytes, const std::string& source, const FormatOptions&) {
    Decoded d;
    d.bundle = decodeSslLutXml(std::string(bytes.begin(), bytes.end()), source, &d.warnings);
    return d;
  };
  return f;
}

}  // namespace cp::color
