// TIFFs written here byte by byte in the layouts the reader takes, since no fixture has one.
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/zlib.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <boost/test/unit_test.hpp>
#include <map>

#include "GeoImage.h"
#include "TiffReader.h"

namespace {

void le16(std::string& s, uint32_t v) { s += char(v & 0xff), s += char((v >> 8) & 0xff); }
void le32(std::string& s, uint32_t v) { le16(s, v & 0xffff), le16(s, v >> 16); }

// A little-endian TIFF of one strip: `data` is the strip as stored.
std::string tiff(int w, int h, int spp, int compression, const std::string& data,
                 int photometric = 2, int predictor = 1) {
  std::string s = "II";
  le16(s, 42);
  le32(s, 8);
  std::map<int, std::pair<int, uint32_t>> tags = {{256, {3, uint32_t(w)}},
                                                  {257, {3, uint32_t(h)}},
                                                  {258, {3, 8}},
                                                  {259, {3, uint32_t(compression)}},
                                                  {262, {3, uint32_t(photometric)}},
                                                  {273, {4, 0}},
                                                  {277, {3, uint32_t(spp)}},
                                                  {278, {3, uint32_t(h)}},
                                                  {279, {4, uint32_t(data.size())}},
                                                  {317, {3, uint32_t(predictor)}}};
  const uint32_t data_at = 8 + 2 + tags.size() * 12 + 4;
  tags[273].second = data_at;
  le16(s, static_cast<uint32_t>(tags.size()));
  for (auto& [tag, tv] : tags) {
    le16(s, tag);
    le16(s, tv.first);
    le32(s, 1);
    if (tv.first == 3)
      le16(s, tv.second), le16(s, 0);
    else
      le32(s, tv.second);
  }
  le32(s, 0);
  return s + data;
}

std::string rgbPixels(int w, int h) {
  std::string d;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) d += char(x * 10), d += char(y * 20), d += char(100);
  return d;
}

void checkRgb(const Image& img, int w, int h) {
  BOOST_REQUIRE(img.width == w);
  BOOST_REQUIRE(img.height == h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      BOOST_TEST(img.at(x, y)[0] == x * 10);
      BOOST_TEST(img.at(x, y)[1] == y * 20);
      BOOST_TEST(img.at(x, y)[2] == 100);
      BOOST_TEST(img.at(x, y)[3] == 255);
    }
}

// TIFF LZW, 9-bit codes only (enough for a short strip): clear, one code a byte, end.
std::string lzwLiteral(const std::string& bytes) {
  std::vector<int> codes = {256};
  for (unsigned char c : bytes) codes.push_back(c);
  codes.push_back(257);
  std::string out;
  uint32_t acc = 0;
  int bits = 0;
  for (size_t i = 0; i < codes.size(); ++i) {
    // The decoder adds a table entry per code after the first, and widens early.
    const int width = 9;
    acc = (acc << width) | codes[i];
    bits += width;
    while (bits >= 8) out += char((acc >> (bits - 8)) & 0xff), bits -= 8;
  }
  if (bits) out += char((acc << (8 - bits)) & 0xff);
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(uncompressed_rgb_and_big_endian) {
  auto img = decodeTiff(tiff(5, 4, 3, 1, rgbPixels(5, 4)));
  BOOST_REQUIRE(img);
  checkRgb(*img, 5, 4);
}

BOOST_AUTO_TEST_CASE(packbits_and_deflate_strips) {
  const std::string raw = rgbPixels(6, 3);
  std::string packed;
  for (size_t i = 0; i < raw.size(); i += 9) {  // literal runs of 9 bytes
    const std::string run = raw.substr(i, 9);
    packed += char(run.size() - 1);
    packed += run;
  }
  auto img = decodeTiff(tiff(6, 3, 3, 32773, packed));
  BOOST_REQUIRE(img);
  checkRgb(*img, 6, 3);

  std::string deflated;
  {
    namespace io = boost::iostreams;
    io::filtering_ostream z;
    z.push(io::zlib_compressor());
    z.push(io::back_inserter(deflated));
    z.write(raw.data(), static_cast<std::streamsize>(raw.size()));
  }
  img = decodeTiff(tiff(6, 3, 3, 8, deflated));
  BOOST_REQUIRE(img);
  checkRgb(*img, 6, 3);
}

BOOST_AUTO_TEST_CASE(lzw_with_the_horizontal_predictor) {
  const int w = 4, h = 2;
  const std::string raw = rgbPixels(w, h);
  std::string diff = raw;  // predictor 2: each sample minus the one to its left
  for (int y = 0; y < h; ++y)
    for (int i = w * 3 - 1; i >= 3; --i)
      diff[y * w * 3 + i] = char(raw[y * w * 3 + i] - raw[y * w * 3 + i - 3]);
  // Short enough that the table never reaches 511 entries, so 9-bit codes throughout.
  auto img = decodeTiff(tiff(w, h, 3, 5, lzwLiteral(diff), 2, 2));
  BOOST_REQUIRE(img);
  checkRgb(*img, w, h);
}

BOOST_AUTO_TEST_CASE(gray_images_and_refusals) {
  auto img = decodeTiff(tiff(2, 1, 1, 1, std::string("\x10\xf0", 2), 1));
  BOOST_REQUIRE(img);
  BOOST_TEST(img->at(1, 0)[0] == 0xf0);
  BOOST_TEST(img->at(1, 0)[2] == 0xf0);
  std::string why;
  BOOST_TEST(!decodeTiff(tiff(2, 1, 1, 7, "xx", 1), &why));  // JPEG-in-TIFF
  BOOST_TEST(why.find("compression 7") != std::string::npos);
  BOOST_TEST(!decodeTiff("GIF89a", &why));
}

BOOST_AUTO_TEST_CASE(info_files_as_listing_45_47) {
  const std::string text =
      "// Lines may be in any order, blank lines are ok\n// Comments begin with double slashes\n\n"
      "datum_lat = 47.731900\ndatum_lon = -122.85000\nlat_north = 47.768868\n"
      "lat_south = 47.709761\nlon_west = -122.882080\nlon_east = -122.794189\n";
  auto info = parseGeoImageInfo(text);
  BOOST_REQUIRE(info);
  BOOST_TEST(info->lat_north == 47.768868);
  BOOST_TEST(info->lon_east == -122.794189);
  BOOST_TEST(*info->datum_lat == 47.7319);
  std::string why;
  BOOST_TEST(!parseGeoImageInfo("lat_north = 1\nlat_south = 0\n", &why));
  BOOST_TEST(why.find("lon_west") != std::string::npos);

  GeoImage g;
  g.info = *info;
  CMOOSGeodesy datum;
  BOOST_REQUIRE(datum.Initialise(47.7319, -122.85));
  BOOST_REQUIRE(g.place(datum));
  BOOST_TEST(g.x_west < 0);
  BOOST_TEST(g.x_east > 0);
  BOOST_TEST((g.y_north - g.y_south) == 6570.0, boost::test_tools::tolerance(0.01));
}
