#include "froude/core/io/file_io.hpp"

#include <zlib.h>
#include <unistd.h>

#include <cstdio>

#include "froude/core/util/error.hpp"

namespace froude {

namespace {

std::function<void(const fs::path&)>& atomic_hook() {
    static std::function<void(const fs::path&)> hook;
    return hook;
}

[[noreturn]] void io_fail(const fs::path& p, const std::string& what) {
    InputErrorInfo info;
    info.pos.file = p.string();
    info.message = what;
    throw InputError(std::move(info));
}

bool ends_with_gz(const fs::path& p) { return p.extension() == ".gz"; }

}  // namespace

std::optional<fs::path> find_file_or_gz(const fs::path& path) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) return path;
    fs::path gz = path;
    gz += ".gz";
    if (fs::is_regular_file(gz, ec)) return gz;
    return std::nullopt;
}

std::string read_file(const fs::path& path) {
    const auto found = find_file_or_gz(path);
    if (!found) io_fail(path, "cannot open file (it does not exist)");
    if (ends_with_gz(*found)) {
        gzFile f = gzopen(found->c_str(), "rb");
        if (!f) io_fail(*found, "cannot open gzip file");
        std::string out;
        char buf[1 << 16];
        int n = 0;
        while ((n = gzread(f, buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
        const bool bad = n < 0;
        gzclose(f);
        if (bad) io_fail(*found, "corrupt gzip data");
        return out;
    }
    std::FILE* f = std::fopen(found->c_str(), "rb");
    if (!f) io_fail(*found, "cannot open file for reading");
    std::error_code ec;
    const auto size = fs::file_size(*found, ec);
    std::string out(ec ? 0 : size, '\0');
    const std::size_t got = std::fread(out.data(), 1, out.size(), f);
    std::fclose(f);
    if (got != out.size()) io_fail(*found, "read failed");
    return out;
}

void set_atomic_write_hook(std::function<void(const fs::path&)> hook) { atomic_hook() = std::move(hook); }

void commit_atomic(const fs::path& tmp, const fs::path& target) {
    if (atomic_hook()) {
        try {
            atomic_hook()(tmp);
        } catch (...) {
            std::error_code ec;
            fs::remove(tmp, ec);
            throw;
        }
    }
    fs::rename(tmp, target);
}

fs::path write_file_atomic(const fs::path& path, std::string_view content, bool gzip) {
    fs::path target = path;
    if (gzip && !ends_with_gz(target)) target += ".gz";
    if (target.has_parent_path()) fs::create_directories(target.parent_path());
    fs::path tmp = target;
    tmp += ".tmp." + std::to_string(::getpid());
    if (gzip) {
        gzFile f = gzopen(tmp.c_str(), "wb6");
        if (!f) io_fail(tmp, "cannot open file for writing");
        std::size_t done = 0;
        while (done < content.size()) {
            const auto chunk = static_cast<unsigned>(std::min<std::size_t>(content.size() - done, 1u << 30));
            if (gzwrite(f, content.data() + done, chunk) != static_cast<int>(chunk)) {
                gzclose(f);
                io_fail(tmp, "write failed");
            }
            done += chunk;
        }
        if (gzclose(f) != Z_OK) io_fail(tmp, "write failed");
    } else {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) io_fail(tmp, "cannot open file for writing");
        const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
        const bool flushed = std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
        std::fclose(f);
        if (!ok || !flushed) {
            fs::remove(tmp);
            io_fail(tmp, "write failed (disk full?)");
        }
    }
    commit_atomic(tmp, target);
    // A stale copy in the other compression would shadow or duplicate this one.
    const fs::path plain = ends_with_gz(target) ? fs::path(target.string().substr(0, target.string().size() - 3)) : target;
    const fs::path other = gzip ? plain : fs::path(plain.string() + ".gz");
    std::error_code ec;
    fs::remove(other, ec);
    return target;
}

}  // namespace froude
