// One configuration's TM set (issue 4): a propeller (blade variant, k_scale/m_scale), a trim law or a
// fixed pitch, the pulse and the simulation settings, over a list of flight speeds. Each speed is an
// independent point (trimmed from the same first guess, so a point does not depend on the order or the
// thread it is computed in); the set is assembled from its points into a TM file.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "whirl/identify/identify.hpp"
#include "whirl/sim/blade.hpp"
#include "whirl/tm_file.hpp"

namespace whirl::identify {

// Where the half-amplitude linearity check runs (issue 4: "on request or by default for one V").
enum class LinearityCheck { None, One, All };  // One: at the speed nearest V_D
LinearityCheck parseLinearityCheck(const std::string& s);  // "none" | "one" | "all"; throws whirl::Error
const char* toString(LinearityCheck l);

struct ConfigSpec {
    std::string name;             // file stem of the TM file in a sweep
    std::string model_file;       // provenance
    sim::PropellerDefinition prop;  // k_scale / m_scale applied
    IdentifySettings set;         // blade model, pulse, rho, accuracy (set.linearity is ignored: see linearity)
    std::string trim;             // windmill | power | tq; empty: fixed pitch
    double pitch_075 = 0;         // rad, fixed pitch when trim is empty
    std::vector<double> v;        // m/s, strictly increasing
    LinearityCheck linearity = LinearityCheck::One;

    // Canonical text of every input that determines the TMs (model text, scales, blade model, pulse,
    // simulation, trim, speeds): recorded in the TM file and hashed for the sweep's cache.
    std::string describe() const;
    std::string inputsHash() const;          // FNV-1a of describe()
    // The key of one point: everything of describe() that determines speed iv's TM, i.e. without the other
    // speeds (a point stays valid when speeds are added to the list).
    std::string pointInputs(std::size_t iv) const;
    bool linearityAt(std::size_t iv) const;  // run the linearity check at speed index iv
};

// Trim (when a law is given) and identify speed iv of the configuration.
PointTM identifyConfigPoint(const ConfigSpec& c, std::size_t iv);

// The TM set of the configuration from its points (points[i] at c.v[i]), with every attribute and the
// provenance filled (frame P, SI, not mass-removed).
tm::TransferMatrixSet assembleTmSet(const ConfigSpec& c, const std::vector<PointTM>& points);

// Speeds of one configuration's single-speed TM sets (same frequencies, model, units) joined into one set, in
// order; `inputs` becomes the set's inputs attribute.
tm::TransferMatrixSet joinSpeeds(const std::vector<tm::TransferMatrixSet>& parts, const std::string& inputs);

}  // namespace whirl::identify
