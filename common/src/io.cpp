#include "whirl/io.hpp"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>
#include <fstream>
#include <system_error>

#include <fmt/format.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include "whirl/error.hpp"

namespace whirl {

namespace fs = std::filesystem;

std::string uniqueTempName(const std::string& path) {
    static std::atomic<unsigned long> counter{0};
    const auto tid = std::hash<std::thread::id>{}(std::this_thread::get_id()) % 1000000007ul;
    return fmt::format("{}.tmp.{}.{}.{}", path, static_cast<long>(::getpid()), tid, counter.fetch_add(1));
}

std::string normalOutputPath(const std::string& path) {
    if (path.empty()) return path;
    std::string s = fs::path(path).lexically_normal().string();
    while (s.size() > 1 && s.back() == '/') s.pop_back();
    return s.empty() ? std::string(".") : s;
}

void writeFileAtomic(const std::string& path, const std::string& content) {
    // POSIX calls, each result checked: a stream's close can lose the error of a full disk
    const std::string tmp = uniqueTempName(path);
    auto reason = [](int err) { return std::error_code(err, std::generic_category()).message(); };
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) throw Error(fmt::format("{}: cannot create the file ({})", path, reason(errno)));
    int err = 0;
    for (std::size_t done = 0; done < content.size();) {
        const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            err = n < 0 ? errno : EIO;
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    if (::close(fd) != 0 && err == 0) err = errno;
    if (err != 0) {
        ::unlink(tmp.c_str());
        throw Error(fmt::format("{}: cannot write the file ({})", path, reason(err)));
    }
    if (::rename(tmp.c_str(), path.c_str()) != 0) {
        err = errno;
        ::unlink(tmp.c_str());
        throw Error(fmt::format("{}: cannot move the temporary file into place ({})", path, reason(err)));
    }
}

namespace {
std::string markerOf(const fs::path& dir) {
    std::ifstream in(dir / kOutputMarker);
    std::string s;
    std::getline(in, s);
    return s;
}

// The path as the file system resolves it (symbolic links, "..", the working folder), for comparisons.
fs::path resolved(const std::string& p) {
    std::error_code ec;
    fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
    return ec ? fs::absolute(p).lexically_normal() : r;
}

bool sameFile(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (fs::exists(a, ec) && fs::exists(b, ec) && fs::equivalent(a, b, ec)) return true;  // hard links too
    return resolved(a) == resolved(b);
}

// The input of `rules` inside the folder `dir` (or at it), "" when none.
std::string inputInside(const std::string& dir, const OutputRules& rules) {
    const fs::path d = resolved(dir);
    for (const std::string& in : rules.inputs) {
        if (in.empty()) continue;
        const fs::path f = resolved(in);
        const auto rel = f.lexically_relative(d);
        if (!rel.empty() && *rel.begin() != "..") return in;
    }
    return {};
}

// Whether the folder holds entries other than Whirl's own hidden files (.whirl*: marker, locks).
bool holdsUserFiles(const fs::path& dir) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (it->path().filename().string().rfind(".whirl", 0) != 0) return true;
    return false;
}

// The checks StagedOutputDir and claimOutputFolder share (see io.hpp); replaced: the folder is replaced as a whole
// (StagedOutputDir), not written into.
void checkOutputFolder(const std::string& dir, const std::string& producer, const std::string& option, const OutputRules& rules,
                       const std::function<bool(const std::string&)>& previous, bool replaced) {
    if (dir.empty()) throw InputError("command line", 0, option, "give an output folder");
    std::error_code ec;
    const fs::path p(dir);
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
        throw InputError("command line", 0, option, "the output path exists and is not a folder", dir);
    if (const std::string in = inputInside(dir, rules); !in.empty())
        throw InputError("command line", 0, option,
                         fmt::format("the folder holds an input of this run ({}); Whirl never writes over its inputs: choose "
                                     "another folder",
                                     in),
                         dir);
    if (!fs::is_directory(p, ec) || !holdsUserFiles(p) || rules.force) return;
    const std::string m = markerOf(p);
    if (m == producer || (m.empty() && previous && previous(dir))) return;
    const char* force = replaced ? "give --force to replace it" : "give --force to write into it anyway";
    throw InputError("command line", 0, option,
                     m.empty() ? fmt::format("the folder exists and holds files that `{}` did not write; choose another folder, "
                                             "empty it, or {}",
                                             producer, force)
                               : fmt::format("the folder holds the output of `{}`, not of `{}`; choose another folder, or {}", m,
                                             producer, force),
                     dir);
}
}  // namespace

void checkOutputFile(const std::string& path, const std::string& option, const OutputRules& rules,
                     const std::function<bool(const std::string&)>& writtenByWhirl) {
    if (path.empty()) throw InputError("command line", 0, option, "give an output file");
    if (path.back() == '/') throw InputError("command line", 0, option, "names a folder (a trailing '/'): give a file name", path);
    std::error_code ec;
    const fs::path p(path);
    if (fs::is_directory(p, ec)) throw InputError("command line", 0, option, "is a folder: give a file name", path);
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec))
        throw InputError("command line", 0, option, fmt::format("the folder {} does not exist", parent.string()), path);
    for (const std::string& in : rules.inputs)
        if (!in.empty() && sameFile(path, in))
            throw InputError("command line", 0, option,
                             fmt::format("is an input of this run ({}); Whirl never overwrites its inputs: choose another file", in),
                             path);
    if (!fs::exists(p, ec)) return;
    if (!fs::is_regular_file(p, ec)) throw InputError("command line", 0, option, "exists and is not a regular file", path);
    if (rules.force || (writtenByWhirl && writtenByWhirl(path))) return;
    throw InputError("command line", 0, option,
                     "the file exists and was not written by Whirl (or is another kind of file); choose another name, or "
                     "give --force to replace it",
                     path);
}

bool firstLineStartsWith(const std::string& path, const std::string& prefix) {
    std::ifstream in(path, std::ios::binary);
    std::string s(prefix.size(), '\0');
    return in.read(s.data(), static_cast<std::streamsize>(s.size())) && s == prefix;
}

void claimOutputFolder(const std::string& path, const std::string& producer, const std::string& option, const OutputRules& rules,
                       const std::function<bool(const std::string&)>& previous) {
    const std::string dir = normalOutputPath(path);
    checkOutputFolder(dir, producer, option, rules, previous, false);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (!fs::is_directory(dir, ec))
        throw InputError("command line", 0, option, fmt::format("cannot create the folder ({})", ec.message()), dir);
    if (markerOf(dir) != producer) writeFileAtomic((fs::path(dir) / kOutputMarker).string(), producer + "\n");
}

StagedOutputDir::StagedOutputDir(const std::string& path, const std::string& producer, const std::string& option,
                                 const OutputRules& rules)
    : path_(normalOutputPath(path)), producer_(producer) {
    if (path_.empty()) throw InputError("command line", 0, option, "give an output folder");
    const fs::path p(path_);
    const std::string name = p.filename().string();
    if (name.empty() || name == "." || name == ".." || p == p.root_path())
        throw InputError("command line", 0, option, "name the output folder itself (it is replaced as a whole)", path);
    checkOutputFolder(path_, producer, option, rules, {}, true);
    std::error_code ec;
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    fs::create_directories(parent, ec);
    if (!fs::is_directory(parent, ec))
        throw InputError("command line", 0, option, "cannot create the folder that holds the output folder", parent.string());
    staging_ = uniqueTempName(path_);
    if (!fs::create_directory(staging_, ec) || ec)
        throw InputError("command line", 0, option,
                         fmt::format("cannot create a folder next to it ({}): is the parent folder writable?", ec.message()), path);
    try {
        writeFileAtomic((fs::path(staging_) / kOutputMarker).string(), producer + "\n");
    } catch (...) {
        fs::remove_all(staging_, ec);
        throw;
    }
}

StagedOutputDir::~StagedOutputDir() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(staging_, ec);
}

void StagedOutputDir::commit() {
    if (committed_) return;
    std::error_code ec;
    const fs::path p(path_);
    std::string old;
    if (fs::exists(p, ec)) {
        old = uniqueTempName(path_ + ".old");
        fs::rename(p, old, ec);
        if (ec) throw Error(fmt::format("{}: cannot move the previous output aside: {}", path_, ec.message()));
    }
    fs::rename(staging_, p, ec);
    if (ec) {
        const std::string why = ec.message();
        if (!old.empty()) fs::rename(old, p, ec);
        throw Error(fmt::format("{}: cannot move the new output into place: {}", path_, why));
    }
    committed_ = true;
    if (!old.empty()) fs::remove_all(old, ec);
}

FolderLock::FolderLock(const std::string& folder, const std::string& what, bool shared, const std::string& file) {
    std::error_code ec;
    fs::create_directories(folder, ec);
    const std::string path = (fs::path(folder) / file).string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(fmt::format("{}: cannot create the lock file {}", folder, path));
    if (::flock(fd_, (shared ? LOCK_SH : LOCK_EX) | LOCK_NB) != 0) {
        char buf[32] = {0};
        const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
        ::close(fd_);
        fd_ = -1;
        throw Error(fmt::format("{}: {} is already running in this folder ({}); wait for it to finish or use "
                                "another folder",
                                folder, what,
                                n > 0 ? "process " + std::string(buf, static_cast<std::size_t>(n))
                                      : std::string("shards of a job array, or a process that did not record its id")));
    }
    shared_ = shared;
    if (shared) return;  // several holders: no pid recorded
    const std::string pid = std::to_string(static_cast<long>(::getpid()));
    if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // the pid is only informative
    }
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) {
        if (!shared_ && ::ftruncate(fd_, 0) != 0) {
            // the pid is only informative
        }
        ::flock(fd_, LOCK_UN);
        ::close(fd_);
    }
}

}  // namespace whirl
