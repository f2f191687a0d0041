// rockshed: impact force of falling rocks on the granular cushion of a rock shed.
#include "commands.hpp"

#include "rockshed/files/output_file.hpp"
#include "rockshed/input/toml_reader.hpp"
#include "rockshed/report/report_table.hpp"

#include <fmt/core.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fcntl.h>
#include <filesystem>
#include <iostream>
#include <new>
#include <unistd.h>

namespace rockshed::cli {

void emit(const std::string& content, const std::string& path) {
    files::write_file_atomically(path, content);
}

void add_figure(files::OutputSet& outputs, const plot::Figure& figure, const std::string& path) {
    outputs.add(path, plot::render(figure, plot::format_of(path)), "--plot");
}

namespace {

/// Standard output flushed and checked: a full disk under `> results.txt` (or
/// /dev/full) is one error line and exit 1, never a silent success.
int finish(int status) {
    errno = 0;
    std::cout.flush(); // through stdout (synchronised with stdio)
    const bool cout_failed = !std::cout;
    if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || cout_failed) {
        const int err = errno != 0 ? errno : EIO;
        print_stderr("rockshed: error: cannot write standard output: {}\n", std::strerror(err));
        return status == 0 ? 1 : status;
    }
    return status;
}

/// Standard input, output and error open (on /dev/null if the caller closed them, as
/// `2>&-` does): a file the command opens never gets descriptor 2, where an error line
/// would land in it.
void open_standard_streams() {
    for (int fd = STDIN_FILENO; fd <= STDERR_FILENO; ++fd)
        if (::fcntl(fd, F_GETFD) == -1 && errno == EBADF) {
            const int null = ::open("/dev/null", fd == STDIN_FILENO ? O_RDONLY : O_WRONLY);
            if (null >= 0 && null != fd) // the lowest free descriptor: fd itself
                ::close(null);
        }
}

/// The arguments no option took, in plain words: an unknown option with the option it
/// is likely a typo of, or an argument the command does not take (CLI11 says only "The
/// following arguments were not expected").
std::string extras_message(const CLI::App& app, const CLI::ExtrasError& e) {
    const CLI::App* sub = &app;
    std::string command = "rockshed";
    for (auto subs = sub->get_subcommands(); !subs.empty(); subs = sub->get_subcommands()) {
        sub = subs.front();
        command += " " + sub->get_name();
    }
    const std::vector<std::string> extras = app.remaining(true);
    std::vector<std::string> known;
    for (const CLI::Option* o : sub->get_options()) {
        for (const std::string& l : o->get_lnames())
            known.push_back("--" + l);
        for (const std::string& s : o->get_snames())
            known.push_back("-" + s);
    }
    for (const std::string& x : extras) {
        if (x.size() < 2 || x[0] != '-')
            continue;
        const std::string name = x.substr(0, x.find('='));
        const auto near = input::near_miss(name, known);
        return fmt::format("{}: unknown option {}{} (`{} --help` lists its options)", command, name,
                           near ? fmt::format("; did you mean {}?", *near) : "", command);
    }
    if (!extras.empty())
        return fmt::format("{}: unexpected argument '{}' (`{} --help` lists what it takes)",
                           command, extras.front(), command);
    return e.what();
}

} // namespace

} // namespace rockshed::cli

int main(int argc, char** argv) {
    rockshed::cli::open_standard_streams();
    CLI::App app{"rockshed: impact force of a falling rock on the granular cushion of a rock shed\n"
                 "(analytical model of the seed paper, Sect. 5.1; embedded 2D DEM)"};
    app.set_version_flag("--version", std::string("rockshed ") + ROCKSHED_VERSION);
    app.require_subcommand(1);
    // Before the subcommand (rockshed --strict batch ...): set as it is parsed, before any
    // subcommand runs.
    app.add_flag_callback(
           "--strict", [] { rockshed::report::set_strict(true); },
           "Treat every warning of a report as an error: exit status 1, nothing written (for "
           "batch runs that must not pass a unit slip)")
        ->trigger_on_parse();
    rockshed::cli::setup_impact(app);
    rockshed::cli::setup_list(app);
    rockshed::cli::setup_wave_speed(app);
    rockshed::cli::setup_compare(app);
    rockshed::cli::setup_dem(app);
    rockshed::cli::setup_dem_runs(app); // adds to the `dem` subcommand
    rockshed::cli::setup_dem_lammps(app);
    rockshed::cli::setup_check(app);
    rockshed::cli::setup_batch(app);
    rockshed::cli::setup_report(app);
    rockshed::cli::setup_bench(app);
    using rockshed::cli::finish;
    using rockshed::cli::print_stderr;
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return finish(app.exit(e));
    } catch (const CLI::CallForAllHelp& e) {
        return finish(app.exit(e));
    } catch (const CLI::CallForVersion& e) {
        return finish(app.exit(e));
    } catch (const rockshed::files::OutputIsInput& e) {
        // An output that names an input: nothing written, a usage error like a bad option.
        print_stderr("rockshed: error: {}\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) {
        // A size the bounds did not foresee: one line, never the library's text.
        print_stderr("rockshed: error: out of memory (an input asks for more than this "
                     "machine has; see \"What happens on bad input\" in README.md)\n");
        return 1;
    } catch (const CLI::ExtrasError& e) {
        print_stderr("rockshed: error: {}\n", rockshed::cli::extras_message(app, e));
        return 2;
    } catch (const CLI::ParseError& e) {
        // One line on stderr, like every other failure (see `rockshed --help`).
        print_stderr("rockshed: error: {} (see --help)\n", e.what());
        return 2;
    } catch (const std::filesystem::filesystem_error& e) {
        // One line naming the path, not the library's "filesystem error: ... [path]".
        print_stderr("rockshed: error: {}: {}\n", e.path1().string(), e.code().message());
        return 1;
    } catch (const std::exception& e) {
        print_stderr("rockshed: error: {}\n", e.what());
        return 1;
    }
    return finish(0);
}
