#include "PngCodec.h"

#include <array>
#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/device/array.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/zlib.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <cstdlib>

namespace io = boost::iostreams;

namespace {

const std::array<uint32_t, 256>& crcTable() {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  return table;
}

void put32(std::string& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out += static_cast<char>((v >> s) & 0xff);
}

uint32_t get32(const std::string& s, size_t at) {
  return (uint32_t(uint8_t(s[at])) << 24) | (uint32_t(uint8_t(s[at + 1])) << 16) |
         (uint32_t(uint8_t(s[at + 2])) << 8) | uint32_t(uint8_t(s[at + 3]));
}

void chunk(std::string& out, const char* type, const std::string& body) {
  put32(out, static_cast<uint32_t>(body.size()));
  const std::string typed = std::string(type, 4) + body;
  out += typed;
  put32(out, crc32Of(typed));
}

const char kSignature[] = "\x89PNG\r\n\x1a\n";

}  // namespace

uint32_t crc32Of(const std::string& data, uint32_t crc) {
  crc = ~crc;
  for (unsigned char c : data) crc = crcTable()[(crc ^ c) & 0xff] ^ (crc >> 8);
  return ~crc;
}

std::string encodePng(const Image& image, int level) {
  std::string raw;
  const size_t row = static_cast<size_t>(image.width) * 4;
  raw.reserve((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    raw += '\0';  // filter type 0 (none)
    raw.append(reinterpret_cast<const char*>(image.rgba.data() + y * row), row);
  }
  std::string deflated;
  {
    io::filtering_ostream z;
    z.push(io::zlib_compressor(io::zlib_params(level)));
    z.push(io::back_inserter(deflated));
    z.write(raw.data(), static_cast<std::streamsize>(raw.size()));
  }
  std::string png(kSignature, 8);
  std::string ihdr;
  put32(ihdr, static_cast<uint32_t>(image.width));
  put32(ihdr, static_cast<uint32_t>(image.height));
  ihdr += std::string("\x08\x06\x00\x00\x00", 5);  // 8 bits, RGBA, deflate, filter 0, no interlace
  chunk(png, "IHDR", ihdr);
  chunk(png, "IDAT", deflated);
  chunk(png, "IEND", "");
  return png;
}

std::optional<Image> decodePng(const std::string& data) {
  if (data.size() < 8 || data.compare(0, 8, std::string(kSignature, 8)) != 0) return std::nullopt;
  size_t at = 8;
  int width = 0, height = 0, channels = 0;
  std::string idat;
  while (at + 12 <= data.size()) {
    const uint32_t len = get32(data, at);
    if (at + 12 + len > data.size()) return std::nullopt;
    const std::string type = data.substr(at + 4, 4);
    const std::string body = data.substr(at + 8, len);
    if (crc32Of(type + body) != get32(data, at + 8 + len)) return std::nullopt;
    if (type == "IHDR") {
      if (len != 13) return std::nullopt;
      width = static_cast<int>(get32(body, 0));
      height = static_cast<int>(get32(body, 4));
      if (body[8] != 8 || body[12] != 0) return std::nullopt;
      channels = body[9] == 6 ? 4 : body[9] == 2 ? 3 : 0;
      if (!channels) return std::nullopt;
    } else if (type == "IDAT") {
      idat += body;
    } else if (type == "IEND") {
      break;
    }
    at += 12 + len;
  }
  if (width <= 0 || height <= 0 || width > 20000 || height > 20000) return std::nullopt;
  std::string raw;
  try {
    io::filtering_istream z;
    z.push(io::zlib_decompressor());
    z.push(io::array_source(idat.data(), idat.size()));
    io::copy(z, io::back_inserter(raw));
  } catch (const std::exception&) {
    return std::nullopt;
  }
  const size_t stride = static_cast<size_t>(width) * channels;
  if (raw.size() < (stride + 1) * height) return std::nullopt;
  Image img(width, height);
  std::string prev(stride, '\0'), cur(stride, '\0');
  for (int y = 0; y < height; ++y) {
    const size_t base = y * (stride + 1);
    const int filter = static_cast<uint8_t>(raw[base]);
    for (size_t i = 0; i < stride; ++i) {
      const int x = static_cast<uint8_t>(raw[base + 1 + i]);
      const int a = i >= size_t(channels) ? static_cast<uint8_t>(cur[i - channels]) : 0;
      const int b = static_cast<uint8_t>(prev[i]);
      const int c = i >= size_t(channels) ? static_cast<uint8_t>(prev[i - channels]) : 0;
      int v = x;
      if (filter == 1)
        v = x + a;
      else if (filter == 2)
        v = x + b;
      else if (filter == 3)
        v = x + (a + b) / 2;
      else if (filter == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        v = x + ((pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c));
      }
      cur[i] = static_cast<char>(v & 0xff);
    }
    for (int px = 0; px < width; ++px) {
      uint8_t* o = img.at(px, y);
      for (int ch = 0; ch < 4; ++ch)
        o[ch] = ch < channels ? static_cast<uint8_t>(cur[px * channels + ch]) : 255;
    }
    std::swap(prev, cur);
  }
  return img;
}
