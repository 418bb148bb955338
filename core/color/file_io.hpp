// File helpers shared by the color CLI subcommands: reading photos and label
// masks, parsing class lists, guarding outputs. All failures are InputError
// naming the file (CLI exit code 2).
#pragma once

#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cp::color {

// Any 8-bit image OpenCV can decode, returned as BGR (grey/BGRA converted).
cv::Mat readImageBgr(const std::string& path);

// Single-channel 8-bit label mask of the given size (a 3-channel mask is
// accepted only if all channels are equal).
cv::Mat readLabelMask(const std::string& path, cv::Size expected);

// The class name that means label 0: pixels that should stay unlabelled (score)
// or negative samples (learn-regions). "background" is read as a synonym.
constexpr const char* kUnknownClass = "unknown";
bool isUnknownClassName(const std::string& name);

// "1=white,2=green,4=white" -> {1:"white", 2:"green", 4:"white"}. Values 1..255
// (0 is the masks' "not labelled" and is refused), each value once; several
// values may name one color (field lines and goal posts are both white).
// "unknown"/"background" come back as kUnknownClass; other names must pass
// checkColorName.
std::map<int, std::string> parseClassList(const std::string& spec, const std::string& what);

// Refuses to overwrite an existing file unless force, and anything but a
// regular file even with force; also checks the directory exists.
void checkOutputPath(const std::string& path, bool force);

// The one image encoder/writer (util has no OpenCV, so it lives here): checks
// imencode's result and throws InputError naming `what` / `path` on failure.
std::vector<uint8_t> encodeImage(const cv::Mat& image, const std::string& ext, const std::string& what);
// Encodes by extension (.png, .jpg, ...; none = .png) and writes atomically.
void writeImageFile(const std::string& path, const cv::Mat& image);

}  // namespace cp::color
