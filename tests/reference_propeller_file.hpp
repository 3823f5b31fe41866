// Shared by the propeller tests: the reference propeller (models/propeller.yaml) as whirl_propeller reads it, and the
// tests' own reading of its stations. whirl_propeller only (no Simbody); reference_propeller.hpp adds the simulation.
#pragma once

#include <cstddef>

#include "whirl/propeller/model_file.hpp"

namespace whirl::test {

inline const propeller::PropellerDefinition& referencePropeller() {
    static const propeller::PropellerDefinition p = propeller::loadPropeller(WHIRL_SOURCE_DIR "/models/propeller.yaml");
    return p;
}

// A station quantity get(station) linearly interpolated at radius r (held beyond the tip): the tests' own
// reading of the model's stations, independent of BladeDefinition's accessors.
template <class Get>
double stationLinear(const whirl::propeller::PropellerDefinition& p, double r, Get get) {
    const auto& st = p.blade.stations;
    for (std::size_t i = 0; i + 1 < st.size(); ++i)
        if (r <= st[i + 1].r) return get(st[i]) + (r - st[i].r) / (st[i + 1].r - st[i].r) * (get(st[i + 1]) - get(st[i]));
    return get(st.back());
}

}  // namespace whirl::test
