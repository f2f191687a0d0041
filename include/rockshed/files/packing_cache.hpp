#pragma once
// Packing files and the packing cache: dem turns a packing into text and back
// (dem/packing.hpp), io reads and writes the files. A cache entry is
// `<cache_dir>/dem-packing-<key>.txt`, the key a hash of every parameter that changes
// the packing, the file format and the generator version (docs/dem.md "Cache").
#include "rockshed/dem/packing.hpp"

#include <string>

namespace rockshed::files {

/// Writes the packing file (docs/dem.md "Packing file") through write_file_atomically:
/// whole or not at all. Throws std::runtime_error naming the path.
void save_packing(const dem::Packing& packing, const std::string& path);

/// Reads a packing file. Throws ComputationError naming path:line on a malformed file
/// or one of another format version, and if the file cannot be read.
dem::Packing load_packing(const std::string& path);

/// The cache file of `params` in `cache_dir`.
std::string packing_cache_path(const std::string& cache_dir, const dem::PackingParams& params);

struct CachedPacking {
    dem::Packing packing;
    bool from_cache = false; ///< true: loaded, no generation
    std::string path;        ///< the cache file ("" without a cache)
};

/// Loads the cache file of `params` if it exists with the same parameters, else
/// generates the packing and saves it there (creating the directory). An unreadable
/// entry (truncated, another format version) is generated again and replaced. An
/// empty cache_dir disables caching.
CachedPacking load_or_generate_packing(const dem::PackingParams& params,
                                       const std::string& cache_dir,
                                       const dem::ProgressCallback& progress = {});

} // namespace rockshed::files
