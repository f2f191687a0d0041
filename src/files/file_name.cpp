#include "rockshed/files/file_name.hpp"

#include <fmt/format.h>

namespace rockshed::files {

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char ch : text) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7f)
            out += fmt::format("\\x{:02x}", static_cast<unsigned>(c));
        else
            out += ch;
    }
    return out;
}

} // namespace rockshed::files
