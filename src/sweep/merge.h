// `ahcsim merge DIR...`: shard outputs of one sweep => one folder as an unsharded run writes it.
#pragma once

#include <string>
#include <vector>

#include "sweep/manifest.h"

namespace ahcsim {

// Reads DIR/sweep.json of every input (all must come from one sweep: the same fingerprint),
// copies each case's result into out_dir/cases (the first input that has it wins), writes
// out_dir/sweep.json as shard 1/1 and returns that manifest. Throws SweepError naming the folder
// for a folder that is not a sweep output, one from another sweep, or a case no input has.
Manifest MergeSweepDirs(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace ahcsim
