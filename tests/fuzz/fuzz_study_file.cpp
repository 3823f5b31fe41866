// libFuzzer target: study files (YAML, kind: study; the study library) through study::loadStudy and
// study::studyConfigs. The study is written into a scratch folder that holds copies of models/propeller.yaml
// and models/2dof.yaml, so `propeller_file: propeller.yaml` / `structure_file: 2dof.yaml` resolve.
#include "fuzz_util.hpp"
#include "whirl/study/study_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::filesystem::path file = [] {
        const auto& d = whirl::fuzz::scratchDir();
        for (const char* m : {"propeller.yaml", "2dof.yaml"})
            std::filesystem::copy_file(std::filesystem::path(WHIRL_MODELS_DIR) / m, d / m,
                                       std::filesystem::copy_options::overwrite_existing);
        return d / "study.yaml";
    }();
    whirl::fuzz::writeBytes(file, data, size);
    whirl::fuzz::expectOnlyWhirlErrors([&] {
        const whirl::study::Study s = whirl::study::loadStudy(file.string());
        (void)whirl::study::studyConfigs(s, false);
        (void)whirl::study::studyConfigs(s, true);
    });
    return 0;
}
