#include "TiffReader.h"

#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/device/array.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/zlib.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace {

struct Reader {
  const std::string& d;
  bool little = true;
  bool ok(size_t at, size_t n) const { return at + n <= d.size(); }
  uint32_t u16(size_t at) const {
    const auto b0 = uint8_t(d[at]), b1 = uint8_t(d[at + 1]);
    return little ? (b0 | (b1 << 8)) : ((b0 << 8) | b1);
  }
  uint32_t u32(size_t at) const {
    const uint32_t a = u16(at), b = u16(at + 2);
    return little ? (a | (b << 16)) : ((a << 16) | b);
  }
};

bool fail(std::string* why, const std::string& text) {
  if (why) *why = text;
  return false;
}

// Values of one IFD entry (SHORT or LONG, inline or at an offset).
std::vector<uint32_t> values(const Reader& r, size_t entry) {
  const uint32_t type = r.u16(entry + 2), count = r.u32(entry + 4);
  const size_t size = type == 3 ? 2 : type == 4 ? 4 : type == 1 ? 1 : 0;
  std::vector<uint32_t> out;
  if (!size || count > 10'000'000) return out;
  size_t at = size * count <= 4 ? entry + 8 : r.u32(entry + 8);
  if (!r.ok(at, size * count)) return out;
  out.reserve(count);
  for (uint32_t i = 0; i < count; ++i, at += size)
    out.push_back(size == 2 ? r.u16(at) : size == 4 ? r.u32(at) : uint8_t(r.d[at]));
  return out;
}

bool unpackBits(const std::string& in, std::string& out, size_t want) {
  size_t i = 0;
  while (i < in.size() && out.size() < want) {
    const int n = static_cast<signed char>(in[i++]);
    if (n >= 0) {
      if (i + n + 1 > in.size()) return false;
      out.append(in, i, n + 1);
      i += n + 1;
    } else if (n != -128) {
      if (i >= in.size()) return false;
      out.append(static_cast<size_t>(1 - n), in[i++]);
    }
  }
  return true;
}

// TIFF's LZW: MSB-first codes of 9-12 bits, 256 = clear, 257 = end, the code width grows one
// code early (the "early change" every TIFF writer uses).
bool unLzw(const std::string& in, std::string& out, size_t want) {
  std::vector<std::string> table;
  auto reset = [&] {
    table.assign(258, "");
    for (int i = 0; i < 256; ++i) table[i] = std::string(1, static_cast<char>(i));
  };
  reset();
  size_t bitpos = 0;
  int width = 9;
  auto next = [&]() -> int {
    if ((bitpos + width + 7) / 8 > in.size() + 1) return 257;
    uint32_t v = 0;
    for (int b = 0; b < width; ++b, ++bitpos) {
      const size_t byte = bitpos / 8;
      const int bit = byte < in.size() ? (uint8_t(in[byte]) >> (7 - bitpos % 8)) & 1 : 0;
      v = (v << 1) | bit;
    }
    return static_cast<int>(v);
  };
  std::string prev;
  while (out.size() < want) {
    const int code = next();
    if (code == 257) break;
    if (code == 256) {
      reset();
      width = 9;
      prev.clear();
      continue;
    }
    std::string entry;
    if (code < static_cast<int>(table.size()))
      entry = table[code];
    else if (code == static_cast<int>(table.size()) && !prev.empty())
      entry = prev + prev[0];
    else
      return false;
    out += entry;
    if (!prev.empty() && table.size() < 4096) table.push_back(prev + entry[0]);
    prev = entry;
    const size_t n = table.size() + 1;
    width = n >= 2048 ? 12 : n >= 1024 ? 11 : n >= 512 ? 10 : 9;
  }
  return true;
}

bool inflate(const std::string& in, std::string& out) {
  try {
    namespace io = boost::iostreams;
    io::filtering_istream z;
    z.push(io::zlib_decompressor());
    z.push(io::array_source(in.data(), in.size()));
    io::copy(z, io::back_inserter(out));
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::optional<Image> decodeTiff(const std::string& data, std::string* why) {
  if (data.size() < 8) return fail(why, "too short for a TIFF"), std::nullopt;
  Reader r{data};
  if (data.compare(0, 2, "II") == 0)
    r.little = true;
  else if (data.compare(0, 2, "MM") == 0)
    r.little = false;
  else
    return fail(why, "no TIFF byte-order mark"), std::nullopt;
  if (r.u16(2) != 42) return fail(why, "not a classic TIFF (BigTIFF?)"), std::nullopt;
  const size_t ifd = r.u32(4);
  if (!r.ok(ifd, 2)) return fail(why, "bad IFD offset"), std::nullopt;
  const uint32_t n = r.u16(ifd);
  if (!r.ok(ifd + 2, n * 12)) return fail(why, "truncated IFD"), std::nullopt;
  std::map<uint32_t, std::vector<uint32_t>> tags;
  for (uint32_t i = 0; i < n; ++i) {
    const size_t e = ifd + 2 + i * 12;
    tags[r.u16(e)] = values(r, e);
  }
  auto one = [&](uint32_t tag, uint32_t def) {
    auto it = tags.find(tag);
    return it == tags.end() || it->second.empty() ? def : it->second[0];
  };
  const int width = static_cast<int>(one(256, 0)), height = static_cast<int>(one(257, 0));
  const uint32_t spp = one(277, 1), compression = one(259, 1), photometric = one(262, 2);
  const uint32_t predictor = one(317, 1), planar = one(284, 1);
  if (width <= 0 || height <= 0 || width > 30000 || height > 30000)
    return fail(why, "bad image size"), std::nullopt;
  for (uint32_t b : tags.count(258) ? tags[258] : std::vector<uint32_t>{8})
    if (b != 8) return fail(why, "only 8-bit samples are read"), std::nullopt;
  if (planar != 1) return fail(why, "planar TIFF is not read"), std::nullopt;
  if (compression != 1 && compression != 5 && compression != 8 && compression != 32946 &&
      compression != 32773)
    return fail(why, "compression " + std::to_string(compression) + " is not read"), std::nullopt;
  if (!(photometric <= 3)) return fail(why, "unsupported photometric"), std::nullopt;

  // Strips are tiles as wide as the image.
  const bool tiled = tags.count(322) && tags.count(324);
  const int tw = tiled ? static_cast<int>(one(322, 0)) : width;
  const int th = tiled ? static_cast<int>(one(323, 0)) : static_cast<int>(one(278, height));
  const std::vector<uint32_t> offsets = tiled ? tags[324] : tags[273];
  const std::vector<uint32_t> counts = tiled ? tags[325] : tags[279];
  if (tw <= 0 || th <= 0 || offsets.empty() || offsets.size() != counts.size())
    return fail(why, "no strip or tile layout"), std::nullopt;
  const int across = (width + tw - 1) / tw;
  const std::vector<uint32_t> cmap = tags.count(320) ? tags[320] : std::vector<uint32_t>{};
  if (photometric == 3 && cmap.size() < 768)
    return fail(why, "palette without a colormap"), std::nullopt;

  Image img(width, height);
  const size_t piece_bytes = static_cast<size_t>(tw) * th * spp;
  for (size_t p = 0; p < offsets.size(); ++p) {
    if (!r.ok(offsets[p], counts[p])) return fail(why, "strip past the end"), std::nullopt;
    const std::string in = data.substr(offsets[p], counts[p]);
    std::string raw;
    bool good = true;
    if (compression == 1)
      raw = in;
    else if (compression == 32773)
      good = unpackBits(in, raw, piece_bytes);
    else if (compression == 5)
      good = unLzw(in, raw, piece_bytes);
    else
      good = inflate(in, raw);
    if (!good) return fail(why, "corrupt compressed data"), std::nullopt;
    raw.resize(piece_bytes, '\0');
    if (predictor == 2)
      for (int y = 0; y < th; ++y)
        for (size_t i = spp; i < static_cast<size_t>(tw) * spp; ++i)
          raw[y * tw * spp + i] =
              static_cast<char>(raw[y * tw * spp + i] + raw[y * tw * spp + i - spp]);
    const int x0 = static_cast<int>(p % across) * tw, y0 = static_cast<int>(p / across) * th;
    for (int y = 0; y < th && y0 + y < height; ++y)
      for (int x = 0; x < tw && x0 + x < width; ++x) {
        const uint8_t* s = reinterpret_cast<const uint8_t*>(raw.data()) + (y * tw + x) * spp;
        uint8_t* o = img.at(x0 + x, y0 + y);
        if (photometric == 3) {
          for (int c = 0; c < 3; ++c) o[c] = static_cast<uint8_t>(cmap[c * 256 + s[0]] >> 8);
          o[3] = 255;
        } else if (photometric <= 1) {
          const uint8_t g = photometric == 0 ? 255 - s[0] : s[0];
          o[0] = o[1] = o[2] = g;
          o[3] = spp >= 2 ? s[1] : 255;
        } else {
          o[0] = s[0];
          o[1] = spp > 1 ? s[1] : s[0];
          o[2] = spp > 2 ? s[2] : s[0];
          o[3] = spp > 3 ? s[3] : 255;
        }
      }
  }
  return img;
}

std::optional<Image> readTiffFile(const std::string& path, std::string* why) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (why) *why = "cannot open " + path;
    return std::nullopt;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return decodeTiff(ss.str(), why);
}
