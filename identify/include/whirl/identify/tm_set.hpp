// One configuration's TM set (issue 4): a propeller (blade variant, k_scale/m_scale), a trim law or a
// fixed pitch, the pulse and the simulation settings, over a list of flight speeds. Each speed is an
// independent point (trimmed from the same first guess, so a point does not depend on the order or the
// thread it is computed in); the set is assembled from its points into a TM file.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "whirl/identify/identify.hpp"
#include "whirl/propeller/description.hpp"
#include "whirl/tm/file.hpp"

namespace whirl::identify {

// Where the half-amplitude linearity check runs (issue 4: "on request or by default for one V").
enum class LinearityCheck { None, One, All };  // One: at the speed nearest V_D
LinearityCheck parseLinearityCheck(const std::string& s);  // "none" | "one" | "all"; throws whirl::Error
const char* toString(LinearityCheck l);

// The version of the identification's numerics: part of every key of a TM set and of its points (ConfigSpec::describe,
// pointInputs), so that a sweep never reuses point files that other numerics computed. Raise it with every change of
// Whirl that changes a TM for the same inputs (strip model, integration, sampling, linearisation, trim, FFT).
inline constexpr int kNumericsVersion = 1;

struct ConfigSpec {
    std::string name;             // file stem of the TM file in a sweep
    std::string model_file;       // provenance
    propeller::PropellerDefinition prop;  // k_scale / m_scale applied
    IdentifySettings set;         // blade model, pulse, rho, accuracy (set.linearity is ignored: see linearity)
    std::string trim;             // windmill | power | tq; empty: fixed pitch
    double pitch_075 = 0;         // rad, fixed pitch when trim is empty
    std::vector<double> v;        // m/s, strictly increasing
    LinearityCheck linearity = LinearityCheck::One;

    // every field, once (whirl/fields.hpp): the keys below are generated from this table and the tables of the
    // settings structs it holds (PropellerDefinition, IdentifySettings with SimSettings and PulseSettings)
    template <class Self, class V>
    static void fields(Self& s, V&& v) {
        using fields::Role;
        v("name", s.name, Role::Provenance); v("model_file", s.model_file, Role::Provenance);
        v("prop", s.prop, Role::InputHashed); v("set", s.set, Role::Input); v("trim", s.trim, Role::Input);
        v("pitch_075", s.pitch_075, Role::Input); v("v", s.v, Role::PerPoint); v("linearity", s.linearity, Role::PerPoint);
    }

    // Canonical text of every input that determines the TMs: the numerics version, the TM file format and every
    // field of role Input (InputHashed: the propeller as the hash of all its fields and its model text), generated
    // from the field tables, then the linearity check and the speeds. Recorded in the TM file and hashed for the
    // sweep's cache.
    std::string describe(int numerics_version = kNumericsVersion) const;
    std::string inputsHash() const;          // FNV-1a of describe()
    // The key of one point: describe() without the other speeds (a point stays valid when speeds are added to the
    // list), with the point's speed and whether it runs the linearity check.
    std::string pointInputs(std::size_t iv, int numerics_version = kNumericsVersion) const;
    bool linearityAt(std::size_t iv) const;  // run the linearity check at speed index iv
};

// The checks of a configuration before its first simulation: the attributes of its TM file in range
// (tm::TransferMatrixSet::validateAttributes; rho = 0 is a vacuum TM) and a trim law only with air. whirl::Error
// naming the configuration. `whirl identify` and sweeps call it, so that bad settings never cost a simulation.
void checkConfig(const ConfigSpec& c);

// Trim (when a law is given) and identify speed iv of the configuration.
PointTM identifyConfigPoint(const ConfigSpec& c, std::size_t iv);

// The TM set of the configuration from its points (points[i] at c.v[i]), with every attribute and the
// provenance filled (frame P, SI, not mass-removed); the plausibility warnings of the propeller at the configuration's
// speeds (propeller/plausibility.hpp) are recorded in its operations, each prefixed with kInputWarning.
tm::TransferMatrixSet assembleTmSet(const ConfigSpec& c, const std::vector<PointTM>& points);

// Speeds of one configuration's single-speed TM sets (same frequencies, model, units) joined into one set, in
// order; `inputs` becomes the set's inputs attribute.
tm::TransferMatrixSet joinSpeeds(const std::vector<tm::TransferMatrixSet>& parts, const std::string& inputs);

}  // namespace whirl::identify
