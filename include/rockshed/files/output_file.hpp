#pragma once
// Every file the program writes goes through here: whole or not at all, and every
// output of one command together or none.
//
// A regular file is written to a temporary created exclusively (O_EXCL | O_NOFOLLOW,
// an unpredictable name) in the target's own folder and renamed over the target once
// complete, so a reader never sees a partial file and a failed run leaves none. A
// symbolic link at the target is never followed nor replaced (refused); a device or a
// pipe (/dev/null, a FIFO) is written in place, never replaced by a regular file. "-"
// (or an empty path) is standard output, as are /dev/stdout, /dev/stderr and /dev/fd/N
// (the process's own streams): written and flushed, a failure is an error. One file
// named for two outputs of a set is refused (the second would replace the first).
//
// An output never replaces an input: every file the command reads is registered
// (register_input, by the reader that opens it), and a commit whose output or folder is
// one of them — the same file by device and inode, whatever the spelling or the links on
// the way — writes nothing and throws OutputIsInput naming both roles. A command that
// writes on the way (a DEM command's packing cache) names its outputs first
// (check_outputs), so that the check runs before its first write of any kind.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace rockshed::files {

/// The path that means standard output.
inline constexpr std::string_view standard_output = "-";

/// An output that names a file the command reads: nothing was written (exit status 2).
class OutputIsInput : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Registers a file the running command reads, with its role in the message ("the case
/// file", "the data table"): its identity (device, inode; links followed) is kept, and no
/// output of any later commit may be that file. A path that does not exist is ignored;
/// the first role of a file is kept. One process runs one command.
void register_input(const std::string& path, std::string role);
/// Forgets every registered input and checked output (tests that run many commands in one
/// process).
void clear_registered_inputs();

/// An output a command will write, named before its content exists.
struct NamedOutput {
    std::string path; ///< "" (the option not given) and "-" (standard output) are skipped
    std::string role; ///< the option, for messages ("-o", "--out")
};

/// The pre-flight of a command's outputs, called once the inputs are read and before the
/// command writes anything (the packing cache included): an output that is a registered
/// input throws OutputIsInput, one file named for two outputs std::runtime_error, as the
/// commit would. The outputs are kept for the process: a later commit of an output under
/// another role (the packing cache at the path of -o) throws OutputIsInput too, before it
/// writes.
void check_outputs(const std::vector<NamedOutput>& outputs);

/// The outputs of one command, staged in memory and committed together or none. On a
/// failure of any of them, commit() removes every temporary, every file it had already
/// put in place (restoring the file that was there before) and every folder it created,
/// and throws std::runtime_error with one line naming the path.
class OutputSet {
  public:
    /// Stages `content` for `path` ("-" or "" = standard output). Nothing is written yet.
    /// `role` names the output in messages (the option: "-o", "--waveform").
    void add(std::string path, std::string content, std::string role = "-o");
    /// Stages a folder to create, with its parents, before the files in it (`--out DIR`).
    void add_folder(std::string path, std::string role = "--out");
    /// Writes every staged output: temporaries of the regular files first, then the
    /// streams and devices in place, then the renames. Empties the set on success.
    /// Before anything is written, every output and folder is compared with the
    /// registered inputs (OutputIsInput). A failure's message names the output's role:
    /// "cannot write PATH (--waveform): why".
    void commit();

    std::size_t size() const { return files_.size(); }

  private:
    void commit_staged(); ///< commit()'s work; its messages get their roles in commit()
    struct Staged {
        std::string path;
        std::string content;
        std::string role;
    };
    std::vector<Staged> files_;
    std::vector<Staged> folders_; ///< no content
};

/// Writes `content` to `path` as a set of one (see OutputSet). Throws
/// std::runtime_error naming the path.
void write_file_atomically(const std::string& path, std::string_view content,
                           std::string role = "-o");

/// Throws std::runtime_error if a number meant for a report is NaN or infinite:
/// non-finite values never reach a report. `what` names the quantity.
double finite_or_throw(double value, const char* what);

} // namespace rockshed::files
