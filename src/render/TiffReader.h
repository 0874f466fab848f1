// Baseline TIFF images (the viewer's `tiff_file` backgrounds) without libtiff: the first
// image of the file, 8 bits per sample, chunky, gray / RGB / RGBA / palette, in strips or
// tiles, uncompressed, PackBits, LZW (with or without the horizontal predictor) or Deflate.
// That covers what ImageMagick's `convert x.jpg x.tif` and GDAL write; anything else is
// refused with the reason (16-bit samples, JPEG-in-TIFF, planar, CCITT).
#pragma once

#include <optional>
#include <string>

#include "Image.h"

std::optional<Image> decodeTiff(const std::string& data, std::string* why = nullptr);
std::optional<Image> readTiffFile(const std::string& path, std::string* why = nullptr);
