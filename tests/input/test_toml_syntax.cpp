// TOML syntax errors in plain words, at file:line:column with the line's table and key
// (src/input/toml_syntax.cpp), through TomlDocument::from_string.
#include "rockshed/input/toml_reader.hpp"

#include <doctest/doctest.h>

#include <string>

namespace {

using rockshed::input::InputError;
using rockshed::input::TomlDocument;

std::string error_of(const std::string& text) {
    try {
        (void)TomlDocument::from_string(text, "s.toml");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

} // namespace

TEST_SUITE("input/toml_syntax") {
    TEST_CASE("a key or a table given twice names the line of the first") {
        CHECK(error_of("[block]\nmass = 1.0\nshape = \"flat\"\nmass = 2.0\n") ==
              "s.toml:4:8: [block] mass: the key is given twice in this table (first at line 2): "
              "keep one (TOML syntax)");
        CHECK(error_of("[block]\nmass = 1.0\n[impact]\nheight = 2.0\n[block]\nshape = \"x\"\n") ==
              "s.toml:5:1: [block]: the table is given twice (first at line 1): merge the two "
              "into one (TOML syntax)");
    }

    TEST_CASE("a value that is not TOML says how to write it") {
        CHECK(error_of("[block]\nmass =\n").find("s.toml:2:7: [block] mass: no value after '='") ==
              0);
        CHECK(error_of("[block]\nmass: 2.0\n") ==
              "s.toml:2:5: [block] mass: a key and its value are joined by '=' (key = value), "
              "not ':' (TOML syntax)");
        CHECK(error_of("[block]\nmass = 2,000\n")
                  .find("[block] mass: a number has no thousands separator") != std::string::npos);
        CHECK(error_of("[block]\nmass = 2000.0 kg\n")
                  .find("[block] mass: something follows the value on its line: a unit goes "
                        "inside the quotes with the number (mass = \"2 t\")") != std::string::npos);
        CHECK(error_of("[block]\nshape = \"flat\n").find("s.toml:2:") == 0);
        CHECK(error_of("[block]\nshape = \"flat\n")
                  .find("[block] shape: the string has no closing "
                        "quote on its line") != std::string::npos);
        CHECK(
            error_of("[block]\nmass = 1e400\n").find("[block] mass: the number is out of range") !=
            std::string::npos);
        CHECK(error_of("[block]\nwave speed = 98.3\n")
                  .find("[block] wave speed: after the key comes '=' (key = value); a key is one "
                        "word: write wave_speed") != std::string::npos);
        CHECK(error_of("[block]\nok = TRUE\n").find("true and false are written in lower case") !=
              std::string::npos);
    }

    TEST_CASE("a header without its bracket, a binary file") {
        CHECK(error_of("[block]\nmass = 1.0\n[impact\nheight = 2\n")
                  .find("s.toml:3:8: [impact]: the table header has no closing ']'") == 0);
        CHECK(error_of(std::string("\x7f"
                                   "ELF\x02\x01\x01\0\0\xff\xfe\n",
                                   12))
                  .find("the file is not UTF-8 text") != std::string::npos);
    }

    TEST_CASE("another parser text keeps its words without the parser's framing") {
        const std::string e = error_of("[block]\nmass = 1979-13-01\n");
        CHECK(e.find("s.toml:2:") == 0);
        CHECK(e.find("Error while parsing") == std::string::npos);
    }
}
