// The files the viewers' pages are made of, compiled into the program (no CDN, nothing read
// from disk at run time): src/web/assets/*, turned into PageAssets.cpp by EmbedAssets.cmake.
#pragma once

#include <string>
#include <string_view>

struct PageAsset {
  std::string_view path;  // "/viewer.js"
  std::string_view content_type;
  std::string_view body;
};

// Nothing for an unknown path; "/" is "/index.html".
const PageAsset* findPageAsset(const std::string& path);
