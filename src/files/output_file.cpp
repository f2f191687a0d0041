#include "rockshed/files/output_file.hpp"

#include <fmt/format.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace rockshed::files {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", path, why));
}

[[noreturn]] void fail_errno(const std::string& path, int err) {
    fail(path, std::strerror(err));
}

/// "cannot write PATH: why" as "cannot write PATH (ROLE): why" for the first output of
/// `outputs` it names: the message says which option named the file. Other messages (the
/// standard output's, which no option names) are kept.
template <class Outputs>
std::runtime_error with_role(const std::runtime_error& e, const Outputs& outputs) {
    const std::string what = e.what();
    for (const auto& o : outputs) {
        const std::string prefix = "cannot write " + o.path + ": ";
        if (!o.role.empty() && what.compare(0, prefix.size(), prefix) == 0)
            return std::runtime_error("cannot write " + o.path + " (" + o.role +
                                      "): " + what.substr(prefix.size()));
    }
    return e;
}

/// The file descriptor a path names when it is one of the process's own streams:
/// "-" and "" (standard output), /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N.
/// These are links the kernel keeps, never planted ones.
std::optional<int> own_stream(const std::string& path) {
    if (path.empty() || path == standard_output || path == "/dev/stdout")
        return STDOUT_FILENO;
    if (path == "/dev/stderr")
        return STDERR_FILENO;
    for (std::string_view prefix :
         {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/")}) {
        if (path.rfind(prefix, 0) != 0)
            continue;
        const std::string_view n = std::string_view(path).substr(prefix.size());
        int fd = -1;
        const auto r = std::from_chars(n.data(), n.data() + n.size(), fd);
        if (!n.empty() && r.ec == std::errc() && r.ptr == n.data() + n.size())
            return fd;
    }
    return std::nullopt;
}

void write_all(int fd, std::string_view content, const std::string& path) {
    const char* p = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fail_errno(path, errno);
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
}

/// A name no other process can guess: the target's, hidden, with 12 random characters.
std::string temporary_name(const fs::path& target) {
    static constexpr char chars[] =
        "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    static std::random_device entropy; // the kernel's random source
    std::uniform_int_distribution<std::size_t> pick(0, sizeof chars - 2);
    std::string suffix(12, 'x');
    for (char& c : suffix)
        c = chars[pick(entropy)];
    return "." + target.filename().string() + ".tmp-" + suffix;
}

// ---------------------------------------------------------------- signals
// The hidden files a commit has on disk (temporaries, backups) are tracked in fixed slots
// of C strings, so that SIGINT, SIGTERM, SIGHUP or SIGQUIT during a commit removes them
// (unlink is async-signal-safe) before the signal ends the process as it would have.

constexpr std::size_t tracked_slots = 1u << 14;
std::atomic<char*> tracked[tracked_slots];

void track(const fs::path& hidden) {
    char* copy = ::strdup(hidden.c_str());
    for (std::atomic<char*>& slot : tracked) {
        char* expected = nullptr;
        if (copy && slot.compare_exchange_strong(expected, copy))
            return;
    }
    std::free(copy); // every slot taken: removed by the commit's own paths only
}

void untrack(const fs::path& hidden) {
    for (std::atomic<char*>& slot : tracked) {
        char* p = slot.load();
        if (p && hidden.native() == p && slot.compare_exchange_strong(p, nullptr)) {
            std::free(p);
            return;
        }
    }
}

extern "C" void remove_hidden_and_reraise(int sig) {
    for (std::atomic<char*>& slot : tracked)
        if (char* p = slot.load())
            ::unlink(p);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

/// While alive (a commit), the signals that end a process remove the hidden files first.
/// A signal the caller ignores (nohup) or handles is left as it is.
class SignalGuard {
  public:
    SignalGuard() {
        for (std::size_t k = 0; k < std::size(signals_); ++k) {
            struct sigaction now {};
            now.sa_handler = remove_hidden_and_reraise;
            sigemptyset(&now.sa_mask);
            installed_[k] = ::sigaction(signals_[k], nullptr, &before_[k]) == 0 &&
                            before_[k].sa_handler == SIG_DFL &&
                            ::sigaction(signals_[k], &now, nullptr) == 0;
        }
    }
    ~SignalGuard() {
        for (std::size_t k = 0; k < std::size(signals_); ++k)
            if (installed_[k])
                ::sigaction(signals_[k], &before_[k], nullptr);
    }
    SignalGuard(const SignalGuard&) = delete;
    SignalGuard& operator=(const SignalGuard&) = delete;

  private:
    static constexpr int signals_[4] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};
    struct sigaction before_[4]{};
    bool installed_[4] = {};
};

/// Removes a tracked hidden file.
void remove_hidden(const fs::path& hidden) {
    ::unlink(hidden.c_str());
    untrack(hidden);
}

/// Creates a temporary beside `target` exclusively (never an existing file or link)
/// and writes `content` to it. Returns its path; on failure nothing is left.
fs::path write_temporary(const fs::path& target, std::string_view content,
                         const std::string& path) {
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    for (int attempt = 0; attempt < 100; ++attempt) {
        const fs::path tmp = folder / temporary_name(target);
        track(tmp); // before it exists: a signal at any moment removes it
        // 0666 less the umask: the permissions a plain new file of the user gets.
        const int fd =
            ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd < 0) {
            const int err = errno;
            untrack(tmp); // not ours (EEXIST) or not created
            if (err == EEXIST)
                continue;
            fail_errno(path, err);
        }
        try {
            write_all(fd, content, path);
        } catch (...) {
            ::close(fd);
            remove_hidden(tmp);
            throw;
        }
        if (::close(fd) != 0) {
            const int err = errno;
            remove_hidden(tmp);
            fail_errno(path, err);
        }
        return tmp;
    }
    fail(path, "no unused temporary name in its folder");
}

/// A device or a pipe the user named: written in place, never replaced or truncated.
void write_in_place(const std::string& path, std::string_view content) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NOFOLLOW | O_NOCTTY | O_CLOEXEC);
    if (fd < 0)
        fail_errno(path, errno);
    struct stat st {};
    if (::fstat(fd, &st) != 0 || S_ISREG(st.st_mode) || S_ISDIR(st.st_mode)) {
        ::close(fd);
        fail(path, "it changed while being written");
    }
    try {
        write_all(fd, content, path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0)
        fail_errno(path, errno);
}

void write_stream(int fd, std::string_view content, const std::string& path) {
    const std::string name = fd == STDOUT_FILENO ? "standard output" : path;
    // What was printed through stdio comes first (a full or closed stderr is not this
    // output's failure).
    (void)std::fflush(stderr);
    if (std::fflush(stdout) != 0)
        fail_errno(name, errno);
    write_all(fd, content, name);
}

enum class Target { NewFile, ReplaceFile, InPlace };

Target classify(const std::string& path) {
    struct stat st {};
    if (::lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT)
            return Target::NewFile; // a missing folder is reported by the temporary's open
        fail_errno(path, errno);
    }
    if (S_ISLNK(st.st_mode))
        fail(path, "it is a symbolic link (never followed nor replaced)");
    if (S_ISDIR(st.st_mode))
        fail(path, "it is a directory");
    if (S_ISREG(st.st_mode))
        return Target::ReplaceFile;
    return Target::InPlace; // a device, a FIFO or a socket
}

/// One commit's files on disk, removed again unless the commit completes.
struct Commit {
    struct File {
        std::string path;
        fs::path temporary;  ///< "" once renamed
        fs::path backup;     ///< a hard link to the file it replaced, "" if none
        bool placed = false; ///< renamed over the target
    };
    std::vector<File> files;
    std::vector<fs::path> created_folders; ///< in creation order
    bool done = false;

    ~Commit() {
        if (done) {
            for (const File& f : files)
                if (!f.backup.empty())
                    remove_hidden(f.backup);
            return;
        }
        for (auto it = files.rbegin(); it != files.rend(); ++it) {
            if (!it->temporary.empty())
                remove_hidden(it->temporary);
            if (it->placed && !it->backup.empty()) {
                ::rename(it->backup.c_str(), it->path.c_str()); // the file that was there
                untrack(it->backup);
            } else if (it->placed) {
                ::unlink(it->path.c_str());
            } else if (!it->backup.empty()) {
                remove_hidden(it->backup);
            }
        }
        for (auto it = created_folders.rbegin(); it != created_folders.rend(); ++it)
            ::rmdir(it->c_str()); // only if still empty
    }

    void create_folder(const std::string& path) {
        fs::path partial;
        for (const fs::path& part : fs::path(path)) {
            partial /= part;
            if (::mkdir(partial.c_str(), 0777) == 0) {
                created_folders.push_back(partial);
                continue;
            }
            const int err = errno;
            struct stat st {};
            if (err == EEXIST && ::stat(partial.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
                continue;
            throw std::runtime_error(
                fmt::format("cannot create the folder {}: {}", partial.string(),
                            err == EEXIST ? "a file of that name exists" : std::strerror(err)));
        }
    }

    /// A hard link to the file about to be replaced, so that a later failure restores it.
    static fs::path backup_of(const std::string& path) {
        const fs::path target(path);
        const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
        for (int attempt = 0; attempt < 100; ++attempt) {
            const fs::path b = folder / temporary_name(target);
            track(b);
            if (::link(path.c_str(), b.c_str()) == 0)
                return b;
            const int err = errno;
            untrack(b);
            if (err != EEXIST)
                return {}; // no hard links here: replaced without a way back
        }
        return {};
    }
};

/// A file the command reads, by its identity.
struct Input {
    std::string path;
    std::string role;
    dev_t device = 0;
    ino_t inode = 0;
};

/// An output a command named in its pre-flight, by its path made absolute (it may not
/// exist yet).
struct Checked {
    std::string path;
    std::string role;
    fs::path same;
};

struct Registry {
    std::mutex mutex; // readers may run on several threads (the packings of a study)
    std::vector<Input> inputs;
    std::vector<Checked> outputs;
};

Registry& registry() {
    static Registry r;
    return r;
}

/// The one spelling of a path: absolute, links and `..` resolved as far as it exists.
fs::path same_path(const std::string& path) {
    std::error_code ec;
    fs::path same = fs::weakly_canonical(fs::absolute(path), ec);
    return ec ? fs::absolute(path).lexically_normal() : same;
}

/// A stream, a device or a pipe: written in place, never replaced, so two outputs may
/// name it (a folder, a link or a file that does not exist is not).
bool written_in_place(const std::string& path) {
    struct stat st {};
    return own_stream(path) || (::lstat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) &&
                                !S_ISDIR(st.st_mode) && !S_ISLNK(st.st_mode));
}

// The same file by device and inode (links followed, any spelling): an output that
// exists and is an input is refused before anything is written; so is an output at the
// path another role named in the command's pre-flight. The registry's lock is held.
void refuse_collisions(const Registry& r, const std::vector<NamedOutput>& outputs) {
    for (const NamedOutput& o : outputs) {
        if (o.path.empty() || o.path == standard_output)
            continue;
        struct stat st {};
        if (::stat(o.path.c_str(), &st) == 0) // a new file is no input
            for (const Input& i : r.inputs)
                if (i.device == st.st_dev && i.inode == st.st_ino)
                    throw OutputIsInput(fmt::format("output {} '{}' is {} '{}'; nothing written",
                                                    o.role, o.path, i.role, i.path));
        if (r.outputs.empty() || written_in_place(o.path))
            continue;
        const fs::path same = same_path(o.path);
        for (const Checked& c : r.outputs)
            if (c.role != o.role && c.same == same)
                throw OutputIsInput(fmt::format("output {} '{}' is output {} '{}' of this "
                                                "command; nothing written",
                                                o.role, o.path, c.role, c.path));
    }
}

} // namespace

void register_input(const std::string& path, std::string role) {
    struct stat st {};
    if (path.empty() || ::stat(path.c_str(), &st) != 0) // links followed: the file itself
        return;
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    for (const Input& i : r.inputs)
        if (i.device == st.st_dev && i.inode == st.st_ino)
            return;
    r.inputs.push_back({path, std::move(role), st.st_dev, st.st_ino});
}

void clear_registered_inputs() {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    r.inputs.clear();
    r.outputs.clear();
}

void check_outputs(const std::vector<NamedOutput>& outputs) {
    Registry& r = registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    refuse_collisions(r, outputs);
    std::set<fs::path> targets; // one file per output, as commit() requires
    for (const NamedOutput& o : outputs) {
        if (o.path.empty() || o.path == standard_output || written_in_place(o.path))
            continue;
        const fs::path same = same_path(o.path);
        if (!targets.insert(same).second)
            throw with_role(
                std::runtime_error("cannot write " + o.path +
                                   ": it is named for two outputs of this command (each needs "
                                   "its own file)"),
                std::vector<NamedOutput>{o});
        r.outputs.push_back({o.path, o.role, same});
    }
}

void OutputSet::add(std::string path, std::string content, std::string role) {
    files_.push_back({std::move(path), std::move(content), std::move(role)});
}

void OutputSet::add_folder(std::string path, std::string role) {
    folders_.push_back({std::move(path), {}, std::move(role)});
}

void OutputSet::commit() {
    try {
        commit_staged();
    } catch (const OutputIsInput&) {
        throw;
    } catch (const std::runtime_error& e) {
        // Every temporary and placed file is undone by now (commit_staged's Commit).
        std::vector<Staged> all = folders_;
        all.insert(all.end(), files_.begin(), files_.end());
        throw with_role(e, all);
    }
}

void OutputSet::commit_staged() {
    {
        std::vector<NamedOutput> all;
        for (const std::vector<Staged>* staged : {&folders_, &files_})
            for (const Staged& s : *staged)
                all.push_back({s.path, s.role});
        Registry& r = registry();
        const std::lock_guard<std::mutex> lock(r.mutex);
        refuse_collisions(r, all);
    }
    const SignalGuard signals; // declared first: it outlives the commit's clean-up
    Commit c;
    for (const Staged& folder : folders_) {
        try {
            c.create_folder(folder.path);
        } catch (const std::runtime_error& e) { // it names the part it could not make
            throw std::runtime_error(std::string(e.what()) + " (" + folder.role + " " +
                                     folder.path + ")");
        }
    }
    std::vector<const Staged*> in_place;
    std::set<fs::path> targets; // one file per output: the second would replace the first
    for (const Staged& s : files_) {
        if (own_stream(s.path) || classify(s.path) == Target::InPlace) {
            in_place.push_back(&s);
            continue;
        }
        if (!targets.insert(same_path(s.path)).second)
            fail(s.path, "it is named for two outputs of this command (each needs its own file)");
        c.files.push_back({s.path, write_temporary(s.path, s.content, s.path), {}, false});
    }
    for (const Staged* s : in_place) {
        if (const auto fd = own_stream(s->path))
            write_stream(*fd, s->content, s->path);
        else
            write_in_place(s->path, s->content);
    }
    for (Commit::File& f : c.files) {
        if (classify(f.path) == Target::ReplaceFile)
            f.backup = Commit::backup_of(f.path);
        if (::rename(f.temporary.c_str(), f.path.c_str()) != 0)
            fail_errno(f.path, errno);
        untrack(f.temporary); // it is the target now
        f.temporary.clear();
        f.placed = true;
    }
    c.done = true;
    files_.clear();
    folders_.clear();
}

void write_file_atomically(const std::string& path, std::string_view content, std::string role) {
    OutputSet set;
    set.add(path, std::string(content), std::move(role));
    set.commit();
}

double finite_or_throw(double value, const char* what) {
    if (!std::isfinite(value))
        throw std::runtime_error(fmt::format(
            "{} is not finite (NaN or infinity from the inputs); no report written", what));
    return value;
}

} // namespace rockshed::files
