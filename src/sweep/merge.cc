#include "sweep/merge.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include "io/atomic_file.h"
#include "sweep/case_result.h"

namespace ahcsim {

namespace fs = std::filesystem;

Manifest MergeSweepDirs(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw SweepError("merge: no sweep output folders given");
  std::vector<Manifest> manifests;
  for (const auto& dir : dirs) manifests.push_back(ReadManifest(dir));
  const std::string fingerprint = manifests.front().Fingerprint();
  for (std::size_t i = 1; i < dirs.size(); ++i)
    if (manifests[i].Fingerprint() != fingerprint)
      throw SweepError(ManifestPath(dirs[i]) + ": from another sweep than " +
                       ManifestPath(dirs.front()) + " (different cases or criterion)");

  std::error_code ec;
  fs::create_directories(CasesDir(out_dir), ec);
  if (ec) throw SweepError(out_dir + ": cannot create output folder: " + ec.message());
  Manifest merged = manifests.front();
  merged.shard = Shard{};
  std::size_t missing = 0;
  std::string first_missing;
  for (const auto& c : merged.cases) {
    const std::string target = CaseResultPath(out_dir, c.id);
    bool found = false;
    for (const auto& dir : dirs) {
      const std::string source = CaseResultPath(dir, c.id);
      const std::optional<CaseResult> r = ReadCaseResult(source);
      if (!r || r->id != c.id) continue;
      if (!(fs::exists(target, ec) && fs::equivalent(source, target, ec)))
        WriteCaseResult(target, *r);
      found = true;
      break;
    }
    if (!found && missing++ == 0) first_missing = c.id;
  }
  if (missing > 0)
    throw SweepError("merge: " + std::to_string(missing) + " of " +
                     std::to_string(merged.cases.size()) + " cases have no result in any input (" +
                     "first: " + first_missing + "); run the missing shards, then merge again");
  WriteManifest(out_dir, merged);
  return merged;
}

}  // namespace ahcsim
