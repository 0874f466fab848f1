// PNG files without libpng (docs/DEPENDENCIES §2f): RGBA, 8 bits, filter 0, the image data
// deflated by the zlib inside Boost.Iostreams, CRC-32 per chunk computed here. The reader
// takes what the writer writes (and any 8-bit RGB/RGBA PNG with the five filters), which is
// enough for tests to look at rendered pixels and for the page's background images.
#pragma once

#include <optional>
#include <string>

#include "Image.h"

std::string encodePng(const Image& image, int level = 6);
// Nothing for data that is no 8-bit RGB/RGBA non-interlaced PNG or fails its CRCs.
std::optional<Image> decodePng(const std::string& data);
uint32_t crc32Of(const std::string& data, uint32_t crc = 0);
