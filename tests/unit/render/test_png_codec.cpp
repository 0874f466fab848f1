#include <boost/test/unit_test.hpp>

#include "PngCodec.h"

BOOST_AUTO_TEST_CASE(crc32_of_known_strings) {
  BOOST_TEST(crc32Of("IEND") == 0xae426082u);  // every PNG's last four bytes
  BOOST_TEST(crc32Of("123456789") == 0xcbf43926u);
}

BOOST_AUTO_TEST_CASE(an_image_round_trips_through_png) {
  Image img(37, 21);
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = static_cast<uint8_t>(x * 7), p[1] = static_cast<uint8_t>(y * 11), p[2] = 200,
      p[3] = 255;
    }
  const std::string png = encodePng(img);
  BOOST_TEST(png.substr(1, 3) == "PNG");
  BOOST_TEST(png.substr(png.size() - 8, 4) == "IEND");
  auto back = decodePng(png);
  BOOST_REQUIRE(back);
  BOOST_TEST(back->width == 37);
  BOOST_TEST(back->height == 21);
  BOOST_TEST((back->rgba == img.rgba));
  // Deflate does its work on a flat picture.
  Image flat(400, 300);
  BOOST_TEST(encodePng(flat).size() < 5000u);
}

BOOST_AUTO_TEST_CASE(a_corrupt_png_is_refused) {
  std::string png = encodePng(Image(4, 4));
  png[40] ^= 0x55;  // inside IDAT: its CRC no longer matches
  BOOST_TEST(!decodePng(png));
  BOOST_TEST(!decodePng("not a png"));
}
