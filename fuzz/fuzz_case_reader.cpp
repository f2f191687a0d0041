// libFuzzer target: the case-file readers on arbitrary text: one parse checked against
// the case schema, then every part (the model, its [sweep] and [uncertainty], the DEM
// cushion, the DEM run and the 3D scene). Bad input must end in an InputError (file, line, key);
// anything else — a crash, a hang, a sanitizer report, another exception type (a key
// a reader asks for that the schema lacks is a std::logic_error) — is a finding.
#include "rockshed/input/case_file.hpp"
#include "rockshed/input/toml_reader.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

namespace {

template <class F> void expect_clear_error(F&& f) {
    try {
        f();
    } catch (const rockshed::input::InputError&) {
        // The expected outcome for bad input.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    namespace input = rockshed::input;
    expect_clear_error([&] {
        const input::CaseDocument doc = input::CaseDocument::from_string(text, "fuzz.toml");
        expect_clear_error([&] {
            (void)input::read_case_parts(doc, {.model = true, .sweep = true, .uncertainty = true});
        });
        expect_clear_error([&] { (void)input::read_case_parts(doc, {.dem_cushion = true}); });
        expect_clear_error([&] { (void)input::read_case_parts(doc, {.dem_run = true}); });
        expect_clear_error([&] { (void)input::read_case_parts(doc, {.dem3d = true}); });
    });
    return 0;
}
