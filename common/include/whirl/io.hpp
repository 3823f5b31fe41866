// Output helpers: atomic writes (temp file + rename, nothing half-written), output files and folders that never
// replace an input or a user's file, and the version string every output records (content hashes: checksum.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>


namespace whirl {

// The one form of an output path: lexically normal and without a trailing separator ("out/", "out/." and
// "./out" are "out"; "/" stays "/"), so that `--out DIR/` (shell completion adds the slash) names DIR itself.
std::string normalOutputPath(const std::string& path);

// Write `content` to `path` atomically: write a temporary PATH.tmp.PID.TID.N (unique per process, thread and
// call), rename it over PATH. A failed write (a full disk: ENOSPC, a file size limit: EFBIG) removes the
// temporary and throws whirl::Error "PATH: cannot write the file (REASON)".
void writeFileAtomic(const std::string& path, const std::string& content);
// A temporary name next to `path`, unique per process, thread and call (for writers that rename into place).
std::string uniqueTempName(const std::string& path);

// What an output of a run must not replace (resolved with std::filesystem::weakly_canonical, so that two
// spellings of one file are one): the run's input files. `force`: a file or folder that Whirl did not write may
// be replaced (never an input).
struct OutputRules {
    std::vector<std::string> inputs;
    bool force = false;
};

// Checks, before any computation, that the single output file `path` (option `option`) may be written: not a
// folder, its folder exists, not one of rules.inputs (never, whatever rules.force), and either absent or a file
// `writtenByWhirl` recognises (e.g. a TM file, tm::isTmFile) unless rules.force. Throws whirl::InputError
// naming `option` and the rule broken.
void checkOutputFile(const std::string& path, const std::string& option, const OutputRules& rules,
                     const std::function<bool(const std::string&)>& writtenByWhirl);
// Whether the first line of the text file `path` starts with `prefix` (Whirl's CSV files start "# whirl ...").
bool firstLineStartsWith(const std::string& path, const std::string& prefix);

// The marker file of Whirl's output folders: it names the producer ("whirl flutter", "whirl sweep", ...).
inline constexpr const char* kOutputMarker = ".whirl-output";

// An output folder that a run writes into in place (a resumable sweep, `whirl run`): checked before any
// computation and claimed (created, the marker written). Refused with a whirl::InputError naming `option`: a
// path that is a file; a folder that holds an input of the run (rules.inputs: a run must not write beside its
// inputs); a folder that holds files not written by `producer` (no marker, and `previous` does not recognise it
// as an output of an older Whirl; or another producer's marker) unless rules.force. Whirl's own hidden files
// (.whirl*) do not count.
void claimOutputFolder(const std::string& path, const std::string& producer, const std::string& option, const OutputRules& rules,
                       const std::function<bool(const std::string&)>& previous = {});

// An output folder written as a whole. The constructor checks, before any computation, that `path` can be
// used: not an existing file, writable parent, not holding an input of the run (rules.inputs: the folder is
// replaced as a whole), and either absent, empty, or a previous output of the same producer (it holds the
// marker file naming the producer); any other folder is refused with a whirl::InputError naming `option` (a
// user's files are never overwritten) unless rules.force. Results are written into staging(); commit() swaps
// the staging folder in place of `path` (the previous output is removed only then), so a killed run leaves the
// previous results untouched and never mixes two runs. Without commit() the destructor removes the staging folder.
class StagedOutputDir {
public:
    StagedOutputDir(const std::string& path, const std::string& producer, const std::string& option = "--out",
                    const OutputRules& rules = {});
    ~StagedOutputDir();
    StagedOutputDir(const StagedOutputDir&) = delete;
    StagedOutputDir& operator=(const StagedOutputDir&) = delete;
    const std::string& staging() const { return staging_; }
    const std::string& path() const { return path_; }
    void commit();

private:
    std::string path_, producer_, staging_;
    bool committed_ = false;
};

// An exclusive advisory lock (flock) on FOLDER/.whirl.lock, held for the object's life: a second process that
// tries to lock the same folder gets a whirl::Error naming the folder and `what` (e.g. "a sweep") and the pid
// that holds it; the lock is released by the kernel when the holder dies (kill -9 included). shared: a shared
// lock (several cooperating processes, e.g. the shards of one job array; an exclusive holder refuses them and
// they refuse it); `file` names another lock file in the folder (e.g. one per shard).
class FolderLock {
public:
    FolderLock(const std::string& folder, const std::string& what, bool shared = false, const std::string& file = ".whirl.lock");
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

private:
    int fd_ = -1;
    bool shared_ = false;
};

const char* version();  // Whirl version, e.g. "0.1.0"

}  // namespace whirl
