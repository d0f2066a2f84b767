// libFuzzer target: the dictionary parser must turn any input into a dictionary or an InputError,
// never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "froude/core/io/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        froude::ParseOptions opts;
        opts.etc_dirs = {"/nonexistent"};  // no file system reach from fuzz input
        const froude::Dict d = froude::parse_dictionary(text, "fuzz.dict", opts);
        std::vector<const froude::Entry*> unread;
        d.collect_unread(unread);
        for (const auto* e : unread) (void)e->key_path();
    } catch (const froude::InputError&) {
    }
    return 0;
}
