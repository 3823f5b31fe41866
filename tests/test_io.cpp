// The output and error layer of whirl_common (io.hpp, error.hpp, numbers.hpp, limits.hpp, parallel.hpp):
//   * output paths: DIR/ is DIR (issue 11d); a staged output folder is replaced run after run;
//   * outputs never replace an input (any spelling, a symbolic or hard link) nor a file or folder Whirl did not
//     write, unless forced (issue 13);
//   * errors passed on from workers and C callbacks keep their class (exit code) and name the original (issue 15);
//   * numbers in text are decimal, whole and finite (issue 15); stated limits (issue 14).
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "whirl/error.hpp"
#include "whirl/io.hpp"
#include "whirl/limits.hpp"
#include "whirl/numbers.hpp"
#include "whirl/parallel.hpp"

using namespace whirl;
namespace fs = std::filesystem;

namespace {
class Scratch {
public:
    Scratch() {
        std::string t = (fs::temp_directory_path() / "whirl-io-XXXXXX").string();
        if (!::mkdtemp(t.data())) throw std::runtime_error("mkdtemp");
        dir_ = t;
    }
    ~Scratch() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path operator/(const std::string& s) const { return dir_ / s; }
    const fs::path& path() const { return dir_; }

private:
    fs::path dir_;
};

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
std::string get(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
std::size_t entries(const fs::path& d) { return static_cast<std::size_t>(std::distance(fs::directory_iterator(d), fs::directory_iterator())); }

// The rule of the InputError `f` throws ("" and a test failure when it throws none).
template <class F>
std::string inputErrorOf(F f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no InputError";
    return {};
}
}  // namespace

TEST(OutputPath, TrailingSlashAndDotsNameTheFolderItself) {
    EXPECT_EQ(normalOutputPath("out/"), "out");
    EXPECT_EQ(normalOutputPath("out//"), "out");
    EXPECT_EQ(normalOutputPath("out/."), "out");
    EXPECT_EQ(normalOutputPath("./out"), "out");
    EXPECT_EQ(normalOutputPath("a/../out/"), "out");
    EXPECT_EQ(normalOutputPath("/tmp/x/"), "/tmp/x");
    EXPECT_EQ(normalOutputPath("/"), "/");
    EXPECT_EQ(normalOutputPath("./"), ".");
    EXPECT_EQ(normalOutputPath(""), "");
}

TEST(StagedOutput, DirSlashIsReplacedRunAfterRunAndLeavesNothingBeside) {
    Scratch s;
    const std::string out = (s / "dmig").string() + "/";
    for (int run = 0; run < 3; ++run) {
        StagedOutputDir od(out, "whirl test");
        EXPECT_EQ(od.path(), (s / "dmig").string());
        put(fs::path(od.staging()) / "index.json", std::to_string(run));
        od.commit();
        EXPECT_EQ(get(s / "dmig" / "index.json"), std::to_string(run));
    }
    EXPECT_EQ(entries(s.path()), 1u) << "only dmig: no staging folder, no previous output left aside";
    EXPECT_EQ(get(s / "dmig" / kOutputMarker), "whirl test\n");
    // a run that fails (no commit) leaves the previous output and no staging folder
    {
        StagedOutputDir od(out, "whirl test");
        put(fs::path(od.staging()) / "index.json", "half");
    }
    EXPECT_EQ(get(s / "dmig" / "index.json"), "2");
    EXPECT_EQ(entries(s.path()), 1u);
    for (const char* self : {"./", ".", "..", "/"})
        EXPECT_NE(inputErrorOf([&] { StagedOutputDir od(self, "whirl test"); }).find("name the output folder"), std::string::npos)
            << self;
}

TEST(StagedOutput, UserFoldersAndFoldersHoldingAnInputAreRefused) {
    Scratch s;
    fs::create_directories(s / "mine");
    put(s / "mine" / "notes.txt", "mine");
    EXPECT_NE(inputErrorOf([&] { StagedOutputDir od((s / "mine").string(), "whirl test"); }).find("did not write"), std::string::npos);
    EXPECT_EQ(get(s / "mine" / "notes.txt"), "mine");
    // another producer's output
    {
        StagedOutputDir od((s / "other").string(), "whirl map");
        put(fs::path(od.staging()) / "map.csv", "x");
        od.commit();
    }
    EXPECT_NE(inputErrorOf([&] { StagedOutputDir od((s / "other").string(), "whirl test"); }).find("the output of `whirl map`"),
              std::string::npos);
    // forced: replaced as a whole
    {
        StagedOutputDir od((s / "mine").string(), "whirl test", "--out", OutputRules{{}, true});
        od.commit();
    }
    EXPECT_FALSE(fs::exists(s / "mine" / "notes.txt"));
    // a folder holding an input: never, not even forced (the input would go with the folder)
    fs::create_directories(s / "models");
    put(s / "models" / "m.yaml", "model");
    const OutputRules rules{{(s / "models" / "m.yaml").string()}, true};
    EXPECT_NE(inputErrorOf([&] { StagedOutputDir od((s / "models").string(), "whirl test", "--out", rules); }).find("holds an input"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { StagedOutputDir od((s / "models/./").string(), "whirl test", "--out", rules); }).find("holds an input"),
              std::string::npos);
    EXPECT_EQ(get(s / "models" / "m.yaml"), "model");
}

TEST(OutputFile, NeverAnInputNorAFileWhirlDidNotWrite) {
    Scratch s;
    const fs::path model = s / "model.yaml";
    put(model, "model");
    fs::create_symlink(model, s / "link.yaml");
    fs::create_hard_link(model, s / "hard.yaml");
    fs::create_directories(s / "sub");
    const auto no = [](const std::string&) { return false; };
    for (const std::string& out : {model.string(), (s / "sub" / ".." / "model.yaml").string(), (s / "link.yaml").string(),
                                   (s / "hard.yaml").string()}) {
        for (bool force : {false, true})
            EXPECT_NE(inputErrorOf([&] { checkOutputFile(out, "--out", OutputRules{{model.string()}, force}, no); })
                          .find("is an input of this run"),
                      std::string::npos)
                << out;
    }
    // a user's file: refused unless forced or recognised
    EXPECT_NE(inputErrorOf([&] { checkOutputFile((s / "hard.yaml").string(), "--out", OutputRules{}, no); }).find("--force"),
              std::string::npos);
    EXPECT_NO_THROW(checkOutputFile(model.string(), "--out", OutputRules{{}, true}, no));
    EXPECT_NO_THROW(checkOutputFile(model.string(), "--out", OutputRules{}, [](const std::string&) { return true; }));
    EXPECT_NO_THROW(checkOutputFile((s / "new.h5").string(), "--out", OutputRules{{model.string()}, false}, no));
    // a folder, a missing folder, a trailing slash
    EXPECT_NE(inputErrorOf([&] { checkOutputFile((s / "sub").string(), "--out", OutputRules{}, no); }).find("is a folder"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { checkOutputFile((s / "none" / "x.h5").string(), "--out", OutputRules{}, no); }).find("does not exist"),
              std::string::npos);
    EXPECT_NE(inputErrorOf([&] { checkOutputFile((s / "x.h5").string() + "/", "--out", OutputRules{}, no); }).find("names a folder"),
              std::string::npos);
    EXPECT_EQ(get(model), "model");
    // Whirl's CSV files say so in their first line
    put(s / "a.csv", "# whirl simulate 0.1\nt\n");
    EXPECT_TRUE(firstLineStartsWith((s / "a.csv").string(), "# whirl simulate"));
    EXPECT_FALSE(firstLineStartsWith(model.string(), "# whirl simulate"));
    EXPECT_FALSE(firstLineStartsWith((s / "missing").string(), "# whirl"));
}

TEST(OutputFolder, ClaimedInPlaceOnlyWhenWhirlsOrEmptyOrForced) {
    Scratch s;
    const std::string sweep = (s / "sweep").string() + "/";
    claimOutputFolder(sweep, "whirl sweep", "--out", OutputRules{});
    EXPECT_EQ(get(s / "sweep" / kOutputMarker), "whirl sweep\n");
    put(s / "sweep" / "manifest.json", "{}");
    EXPECT_NO_THROW(claimOutputFolder(sweep, "whirl sweep", "--out", OutputRules{}));  // its own: resumed
    EXPECT_NE(inputErrorOf([&] { claimOutputFolder(sweep, "whirl run", "--out", OutputRules{}); }).find("the output of `whirl sweep`"),
              std::string::npos);
    // a folder with only Whirl's hidden files (a lock of a run that just started) is free
    fs::create_directories(s / "fresh");
    put(s / "fresh" / ".whirl.lock", "");
    EXPECT_NO_THROW(claimOutputFolder((s / "fresh").string(), "whirl sweep", "--out", OutputRules{}));
    // a user's folder: refused; written into when forced (its files stay); an older Whirl's output recognised
    fs::create_directories(s / "mine");
    put(s / "mine" / "notes.txt", "mine");
    const std::string msg = inputErrorOf([&] { claimOutputFolder((s / "mine").string(), "whirl sweep", "--out", OutputRules{}); });
    EXPECT_NE(msg.find("write into it anyway"), std::string::npos) << msg;
    EXPECT_NO_THROW(claimOutputFolder((s / "mine").string(), "whirl sweep", "--out", OutputRules{},
                                      [](const std::string& d) { return fs::exists(d + "/notes.txt"); }));
    claimOutputFolder((s / "mine").string(), "whirl sweep", "--out", OutputRules{{}, true});
    EXPECT_EQ(get(s / "mine" / "notes.txt"), "mine");
    // a file
    put(s / "file", "x");
    EXPECT_NE(inputErrorOf([&] { claimOutputFolder((s / "file").string(), "whirl sweep", "--out", OutputRules{}); }).find("is not a folder"),
              std::string::npos);
}

TEST(WriteFile, AFailedWriteNamesTheFileAndTheReasonAndLeavesNothing) {
    Scratch s;
    writeFileAtomic((s / "a.txt").string(), "first");
    writeFileAtomic((s / "a.txt").string(), "second");
    EXPECT_EQ(get(s / "a.txt"), "second");
    try {
        writeFileAtomic((s / "none" / "a.txt").string(), "x");
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("none/a.txt: cannot create the file (No such file or directory)"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(entries(s.path()), 1u);
}

TEST(ErrorChain, ExceptionsPassedOnKeepTheirClassAndText) {
    auto passedOn = [](std::exception_ptr p) -> std::exception_ptr {
        try {
            rethrowWithContext(p, "sweep: rigid V = 100.00 m/s");
        } catch (...) {
            return std::current_exception();
        }
        return nullptr;
    };
    auto ptr = [](auto e) { return std::make_exception_ptr(e); };
    // an input error stays itself: exit 2, its own message (it names the input)
    try {
        std::rethrow_exception(passedOn(ptr(InputError("m.yaml", 3, "k", "must be > 0"))));
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "m.yaml:3: key 'k': must be > 0");
        EXPECT_EQ(exitCodeOf(e), 2);
        EXPECT_FALSE(isInternal(e));
    } catch (...) {
        ADD_FAILURE() << "not an InputError";
    }
    // an Error gets the context and carries the original
    try {
        std::rethrow_exception(passedOn(ptr(Error("trim: KINSOL did not converge"))));
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "sweep: rigid V = 100.00 m/s: trim: KINSOL did not converge");
        EXPECT_EQ(exitCodeOf(e), 1);
        EXPECT_FALSE(isInternal(e));
        const auto* n = dynamic_cast<const std::nested_exception*>(&e);
        ASSERT_NE(n, nullptr);
        EXPECT_THROW(n->rethrow_nested(), Error);
    }
    // a library's exception is an internal error, with the context
    try {
        std::rethrow_exception(passedOn(ptr(std::out_of_range("vector::at"))));
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "sweep: rigid V = 100.00 m/s: vector::at");
        EXPECT_TRUE(isInternal(e));
    }
    // twice passed on (a point of a sweep, then its rank): still the original's class
    try {
        std::rethrow_exception(passedOn(passedOn(ptr(std::bad_alloc()))));
    } catch (const Error& e) {
        EXPECT_EQ(exitCodeOf(e), 1);
        EXPECT_TRUE(isInternal(e));
    }
    // an InputError nested in an Error (thrown so by other code) still exits 2
    try {
        try {
            throw InputError("f", 0, "", "bad");
        } catch (...) {
            std::throw_with_nested(Error("while reading"));
        }
    } catch (const Error& e) {
        EXPECT_EQ(exitCodeOf(e), 2);
    }
    EXPECT_EQ(exitCodeOf(std::runtime_error("x")), 1);
    EXPECT_TRUE(isInternal(std::runtime_error("x")));
}

TEST(ErrorChain, ParallelForRethrowsTheLowestFailingIndexAsThrown) {
    for (int threads : {1, 2, 4, 8}) {
        std::atomic<int> ran{0};
        try {
            parallelFor(
                64, threads,
                [&](std::size_t j) {
                    ++ran;
                    if (j == 5) throw InputError("m.yaml", 7, "k", "point 5");
                    if (j == 9) throw Error("point 9");
                },
                1);
            ADD_FAILURE() << "no exception";
        } catch (const InputError& e) {
            EXPECT_EQ(e.line(), 7) << threads << " threads";
        } catch (const std::exception& e) {
            ADD_FAILURE() << threads << " threads: " << e.what();
        }
        EXPECT_LT(ran.load(), 64) << "no new index after a failure";
    }
}

TEST(Numbers, DecimalWholeAndFinite) {
    double v = 0;
    for (const char* ok : {"1", "-2.5", "+3e2", "1.", ".5", "1e-3", " 7 ", "1E5"}) EXPECT_TRUE(parseReal(ok, v)) << ok;
    EXPECT_TRUE(parseReal("+3e2", v));
    EXPECT_EQ(v, 300.0);
    for (const char* bad : {"", " ", "0x10", "0x1p3", "nan", "inf", "-inf", "infinity", "1e400", "1.5abc", "1,5", "+-1", "++1", "+", "e5",
                            "1 2"})
        EXPECT_FALSE(parseReal(bad, v)) << bad;
    EXPECT_FALSE(parseReal(std::string("1.5\0" "99", 6), v)) << "a NUL byte ends no number";
    long long n = 0;
    EXPECT_TRUE(parseInteger("010", n));
    EXPECT_EQ(n, 10) << "decimal, not octal";
    EXPECT_TRUE(parseInteger("-42", n));
    EXPECT_EQ(n, -42);
    for (const char* bad : {"0x10", "1.0", "1e3", "", "12a", "99999999999999999999"}) EXPECT_FALSE(parseInteger(bad, n)) << bad;
}

TEST(Limits, CountsBeyondTheStatedLimitAreInputErrorsNamingTheOption) {
    EXPECT_NO_THROW(limits::checkCount(10001, limits::kMaxSpeeds, "airspeeds", "command line", 0, "--v-range"));
    try {
        limits::checkCount(4e8, limits::kMaxMapPoints, "grid points", "command line", 0, "--grid");
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), "--grid");
        EXPECT_NE(std::string(e.what()).find("at most 1000000 grid points"), std::string::npos) << e.what();
    }
    EXPECT_THROW(limits::checkCount(std::nan(""), 10, "x", "f", 0, "k"), InputError);
}
