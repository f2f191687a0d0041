#include "rockshed/files/packing_cache.hpp"

#include "rockshed/core/error.hpp"
#include "rockshed/files/output_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace rockshed::files {

void save_packing(const dem::Packing& packing, const std::string& path) {
    write_file_atomically(path, dem::packing_to_text(packing), "packing cache");
}

dem::Packing load_packing(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw ComputationError("cannot read packing file " + path +
                               (std::filesystem::exists(path, ec) ? ": not a regular file" : ""));
    std::ifstream f(path, std::ios::binary);
    std::ostringstream text;
    text << f.rdbuf();
    if (!f)
        throw ComputationError("cannot read packing file " + path);
    return dem::packing_from_text(text.str(), path);
}

std::string packing_cache_path(const std::string& cache_dir, const dem::PackingParams& params) {
    return (std::filesystem::path(cache_dir) / ("dem-packing-" + dem::packing_key(params) + ".txt"))
        .string();
}

CachedPacking load_or_generate_packing(const dem::PackingParams& params,
                                       const std::string& cache_dir,
                                       const dem::ProgressCallback& progress) {
    CachedPacking out;
    if (cache_dir.empty()) {
        out.packing = dem::generate_packing(params, progress);
        return out;
    }
    dem::validate(params);
    out.path = packing_cache_path(cache_dir, params);
    if (std::filesystem::exists(out.path)) {
        try {
            dem::Packing pk = load_packing(out.path);
            dem::require_settled(pk.report, pk.params); // an entry never settled is made again
            if (dem::packing_key_text(pk.params) == dem::packing_key_text(params)) {
                out.packing = std::move(pk);
                out.from_cache = true;
                register_input(out.path, "the packing cache entry");
                return out;
            }
        } catch (const ComputationError&) {
            // An unreadable cache entry (truncated, another format) is generated again
            // and replaced: the cache is never the only copy of anything.
        }
    }
    out.packing = dem::generate_packing(params, progress);
    // The folder and the entry in one set: an entry refused (at the path of another output
    // of the command) leaves no folder either.
    OutputSet entry;
    entry.add_folder(cache_dir, "packing cache");
    entry.add(out.path, dem::packing_to_text(out.packing), "packing cache");
    entry.commit();
    return out;
}

} // namespace rockshed::files
