// Comma-separated files as the project writes them: one record per line, no
// quoting (no field contains a comma), '#' lines for provenance. The DEM
// summary (dem/experiments/summary.hpp) and the figures' readers
// (missions/figures.hpp) split their lines here.
#pragma once

#include <string>
#include <vector>

namespace impact {

// The fields of one line; a trailing comma ends in an empty field, so that
// "a,b," has three fields like "a,b,c".
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace impact
