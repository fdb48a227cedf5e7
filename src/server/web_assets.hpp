#pragma once
/// \file web_assets.hpp
/// The page of `landsite serve` (web/), compiled into the executable by cmake/EmbedFiles.cmake.

#include <span>
#include <string_view>

namespace landsite::server {

/// One file of the page.
struct WebAsset {
  std::string_view path;          ///< URL path, "/index.html"
  std::string_view content_type;  ///< from the file's extension
  std::string_view bytes;         ///< the file as it is in web/
};

/// Every file of web/, in the order CMake lists them.
std::span<const WebAsset> web_assets() noexcept;

}  // namespace landsite::server
