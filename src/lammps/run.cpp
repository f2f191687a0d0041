// Runs an exported folder with LAMMPS in a temporary folder (POSIX: fork, exec, a pipe
// for LAMMPS's screen output).
#include "rockshed/lammps/run.hpp"

#include "rockshed/core/error.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace rockshed::lammps {

namespace fs = std::filesystem;

namespace {

bool executable(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
           ::access(path.c_str(), X_OK) == 0;
}

// `name` on PATH, "" if absent.
std::string on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');)
        if (!dir.empty() && executable(dir + "/" + name))
            return dir + "/" + name;
    return "";
}

// The folder removed when it goes out of scope, whatever happened.
class TemporaryFolder {
  public:
    explicit TemporaryFolder(const std::string& parent) {
        const fs::path in = parent.empty() ? fs::temp_directory_path() : fs::path(parent);
        std::string pattern = (in / "rockshed-lammps-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr)
            throw ComputationError("cannot create a temporary folder in " + in.string());
        path_ = pattern;
    }
    ~TemporaryFolder() {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

void write(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out.flush())
        throw ComputationError(path + ": cannot write");
}

std::string read(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Starts `argv` in `dir` with stdout and stderr into a pipe; feeds each line to `line`;
// returns the exit status and the whole output.
int run_process(const std::vector<std::string>& argv, const std::string& dir,
                const std::function<void(const std::string&)>& line, std::string& output) {
    // Everything the child needs is made before the fork: between fork and exec the child
    // of a process with other threads may only make async-signal-safe calls (POSIX fork();
    // an allocation there can wait forever on a lock another thread held at the fork, as
    // ASan's allocator did with `-j 2`). The pipe is close-on-exec, so a LAMMPS started by
    // another thread at the same time does not hold its write end open (dup2 onto 1 and 2
    // clears the flag for this child's own copies).
    std::vector<char*> args;
    for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        throw ComputationError("cannot create a pipe for LAMMPS");
    const pid_t pid = ::fork();
    if (pid < 0)
        throw ComputationError("cannot start LAMMPS (fork failed)");
    if (pid == 0) {
        ::dup2(fds[1], 1);
        ::dup2(fds[1], 2);
        ::close(fds[0]);
        ::close(fds[1]);
        if (::chdir(dir.c_str()) != 0)
            ::_exit(126);
        ::execvp(args[0], args.data());
        ::_exit(127);
    }
    ::close(fds[1]);
    FILE* in = ::fdopen(fds[0], "r");
    std::string current;
    int status = 0;
    try {
        for (int c; (c = std::fgetc(in)) != EOF;) {
            output.push_back(static_cast<char>(c));
            if (c != '\n') {
                current.push_back(static_cast<char>(c));
                continue;
            }
            if (line)
                line(current);
            current.clear();
        }
    } catch (...) { // the caller's callback threw: stop our LAMMPS before the folder goes
        ::kill(pid, SIGTERM);
        std::fclose(in);
        ::waitpid(pid, &status, 0);
        throw;
    }
    std::fclose(in);
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

} // namespace

bool parse_thermo_line(const std::string& line, ThermoLine& t) {
    char tail = 0;
    return std::sscanf(line.c_str(), " %lld %lf %lf %lf %lf %lf %c", &t.step, &t.time,
                       &t.impact_force, &t.penetration, &t.velocity, &t.transmitted_force,
                       &tail) == 6;
}

std::string find_lammps() {
    if (const char* env = std::getenv("ROCKSHED_LAMMPS"); env && *env) {
        if (!executable(env))
            throw ComputationError(std::string("ROCKSHED_LAMMPS = ") + env +
                                   " is not an executable file");
        return env;
    }
    const std::string lmp = on_path("lmp");
    if (lmp.empty())
        throw ComputationError("LAMMPS not found: no `lmp` on PATH and ROCKSHED_LAMMPS not "
                               "set; install the Debian package `lammps` (apt-get install "
                               "lammps) or set ROCKSHED_LAMMPS to the binary");
    return lmp;
}

std::vector<std::string> lammps_command(const std::string& lammps, int ranks, bool as_root) {
    return lammps_command(lammps, ranks, as_root, input_script, log_output);
}

std::vector<std::string> lammps_command(const std::string& lammps, int ranks, bool as_root,
                                        const std::string& script, const std::string& log) {
    std::vector<std::string> argv;
    if (ranks > 1) {
        argv = {"mpirun"};
        if (as_root)
            argv.push_back("--allow-run-as-root");
        argv.insert(argv.end(), {"--oversubscribe", "-np", std::to_string(ranks)});
    }
    argv.insert(argv.end(), {lammps, "-in", script, "-log", log});
    return argv;
}

RunOutputs run_lammps(const ExportedRun& run, const RunOptions& opt) {
    return run_lammps_stages(run.files, {{input_script, log_output}}, opt);
}

dem::DemRunResult run_scene_with_lammps(const dem::SceneParams& params,
                                        const core::BlockProfile& envelope,
                                        const dem::Packing& packing,
                                        const dem::WorldSettings& world,
                                        const RunOptions& options) {
    const auto wall0 = std::chrono::steady_clock::now();
    const ExportedRun run = export_run(params, envelope, packing, world);
    dem::DemRunResult r = import_run(run_lammps(run, options), params, envelope, packing, world);
    r.summary.runtime_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

RunOutputs run_lammps_stages(const std::vector<RunFile>& files,
                             const std::vector<LammpsStage>& stages, const RunOptions& opt) {
    if (opt.ranks < 1)
        throw ParameterError("ranks", "must be >= 1");
    const std::string lammps = find_lammps();
    if (opt.ranks > 1 && on_path("mpirun").empty())
        throw ComputationError("mpirun not found on PATH for " + std::to_string(opt.ranks) +
                               " ranks: install the Debian package `openmpi-bin`");
    TemporaryFolder dir(opt.temporary_parent);
    for (const RunFile& f : files)
        write(dir.path() + "/" + f.name, f.text);
    std::string screen;
    const auto line = [&](const std::string& l) {
        ThermoLine t;
        if (opt.screen)
            opt.screen(l);
        if (opt.progress && parse_thermo_line(l, t))
            opt.progress(t);
    };
    for (const LammpsStage& stage : stages) {
        const int status = run_process(
            lammps_command(lammps, opt.ranks, ::geteuid() == 0, stage.script, stage.log),
            dir.path(), line, screen);
        if (status == 0)
            continue;
        std::string error = lammps_error_line(screen);
        if (error.empty())
            error = lammps_error_line(read(fs::path(dir.path()) / stage.log));
        throw ComputationError(fmt::format("LAMMPS failed on {} (exit status {}){}", stage.script,
                                           status, error.empty() ? "" : ": " + error));
    }
    RunOutputs out;
    out.folder = "LAMMPS run";
    const std::string& skip = opt.skip_suffix;
    for (const auto& entry : fs::directory_iterator(dir.path())) {
        const std::string name = entry.path().filename().string();
        const bool skipped = !skip.empty() && name.size() >= skip.size() &&
                             name.compare(name.size() - skip.size(), skip.size(), skip) == 0;
        if (entry.is_regular_file() && !skipped)
            out.files[name] = read(entry.path());
    }
    out.files["screen.txt"] = screen;
    return out;
}

} // namespace rockshed::lammps
