#pragma once

// crass-quality: the picture of a scan's hardest filled cavity (issue 10), drawn by
// crass-view, and the shell quoting the benchmark's commands share.

#include "crass_quality_match.h"

#include <crass/assess/assessment.h>
#include <crass/filters/cavity.h>

#include <string>
#include <vector>

namespace crass::quality {

/// `s` in single quotes for the shell.
std::string
shellQuote(const std::string& s);

/// The programs that draw, where the pictures go, the threads of the fill.
struct PictureTools {
  std::string crass, viewer, directory;
  unsigned threads = 2;
};

/// A drawn cavity: the PNG's file name in PictureTools::directory (empty when none was
/// drawn) and what it shows, or why there is none.
struct Picture {
  std::string file, caption;
};

/// The cut cavity (`a`'s, whose ids are `ids`) with the largest mean shape error among
/// those crass filled, found as loop `match.loops_of` of `loops`: named with its numbers
/// and, when `draw`, drawn. `crass fill` writes the filled cloud, its maps and report
/// under `work` (the in-process fill of the benchmark writes nothing), and the viewer
/// (under xvfb-run without a display) looks at the cavity along its normal, the patch
/// over the cut-away truth (`truth_path`).
Picture
drawHardest(const std::string& name,
            const std::string& cut_path,
            const std::string& truth_path,
            const std::string& work,
            const Assessment& a,
            const std::vector<int>& ids,
            const MatchResult& match,
            const std::vector<Cavity>& loops,
            const PictureTools& tools,
            bool draw);

} // namespace crass::quality
