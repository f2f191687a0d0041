// Placeholder translation unit until the DEM engine lands (issue 4).
namespace rockshed::dem {} // namespace rockshed::dem
