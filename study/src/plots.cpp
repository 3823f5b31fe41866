// Plot scripts run by the system's Python (whirl/study/plots.hpp).
#include "whirl/study/plots.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

namespace whirl::study {
namespace {
std::string pythonExe() { return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3"; }
}  // namespace

std::string plot(const PlotSetup& p, const std::string& script, const std::vector<std::string>& args) {
    const std::string& log = p.log;
    auto quoted = [](const std::string& a) {  // one shell word: single quotes, a ' inside as '\''
        std::string q = "'";
        for (char c : a) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    };
    std::string cmd = pythonExe() + " " + quoted(p.scripts_dir() + "/" + script);
    for (const auto& a : args) cmd += " " + quoted(a);
    cmd += " >>" + quoted(log) + " 2>&1";
    const int rc = std::system(cmd.c_str());
    if (rc == 0) return "";
    const int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
    return code == 2 ? "a Python package is missing (see " + log + ")" : fmt::format("{} failed (exit {}, see {})", script, code, log);
}

}  // namespace whirl::study
