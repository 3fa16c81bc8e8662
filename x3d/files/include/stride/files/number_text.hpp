#pragma once
// Numbers as text, the one way the file-format side (stride::world, the stride command) writes them into
// files and messages: an std::ostringstream in the classic locale, so the bytes are those of printf's "%.Nf"
// and "%.Ng" whatever the user's locale, and no hand-sized buffer can truncate a message. And strings as
// JSON string literals (the plan's JSON, the web pages' scripts).

#include <string>
#include <string_view>

namespace stride::files {

// `decimals` digits after the point, as "%.*f": fixed(0.125, 2) == "0.12" (round half to even).
std::string fixed(double value, int decimals);
// At most `significant` significant digits, trailing zeros dropped, as "%.*g": general(0.65) == "0.65",
// general(1e-7) == "1e-07".
std::string general(double value, int significant = 6);

// `text` as a JSON string literal, quotes included, which is also a JavaScript one: '"' and '\\' escaped,
// control characters (below 0x20) as \u00XX, every other byte as it is (UTF-8 passes through).
std::string json_string(std::string_view text);

}  // namespace stride::files
