#pragma once

#include <string>

namespace crass {

/// `crass stages`: every section and stage with its keys: type, default, range and
/// one line of documentation. Stage names stand alone on a line, key lines start with
/// four spaces.
std::string
parameterListing();

/// docs/parameters.md (`crass stages --markdown`): the same tables in Markdown, with
/// the paper's symbols, reference ranges and the library struct field of each key.
std::string
parameterMarkdown();

} // namespace crass
