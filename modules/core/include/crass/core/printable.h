#pragma once

#include <string>
#include <string_view>

namespace crass {

/// `text` safe to echo into a one-line message: control bytes (below 0x20, DEL), the
/// C1 controls (U+0080-U+009F) and bytes that are not valid UTF-8 become `\xNN`;
/// valid UTF-8 and backslashes are kept, so the function is idempotent.
///
/// Every message that repeats a string read from a file or the command line (a key,
/// a value, a stage name, a path) passes it through this, so a crafted file cannot
/// move the cursor, recolour the terminal or split the message into lines.
/// \code
/// throw ConfigError(where + ": unknown key '" + crass::printable(key) + "'");
/// \endcode
std::string
printable(std::string_view text);

} // namespace crass
