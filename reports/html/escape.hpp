#pragma once
// Escaping of text placed in HTML and SVG.

#include <string>
#include <string_view>

namespace dctsync::reports::html {

/// Returns `text` with & < > " ' replaced by character references, safe in elements and attributes.
std::string Escape(std::string_view text);

}  // namespace dctsync::reports::html
