// Output files: whole or not at all, every output of a set together or none, never a
// symbolic link followed or a device replaced by a regular file.
#include "rockshed/files/output_file.hpp"

#include "temp_dir.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

using rockshed::files::finite_or_throw;
using rockshed::files::OutputSet;
using rockshed::files::write_file_atomically;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A fresh, empty folder for one test case.
fs::path fresh(const std::string& name) {
    return rockshed::test::unique_temp_dir("output-" + name);
}

/// The names in a folder (temporaries are hidden files: they show here too).
std::vector<std::string> names_in(const fs::path& d) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(d))
        out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

/// Runs as an unprivileged user while alive, when the tests run as root (root writes
/// into a read-only folder anyway).
struct Unprivileged {
    bool switched = false;
    Unprivileged() { switched = ::geteuid() == 0 && ::seteuid(65534) == 0; }
    ~Unprivileged() {
        if (switched)
            (void)::seteuid(0);
    }
};

} // namespace

TEST_SUITE("files/output_file") {

    TEST_CASE("a file is written, then replaced whole, no temporary is left") {
        const fs::path d = fresh("replace");
        write_file_atomically((d / "a.txt").string(), "first\n");
        write_file_atomically((d / "a.txt").string(), "second\n");
        CHECK(slurp(d / "a.txt") == "second\n");
        CHECK(names_in(d) == std::vector<std::string>{"a.txt"});
    }

    TEST_CASE("errors: a directory, or a missing folder, nothing is created") {
        const fs::path d = fresh("errors");
        CHECK_THROWS_WITH_AS(write_file_atomically(d.string(), "x"),
                             doctest::Contains("it is a directory"), std::runtime_error);
        CHECK_THROWS_WITH_AS(write_file_atomically((d / "no" / "such" / "b.txt").string(), "x"),
                             doctest::Contains("No such file or directory"), std::runtime_error);
        CHECK_FALSE(fs::exists(d / "no"));
    }

    TEST_CASE("a symbolic link at the target is neither followed nor replaced") {
        const fs::path d = fresh("symlink");
        { std::ofstream(d / "victim.txt") << "keep\n"; }
        fs::create_symlink(d / "victim.txt", d / "link.txt");
        fs::create_symlink(d / "not-there.txt", d / "dangling.txt");
        CHECK_THROWS_WITH_AS(write_file_atomically((d / "link.txt").string(), "planted\n"),
                             doctest::Contains("link.txt (-o): it is a symbolic link"),
                             std::runtime_error);
        CHECK_THROWS_WITH_AS(write_file_atomically((d / "dangling.txt").string(), "planted\n"),
                             doctest::Contains("symbolic link"), std::runtime_error);
        CHECK(slurp(d / "victim.txt") == "keep\n");
        CHECK(fs::is_symlink(d / "link.txt"));
        CHECK_FALSE(fs::exists(d / "not-there.txt"));
        CHECK(names_in(d) == std::vector<std::string>{"dangling.txt", "link.txt", "victim.txt"});
    }

    TEST_CASE("a device target is written in place and stays a device") {
        write_file_atomically("/dev/null", "discarded\n");
        CHECK(fs::is_character_file("/dev/null"));
        if (fs::is_character_file("/dev/full")) {
            CHECK_THROWS_WITH_AS(
                write_file_atomically("/dev/full", "x"),
                doctest::Contains("cannot write /dev/full (-o): No space left on device"),
                std::runtime_error);
            CHECK(fs::is_character_file("/dev/full"));
        }
    }

    TEST_CASE("a pipe of this process (/dev/fd/N) is written in place") {
        int fds[2];
        REQUIRE(::pipe(fds) == 0);
        write_file_atomically("/dev/fd/" + std::to_string(fds[1]), "through the pipe\n");
        ::close(fds[1]);
        char buf[64] = {};
        const ssize_t n = ::read(fds[0], buf, sizeof buf - 1);
        ::close(fds[0]);
        CHECK(std::string(buf, static_cast<std::size_t>(std::max<ssize_t>(n, 0))) ==
              "through the pipe\n");
    }

    TEST_CASE("a set is committed together") {
        const fs::path d = fresh("set");
        OutputSet set;
        set.add_folder((d / "out" / "sub").string());
        set.add((d / "out" / "sub" / "a.csv").string(), "a\n");
        set.add((d / "b.txt").string(), "b\n");
        CHECK(set.size() == 2);
        CHECK_FALSE(fs::exists(d / "out")); // staged, not written
        set.commit();
        CHECK(slurp(d / "out" / "sub" / "a.csv") == "a\n");
        CHECK(slurp(d / "b.txt") == "b\n");
        CHECK(set.size() == 0);
    }

    TEST_CASE("a failing output's message names the option that named it") {
        // A folder that does not exist under the second of three outputs: the message says
        // which option gave that path, and nothing of the set is left.
        const fs::path d = fresh("role");
        const std::string missing = (d / "no-such-folder" / "p.csv").string();
        OutputSet set;
        set.add((d / "r.txt").string(), "report\n", "-o");
        set.add(missing, "t_s,r_m,p_Pa\n", "--slab-pressure");
        set.add((d / "w.csv").string(), "waveform\n", "--waveform");
        CHECK_THROWS_WITH_AS(
            set.commit(),
            ("cannot write " + missing + " (--slab-pressure): No such file or directory").c_str(),
            std::runtime_error);
        CHECK(names_in(d).empty());
        // A folder that cannot be made (a file has its name) names the option and its path.
        { std::ofstream(d / "taken") << "a file\n"; }
        OutputSet folder;
        folder.add_folder((d / "taken" / "runs").string(), "--out");
        CHECK_THROWS_WITH_AS(folder.commit(),
                             ("cannot create the folder " + (d / "taken").string() +
                              ": a file of that name exists (--out " +
                              (d / "taken" / "runs").string() + ")")
                                 .c_str(),
                             std::runtime_error);
        fs::remove(d / "taken");
        // The pre-flight names the role too.
        CHECK_THROWS_WITH_AS(
            rockshed::files::check_outputs(
                {{(d / "a.csv").string(), "-o"}, {(d / "a.csv").string(), "--samples"}}),
            doctest::Contains("a.csv (--samples): it is named for two outputs"),
            std::runtime_error);
        rockshed::files::clear_registered_inputs();
    }

    TEST_CASE("one file named for two outputs is refused, nothing written") {
        const fs::path d = fresh("twice");
        OutputSet set;
        set.add((d / "a.csv").string(), "waveform\n");
        set.add((d / "b.txt").string(), "other\n");
        set.add((d / "." / "a.csv").string(), "report\n"); // the same file, spelt another way
        CHECK_THROWS_WITH_AS(set.commit(),
                             doctest::Contains("a.csv (-o): it is named for two outputs"),
                             std::runtime_error);
        CHECK(names_in(d).empty());
        OutputSet devices; // a device twice is written in place twice: allowed
        devices.add("/dev/null", "a");
        devices.add("/dev/null", "b");
        CHECK_NOTHROW(devices.commit());
    }

    TEST_CASE("a failing commit leaves nothing: no new file, no folder, the old file intact") {
        const fs::path d = fresh("rollback");
        { std::ofstream(d / "old.txt") << "old\n"; }
        SUBCASE("a device that fails (a full disk)") {
            if (!fs::is_character_file("/dev/full"))
                return;
            OutputSet set;
            set.add_folder((d / "out").string());
            set.add((d / "out" / "waveform.csv").string(), "t_s\n");
            set.add((d / "old.txt").string(), "new\n");
            set.add("/dev/full", "report\n");
            CHECK_THROWS_WITH_AS(set.commit(), doctest::Contains("No space left on device"),
                                 std::runtime_error);
        }
        SUBCASE("a target that is a symbolic link") {
            fs::create_symlink(d / "old.txt", d / "link.txt");
            OutputSet set;
            set.add_folder((d / "out").string());
            set.add((d / "out" / "waveform.csv").string(), "t_s\n");
            set.add((d / "old.txt").string(), "new\n");
            set.add((d / "link.txt").string(), "report\n");
            CHECK_THROWS_WITH_AS(set.commit(),
                                 doctest::Contains("link.txt (-o): it is a symbolic link"),
                                 std::runtime_error);
            fs::remove(d / "link.txt");
        }
        SUBCASE("a folder that cannot be made") {
            { std::ofstream(d / "file") << "x\n"; }
            OutputSet set;
            set.add((d / "new.txt").string(), "new\n");
            set.add_folder((d / "file" / "out").string());
            CHECK_THROWS_WITH_AS(set.commit(), doctest::Contains("cannot create the folder"),
                                 std::runtime_error);
            fs::remove(d / "file");
        }
        CHECK(slurp(d / "old.txt") == "old\n");
        CHECK(names_in(d) == std::vector<std::string>{"old.txt"});
    }

    TEST_CASE("a read-only folder gives one error line naming the path") {
        const fs::path d = fresh("readonly");
        fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                               fs::perms::group_exec | fs::perms::others_read |
                               fs::perms::others_exec);
        std::string message;
        {
            const Unprivileged guard;
            try {
                write_file_atomically((d / "report.txt").string(), "x\n");
            } catch (const std::runtime_error& e) {
                message = e.what();
            }
        }
        fs::permissions(d, fs::perms::owner_all);
        CHECK(message ==
              "cannot write " + (d / "report.txt").string() + " (-o): Permission denied");
        CHECK(names_in(d).empty());
    }

    /// The message of the OutputIsInput a commit of `set` throws, "" if none.
    std::string input_refusal(OutputSet & set) {
        try {
            set.commit();
        } catch (const rockshed::files::OutputIsInput& e) {
            return e.what();
        }
        return "";
    }

    TEST_CASE("an output never replaces an input, whatever its spelling or links") {
        const fs::path d = fresh("input");
        fs::create_directories(d / "sub");
        const std::string input = (d / "case.toml").string();
        std::ofstream(input) << "[block]\n";
        fs::create_symlink(d / "case.toml", d / "link.toml");
        fs::create_hard_link(d / "case.toml", d / "hard.toml");
        rockshed::files::register_input(input, "the case file");
        for (const fs::path& spelling :
             {d / "case.toml", d / "." / "case.toml", d / "sub" / ".." / "case.toml",
              d / "link.toml", d / "hard.toml"}) {
            CAPTURE(spelling);
            OutputSet set;
            set.add((d / "other.csv").string(), "a\n", "--waveform");
            set.add(spelling.string(), "report\n", "-o");
            CHECK(input_refusal(set) == "output -o '" + spelling.string() + "' is the case file '" +
                                            input + "'; nothing written");
            CHECK(slurp(input) == "[block]\n");
            CHECK_FALSE(fs::exists(d / "other.csv")); // nothing at all written
        }
        OutputSet folder; // a folder to create that is the input file
        folder.add_folder(input);
        folder.add((d / "sub" / "x.csv").string(), "x\n", "--out");
        CHECK(input_refusal(folder) ==
              "output --out '" + input + "' is the case file '" + input + "'; nothing written");
        // A file beside the input is written as before.
        write_file_atomically((d / "report.txt").string(), "ok\n");
        CHECK(slurp(d / "report.txt") == "ok\n");
        rockshed::files::clear_registered_inputs();
        write_file_atomically(input, "replaced\n"); // no longer an input of this process
        CHECK(slurp(input) == "replaced\n");
    }

    TEST_CASE("check_outputs refuses before any write, and a later write at a checked path") {
        const fs::path d = fresh("preflight");
        fs::create_directories(d / "sub");
        const std::string input = (d / "case.toml").string();
        std::ofstream(input) << "[block]\n";
        rockshed::files::register_input(input, "the case file");
        const std::string spelled = (d / "sub" / ".." / "case.toml").string();
        std::string message;
        try {
            rockshed::files::check_outputs({{"", "--save"}, {"-", "-o"}, {spelled, "-o"}});
        } catch (const rockshed::files::OutputIsInput& e) {
            message = e.what();
        }
        CHECK(message ==
              "output -o '" + spelled + "' is the case file '" + input + "'; nothing written");
        // Two outputs at one file are refused in the pre-flight as in the commit.
        const std::string report = (d / "report.txt").string();
        CHECK_THROWS_WITH_AS(
            rockshed::files::check_outputs(
                {{report, "-o"}, {(d / "." / "report.txt").string(), "--save"}}),
            ("cannot write " + (d / "." / "report.txt").string() +
             " (--save): it is named for two outputs of this command (each needs its own file)")
                .c_str(),
            std::runtime_error);
        // A checked output that does not exist yet: a write on the way under another role
        // (the packing cache) at its path is refused before it writes, the output itself
        // is written.
        rockshed::files::clear_registered_inputs();
        rockshed::files::check_outputs({{report, "-o"}, {"/dev/null", "--save"}});
        CHECK_THROWS_WITH_AS(write_file_atomically((d / "sub" / ".." / "report.txt").string(),
                                                   "packing\n", "packing cache"),
                             ("output packing cache '" +
                              (d / "sub" / ".." / "report.txt").string() + "' is output -o '" +
                              report + "' of this command; nothing written")
                                 .c_str(),
                             rockshed::files::OutputIsInput);
        CHECK(names_in(d) == std::vector<std::string>{"case.toml", "sub"});
        write_file_atomically("/dev/null", "in place\n", "packing cache"); // a device: no file
        write_file_atomically(report, "report\n");
        CHECK(slurp(report) == "report\n");
        rockshed::files::clear_registered_inputs();
    }

    TEST_CASE("a signal during a commit removes the hidden temporaries, then ends the process") {
        for (const int sig : {SIGTERM, SIGINT}) {
            CAPTURE(sig);
            const fs::path d = fresh("signal");
            REQUIRE(::mkfifo((d / "pipe").c_str(), 0600) == 0);
            const pid_t child = ::fork();
            REQUIRE(child >= 0);
            if (child == 0) {
                // As in rockshed: the signals' default actions (not the test runner's handlers).
                ::signal(SIGTERM, SIG_DFL);
                ::signal(SIGINT, SIG_DFL);
                // The report's temporary is written first; then the commit blocks opening the
                // FIFO (no reader) until the signal comes.
                OutputSet set;
                set.add((d / "report.txt").string(), std::string(1 << 16, 'x'));
                set.add((d / "pipe").string(), "to the pipe\n");
                try {
                    set.commit();
                } catch (...) {
                }
                ::_exit(0);
            }
            bool temporary_seen = false;
            for (int i = 0; i < 2000 && !temporary_seen; ++i) {
                for (const std::string& n : names_in(d))
                    temporary_seen = temporary_seen || n.rfind(".report.txt.tmp-", 0) == 0;
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            }
            CHECK(temporary_seen);
            ::kill(child, sig);
            int status = 0;
            REQUIRE(::waitpid(child, &status, 0) == child);
            CHECK(WIFSIGNALED(status));
            CHECK(WTERMSIG(status) == sig); // ended by the signal, as without the handler
            CHECK(names_in(d) == std::vector<std::string>{"pipe"}); // no temporary, no report
        }
    }

    TEST_CASE("non-finite numbers are refused") {
        CHECK(finite_or_throw(1.5, "x") == 1.5);
        CHECK_THROWS_WITH_AS(
            finite_or_throw(std::numeric_limits<double>::quiet_NaN(), "peak force"),
            doctest::Contains("peak force is not finite"), std::runtime_error);
    }

} // TEST_SUITE
