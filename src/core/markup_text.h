// Text bound for pages other tools show: HTML (check's index.html, bench's report.html), URLs in
// them, and Markdown (bench's report.md). Scene names come from file names and descriptions from
// scenes, so each is encoded for the place it goes: a scene named `javascript:alert(1)` must be
// a relative link, not a script; a description with `<img onerror=...>` or `](x)` must be text.
#pragma once

#include <string>
#include <string_view>

namespace tf {

// `text` with & < > " ' as character references, for element content and quoted attributes.
std::string htmlText(std::string_view text);

// A relative path as a URL: each byte but unreserved ones (RFC 3986: letters, digits, - . _ ~)
// and '/' percent-encoded, so no name can start a scheme ("javascript:" becomes
// "javascript%3A"). Put it through htmlText too inside an attribute.
std::string urlPath(std::string_view path);

// `text` as literal Markdown inline text (CommonMark): ASCII punctuation that could start markup
// or raw HTML is backslash-escaped, and line breaks and other control characters become spaces,
// so it cannot end a table cell or start a block.
std::string markdownText(std::string_view text);

}  // namespace tf
