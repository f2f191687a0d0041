// libFuzzer target: the case-file reader (the case, its [sweep] and [uncertainty]
// tables, and the [dem] table) on arbitrary text. Bad input must end in an InputError
// (file, line, key); anything else — a crash, a hang, a sanitizer report, another
// exception type — is a finding.
#include "rockshed/io/dem_case.hpp"
#include "rockshed/io/study.hpp"
#include "rockshed/io/toml_reader.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

namespace {

template <class F> void expect_clear_error(F&& f) {
    try {
        f();
    } catch (const rockshed::io::InputError&) {
        // The expected outcome for bad input.
    } catch (const std::exception& e) {
        std::fprintf(stderr, "not an InputError: %s\n", e.what());
        std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    expect_clear_error([&] { (void)rockshed::io::read_study_string(text, "fuzz.toml"); });
    expect_clear_error([&] { (void)rockshed::io::read_dem_case_string(text, "fuzz.toml"); });
    return 0;
}
