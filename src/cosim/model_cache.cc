#include "cosim/model_cache.h"

#include <atomic>
#include <deque>
#include <fstream>
#include <mutex>
#include <sstream>

#include "cosim/simulation.h"

namespace ahcsim {
namespace {

struct Entry {
  std::string key;
  mjModel* full = nullptr;
  mjModel* physics = nullptr;  // == full when not stripped
};

struct Cache {
  std::mutex mutex;
  std::deque<Entry> entries;  // oldest first
  ~Cache() {
    for (Entry& e : entries) Delete(e);
  }
  static void Delete(Entry& e) {
    if (e.physics != e.full) mj_deleteModel(e.physics);
    mj_deleteModel(e.full);
  }
};

Cache& TheCache() {
  static Cache cache;
  return cache;
}

std::atomic<long> parses{0};

LoadedModels CopyOf(const Entry& e) {
  LoadedModels out;
  out.full = mj_copyModel(nullptr, e.full);
  out.stripped = e.physics != e.full;
  out.physics = out.stripped ? mj_copyModel(nullptr, e.physics) : out.full;
  return out;
}

}  // namespace

long ModelCacheParses() {
  return parses.load();
}

LoadedModels LoadModelsShared(const std::string& path, bool strip_visual) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const bool cacheable = in && text.str().find("file=") == std::string::npos;
  if (!cacheable) {
    ++parses;
    return LoadModels(path, strip_visual);
  }
  const std::string key = path + '\n' + (strip_visual ? '1' : '0') + '\n' + text.str();
  Cache& cache = TheCache();
  {
    const std::lock_guard<std::mutex> lock(cache.mutex);
    for (const Entry& e : cache.entries)
      if (e.key == key) return CopyOf(e);
  }
  ++parses;
  ClearMujocoWarning();
  const LoadedModels loaded = LoadModels(path, strip_visual);  // throws on a load error
  if (!LastMujocoWarning().empty()) return loaded;  // the caller refuses it, with the warning
  Entry e;
  e.key = key;
  e.full = mj_copyModel(nullptr, loaded.full);
  e.physics = loaded.stripped ? mj_copyModel(nullptr, loaded.physics) : e.full;
  const std::lock_guard<std::mutex> lock(cache.mutex);
  bool present = false;  // another thread may have loaded the same text meanwhile
  for (const Entry& other : cache.entries) present = present || other.key == key;
  if (present) {
    Cache::Delete(e);
  } else {
    cache.entries.push_back(std::move(e));
    if (cache.entries.size() > static_cast<std::size_t>(kModelCacheMaxEntries)) {
      Cache::Delete(cache.entries.front());
      cache.entries.pop_front();
    }
  }
  return loaded;
}

}  // namespace ahcsim
