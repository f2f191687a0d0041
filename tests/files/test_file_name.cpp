#include "rockshed/files/file_name.hpp"

#include <doctest/doctest.h>

#include <string>

TEST_SUITE("files/file_name") {
    using rockshed::files::printable;

    TEST_CASE("control characters are written as \\xNN, one line of text") {
        CHECK(printable(std::string("a\nb.toml")) == "a\\x0ab.toml");
        CHECK(printable(std::string("\x1b[31mred.toml")) == "\\x1b[31mred.toml");
        CHECK(printable(std::string("tab\there\r\x7f")) == "tab\\x09here\\x0d\\x7f");
        CHECK(printable(std::string("nul\0end", 7)) == "nul\\x00end");
    }

    TEST_CASE("every other byte stays: spaces, UTF-8, backslashes") {
        const std::string plain = "cases/Böschung 5 t (Vσ).toml \\x";
        CHECK(printable(plain) == plain);
        CHECK(printable("") == "");
    }
}
