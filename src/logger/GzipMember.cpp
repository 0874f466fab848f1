#include "GzipMember.h"

#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/device/array.hpp>
#include <boost/iostreams/device/back_inserter.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <stdexcept>

namespace io = boost::iostreams;

std::string gzipMember(std::string_view plain) {
  std::string out;
  try {
    io::filtering_ostream gz;
    gz.push(io::gzip_compressor(io::gzip_params(io::gzip::default_compression)));
    gz.push(io::back_inserter(out));
    gz.write(plain.data(), static_cast<std::streamsize>(plain.size()));
    gz.reset();  // closes the compressor: the rest of the deflate data and the trailer
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("gzip: ") + e.what());
  }
  return out;
}

std::optional<std::string> gunzip(std::string_view compressed, std::string& error) {
  std::string out;
  try {
    io::filtering_istream in;
    in.push(io::gzip_decompressor());
    in.push(io::array_source(compressed.data(), compressed.size()));
    io::copy(in, io::back_inserter(out));
  } catch (const std::exception& e) {
    error = std::string("not valid gzip: ") + e.what();
    return std::nullopt;
  }
  return out;
}
