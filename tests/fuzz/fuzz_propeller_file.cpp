// libFuzzer target: propeller and blade model files (YAML, kind: propeller | blade) through the schema
// layer's text entry point propeller::parseModelText (what propeller::loadPropeller and `whirl describe` read).
#include "fuzz_util.hpp"
#include "whirl/propeller/model_file.hpp"
#include "whirl/sim/blade_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    whirl::fuzz::expectOnlyWhirlErrors([&] {
        const whirl::propeller::ModelFile m = whirl::propeller::parseModelText(whirl::fuzz::text(data, size), "fuzz.yaml");
        // a file that passes is usable: the discretisation of its blade must not fail in other ways
        (void)whirl::sim::discretiseBlade(m.blade, m.propeller ? m.propeller->collectiveFor(m.propeller->nominal_pitch_075) : 0.0);
    });
    return 0;
}
