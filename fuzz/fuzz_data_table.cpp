// libFuzzer target: the reference-data CSV reader (io/data_table.hpp) on arbitrary
// bytes, then every cell read as a number and the wave-speed points selected and
// fitted. Bad input must end in an InputError (file, line, column).
#include "rockshed/input/data_table.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    using rockshed::input::InputError;
    try {
        const auto table = rockshed::input::DataTable::parse(text, "fuzz.csv");
        for (std::size_t r = 0; r < table.size(); ++r)
            for (std::size_t c = 0; c < table.columns().size(); ++c) {
                (void)table.text(r, c);
                try {
                    (void)table.number(r, c);
                } catch (const InputError&) {
                }
            }
        for (const auto& material : rockshed::input::materials(table)) {
            for (const auto predictor :
                 {rockshed::input::DensityPredictor::Dr, rockshed::input::DensityPredictor::Dc}) {
                try {
                    (void)rockshed::input::fit_points(
                        rockshed::input::select_points(table, material, predictor));
                } catch (const InputError&) {
                }
            }
        }
    } catch (const InputError&) {
        // The expected outcome for bad input.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
    return 0;
}
