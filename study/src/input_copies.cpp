// Copies of a run's inputs and paths relative to the generated files (whirl/study/input_copies.hpp).
#include "whirl/study/input_copies.hpp"

#include <filesystem>

#include "whirl/checksum.hpp"
#include "whirl/io.hpp"
#include "whirl/yaml_text.hpp"

namespace whirl::study {
namespace fs = std::filesystem;

std::string relativeTo(const std::string& target, const std::string& from) {
    const fs::path base = fs::absolute(fs::path(from)).parent_path();
    return fs::absolute(fs::path(target)).lexically_normal().lexically_relative(base.lexically_normal()).string();
}

std::string copyInput(const std::string& file, const std::string& dir) {
    const std::string text = schema::readTextFile(file);
    fs::create_directories(dir + "/inputs");
    fs::path dst = fs::path(dir) / "inputs" / fs::path(file).filename();
    if (fs::exists(dst) && schema::readTextFile(dst.string()) != text)
        dst = fs::path(dir) / "inputs" / (fs::path(file).stem().string() + "-" + hashText(text).substr(0, 8) + fs::path(file).extension().string());
    if (!fs::exists(dst)) writeFileAtomic(dst.string(), text);
    return dst.string();
}

}  // namespace whirl::study
