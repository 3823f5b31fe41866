// Declarations of the model-file keys (propeller and blade files) and their parsing into
// PropellerDefinition / BladeDefinition with the semantic checks the schema cannot express.
#include <cmath>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/sim/blade.hpp"
#include "whirl/yaml_text.hpp"

namespace whirl::sim {
using schema::Record;
using schema::Schema;

namespace {

const Schema& stationSchema() {
    static const Schema s = [] {
        Schema s("station",
                 "One station of the blade's reference description (section frame S about the pitch axis, see "
                 "README 'Conventions'). Properties are interpolated linearly between stations. Give either the "
                 "engineering properties (EA ... GA_lag, offsets) or `stiffness_matrix`; either mass, i_flap, "
                 "i_lag (and cg offsets) or `mass_matrix`.");
        s.real("r", "m", "Radius of the station on the pitch axis, from the propeller axis").req().nonNegative();
        s.real("chord", "m", "Chord length").req().positive();
        s.angle("twist", "Twist added to the collective pitch: blade angle beta = pitch + twist").def(0.0).atLeast(-90).atMost(90);
        s.real("thickness", "-", "Thickness-to-chord ratio t/c (documentation and plausibility only)").positive().less(1.0);
        s.real("pitch_axis", "-", "Chordwise position of the pitch axis, fraction of chord from the leading edge").def(0.25).atLeast(0).atMost(1);
        s.real("EA", "N", "Axial stiffness").positive();
        s.real("EI_flap", "N m^2", "Flatwise bending stiffness (about the chord line s2)").positive();
        s.real("EI_lag", "N m^2", "Edgewise bending stiffness (about the normal s3)").positive();
        s.real("GJ", "N m^2", "Torsional stiffness (about the shear centre)").positive();
        s.real("GA_flap", "N", "Shear stiffness kGA for shear along s3 (flatwise)").positive();
        s.real("GA_lag", "N", "Shear stiffness kGA for shear along s2 (edgewise)").positive();
        s.real("mass", "kg/m", "Mass per unit length").positive();
        s.real("i_flap", "kg m", "Section mass moment of inertia per length about the chord line through the CM (int rho s3^2)").nonNegative();
        s.real("i_lag", "kg m", "Section mass moment of inertia per length about the normal through the CM (int rho s2^2)").nonNegative();
        s.real("cg_chord", "m", "Centre of mass offset from the pitch axis along s2 (+ towards the leading edge)").def(0.0);
        s.real("cg_normal", "m", "Centre of mass offset from the pitch axis along s3").def(0.0);
        s.real("ea_chord", "m", "Elastic axis (tension centre) offset from the pitch axis along s2").def(0.0);
        s.real("ea_normal", "m", "Elastic axis (tension centre) offset from the pitch axis along s3").def(0.0);
        s.real("sc_chord", "m", "Shear centre offset from the pitch axis along s2").def(0.0);
        s.real("sc_normal", "m", "Shear centre offset from the pitch axis along s3").def(0.0);
        s.matrix("stiffness_matrix", "SI", 6, 6,
                 "Full 6x6 section stiffness about the pitch axis in S, strains [eps, gamma2, gamma3, kappa1, kappa2, "
                 "kappa3] (replaces EA ... sc_normal)");
        s.matrix("mass_matrix", "SI", 6, 6,
                 "Full 6x6 section mass matrix about the pitch axis in S acting on [u1, u2, u3, th1, th2, th3] rates "
                 "(replaces mass, i_flap, i_lag, cg_*)");
        return s;
    }();
    return s;
}

const Schema& bladeSchema() {
    static const Schema s = [] {
        Schema s("blade",
                 "A blade: the reference description (stations along the radius) and its discretisation settings. "
                 "The discretisation is separate and logged by `whirl describe`.");
        s.objects("stations", stationSchema(), "Stations along the radius, increasing r, at least 2").req();
        s.integer("n_elements", "Number of Timoshenko beam elements (nodes = n_elements + 1), thesis §3.1.1").def(25.0).atLeast(1).atMost(400);
        s.real("k_scale", "-", "Multiplies every section stiffness (thesis §3.1.2)").def(1.0).positive();
        s.real("m_scale", "-", "Multiplies every section mass property (thesis §3.1.2)").def(1.0).positive();
        s.real("damping_ratio", "-", "Structural damping ratio applied to every blade mode").def(0.005).nonNegative().less(1.0);
        return s;
    }();
    return s;
}

const Schema& hubSchema() {
    static const Schema s = [] {
        Schema s("hub", "Hub (rotating part other than the blades), about the hub centre.");
        s.real("mass", "kg", "Hub mass").def(0.0).nonNegative();
        s.real("polar_inertia", "kg m^2", "Hub inertia about the propeller axis").def(0.0).nonNegative();
        s.real("transverse_inertia", "kg m^2", "Hub inertia about a diameter").def(0.0).nonNegative();
        return s;
    }();
    return s;
}

const Schema& propellerSchema() {
    static const Schema s = [] {
        Schema s("propeller", "Global propeller data (frame P, README 'Conventions').");
        s.integer("n_blades", "Number of blades (equally spaced)").req().atLeast(1).atMost(16);
        s.choice("rotation", {"minus_x", "plus_x"},
                 "Rotation sense: direction of the rotation vector along the propeller axis x_P (minus_x = clockwise "
                 "seen from the front, the thesis' propeller)")
            .def("minus_x");
        s.real("omega", "rad/s", "Constant rotational speed").req().positive();
        s.angle("nominal_pitch_075", "Blade angle at 0.75 R used for modal analysis and description when no trim is given").def(0.0).atLeast(-30).atMost(90);
        s.real("extra_polar_inertia", "kg m^2",
               "I_p,add: additional rotating inertia on the hub in the multibody model (normally 0: added in the "
               "flutter equation as a gyroscopic matrix, thesis §3.1.1)")
            .def(0.0).nonNegative();
        s.boolean("keep_polar_inertia",
                  "With m_scale != 1, keep the propeller's total polar inertia at its nominal value (thesis §3.1.2)")
            .def(true);
        s.object("hub", hubSchema(), "Hub mass properties");
        return s;
    }();
    return s;
}

const Schema& aeroSchema() {
    static const Schema s = [] {
        Schema s("aero", "Strip-theory aerodynamics of the blades (thesis §3.1.1).");
        s.integer("n_strips", "Number of strips per blade, equal width from root to tip").def(12.0).atLeast(1).atMost(200);
        s.real("cl_alpha", "1/rad", "Lift-curve slope").def(2 * kPi).positive();
        s.real("cl_max", "-", "Lift coefficient limit |C_L| <= cl_max").def(1.5).positive();
        s.real("cd_min", "-", "Profile drag coefficient").def(0.15).nonNegative();
        return s;
    }();
    return s;
}

const Schema& operatingSchema() {
    static const Schema s = [] {
        Schema s("operating", "Operating conditions and trim-law parameters (thesis §3.1.3).");
        s.real("v_dive", "m/s", "Dive speed V_D; speed ranges are given in multiples of it").def(142.0).positive();
        s.real("rho", "kg/m^3", "Air density; default 1.255 kg/m^3: the thesis' sea-level value (§3.1.3), not ISA's 1.225").def(kThesisSeaLevelRho_kg_m3).positive();
        s.real("p_max", "W", "Maximum shaft power of the power trim").def(500e3).positive();
        s.real("power_ramp_fraction", "-", "Power at power_ramp_v0 as a fraction of p_max").def(0.2).positive().atMost(1);
        s.real("power_ramp_v0", "-", "Start of the linear power ramp, x V_D").def(0.2).nonNegative();
        s.real("power_ramp_v1", "-", "End of the ramp (full power from here), x V_D").def(0.35).positive();
        s.real("t_over_q", "m^2", "Thrust over dynamic pressure of the T/q trim").def(0.2851).positive();
        return s;
    }();
    return s;
}

}  // namespace

const schema::Schema& propellerFileSchema() {
    static const Schema s = [] {
        Schema s("propeller file", "A propeller model file (`kind: propeller`), e.g. models/propeller.yaml.");
        s.choice("kind", {"propeller"}, "File kind").req();
        s.text("name", "Short name of the model").req();
        s.text("description", "Free text: origin, rationale, calibration").def("");
        s.object("propeller", propellerSchema(), "Global propeller data").req();
        s.object("blade", bladeSchema(), "The blade (all blades are identical)").req();
        s.object("aero", aeroSchema(), "Blade aerodynamics");
        s.object("operating", operatingSchema(), "Operating conditions and trim laws");
        return s;
    }();
    return s;
}

const schema::Schema& bladeFileSchema() {
    static const Schema s = [] {
        Schema s("blade file", "A standalone blade (`kind: blade`), e.g. models/examples/uniform_cantilever.yaml.");
        s.choice("kind", {"blade"}, "File kind").req();
        s.text("name", "Short name of the model").req();
        s.text("description", "Free text").def("");
        s.object("blade", bladeSchema(), "The blade").req();
        return s;
    }();
    return s;
}

std::vector<const schema::Schema*> modelFileSchemas() { return {&propellerFileSchema(), &bladeFileSchema()}; }

// ------------------------------------------------------------------------------------------------

namespace {

Mat6 readMatrix6(const Record& st, const std::string& key) {
    auto m = st.matrix(key);
    Mat6 out{};
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) out[i][j] = m[i][j];
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < i; ++j) {
            const double a = out[i][j], b = out[j][i];
            if (std::abs(a - b) > 1e-9 * (std::abs(a) + std::abs(b)) + 1e-300)
                st.failItem(key, i, fmt::format("must be symmetric (entry [{}][{}] != [{}][{}])", i, j, j, i),
                        fmt::format("{:g} vs {:g}", a, b));
        }
    // positive definiteness by Cholesky (plain, 6x6)
    double L[6][6] = {};
    for (int j = 0; j < 6; ++j) {
        double d = out[j][j];
        for (int k = 0; k < j; ++k) d -= L[j][k] * L[j][k];
        if (!(d > 0)) st.fail(key, "must be positive definite");
        L[j][j] = std::sqrt(d);
        for (int i = j + 1; i < 6; ++i) {
            double v = out[i][j];
            for (int k = 0; k < j; ++k) v -= L[i][k] * L[j][k];
            L[i][j] = v / L[j][j];
        }
    }
    return out;
}

// 6x6 stiffness about the pitch axis from engineering properties and offsets (tension centre t, shear
// centre q): strains at the tension/shear centres = A * strains at the pitch axis,
//   eps_t = eps + t3 kappa2 - t2 kappa3;  gamma2_q = gamma2 - q3 kappa1;  gamma3_q = gamma3 + q2 kappa1,
// and C_ref = A^T diag(EA, GA_lag, GA_flap, GJ, EI_flap, EI_lag) A.
Mat6 stiffnessFromProperties(const Station& s) {
    double A[6][6] = {};
    for (int i = 0; i < 6; ++i) A[i][i] = 1;
    A[0][4] = s.ea_normal;
    A[0][5] = -s.ea_chord;
    A[1][3] = -s.sc_normal;
    A[2][3] = s.sc_chord;
    const double d[6] = {s.EA, s.GA_lag, s.GA_flap, s.GJ, s.EI_flap, s.EI_lag};
    Mat6 C{};
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            double v = 0;
            for (int k = 0; k < 6; ++k) v += A[k][i] * d[k] * A[k][j];
            C[i][j] = v;
        }
    return C;
}

// Section mass matrix about the pitch axis: [[m I, -m [c]x], [m [c]x, J_ref]], J_ref = tr(Sigma) I - Sigma,
// Sigma = Sigma_cg + m c c^T, Sigma_cg = diag(0, i_lag, i_flap).
Mat6 massFromProperties(const Station& s) {
    const double m = s.mass, c2 = s.cg_chord, c3 = s.cg_normal;
    double sig[3][3] = {{0, 0, 0}, {0, s.i_lag + m * c2 * c2, m * c2 * c3}, {0, m * c2 * c3, s.i_flap + m * c3 * c3}};
    const double tr = sig[0][0] + sig[1][1] + sig[2][2];
    const double cx[3][3] = {{0, -c3, c2}, {c3, 0, 0}, {-c2, 0, 0}};  // [c]x for c = (0, c2, c3)
    Mat6 M{};
    for (int i = 0; i < 3; ++i) {
        M[i][i] = m;
        for (int j = 0; j < 3; ++j) {
            M[i][3 + j] = -m * cx[i][j];
            M[3 + i][j] = m * cx[i][j];
            M[3 + i][3 + j] = (i == j ? tr : 0.0) - sig[i][j];
        }
    }
    return M;
}

}  // namespace

BladeDefinition parseBlade(const Record& b) {
    BladeDefinition blade;
    blade.source = b.file();
    blade.n_elements = b.integer("n_elements");
    blade.k_scale = b.real("k_scale");
    blade.m_scale = b.real("m_scale");
    blade.damping_ratio = b.real("damping_ratio");
    const auto recs = b.objects("stations");
    if (recs.size() < 2) b.fail("stations", "need at least 2 stations", std::to_string(recs.size()));
    static const char* kStiff[] = {"EA", "EI_flap", "EI_lag", "GJ", "GA_flap", "GA_lag"};
    static const char* kStiffOffsets[] = {"ea_chord", "ea_normal", "sc_chord", "sc_normal"};
    static const char* kMass[] = {"mass", "i_flap", "i_lag"};
    static const char* kMassOffsets[] = {"cg_chord", "cg_normal"};
    for (std::size_t i = 0; i < recs.size(); ++i) {
        const Record& st = recs[i];
        Station s;
        s.line = st.line();
        s.r = st.real("r");
        s.chord = st.real("chord");
        s.twist = st.real("twist");
        if (st.has("thickness")) s.thickness = st.real("thickness");
        s.pitch_axis = st.real("pitch_axis");
        if (i > 0 && !(s.r > blade.stations.back().r))
            st.fail("r", fmt::format("stations must increase in radius (previous station r = {:g} m)", blade.stations.back().r),
                    fmt::format("{:g}", s.r));
        // stiffness
        if (st.has("stiffness_matrix")) {
            for (const char* k : kStiff)
                if (st.has(k)) st.fail(k, "give either the engineering stiffnesses or stiffness_matrix, not both");
            for (const char* k : kStiffOffsets)
                if (st.has(k)) st.fail(k, "offsets are part of stiffness_matrix; do not give both");
            s.full_stiffness = true;
            s.stiffness = readMatrix6(st, "stiffness_matrix");
        } else {
            for (const char* k : kStiff)
                if (!st.has(k)) st.fail(k, "required key is missing (or give stiffness_matrix)");
            s.EA = st.real("EA");
            s.EI_flap = st.real("EI_flap");
            s.EI_lag = st.real("EI_lag");
            s.GJ = st.real("GJ");
            s.GA_flap = st.real("GA_flap");
            s.GA_lag = st.real("GA_lag");
            s.ea_chord = st.real("ea_chord");
            s.ea_normal = st.real("ea_normal");
            s.sc_chord = st.real("sc_chord");
            s.sc_normal = st.real("sc_normal");
            s.stiffness = stiffnessFromProperties(s);
        }
        // mass
        if (st.has("mass_matrix")) {
            for (const char* k : kMass)
                if (st.has(k)) st.fail(k, "give either the engineering mass properties or mass_matrix, not both");
            for (const char* k : kMassOffsets)
                if (st.has(k)) st.fail(k, "offsets are part of mass_matrix; do not give both");
            s.full_mass = true;
            s.mass6 = readMatrix6(st, "mass_matrix");
            s.mass = s.mass6[0][0];
        } else {
            for (const char* k : kMass)
                if (!st.has(k)) st.fail(k, "required key is missing (or give mass_matrix)");
            s.mass = st.real("mass");
            s.i_flap = st.real("i_flap");
            s.i_lag = st.real("i_lag");
            s.cg_chord = st.real("cg_chord");
            s.cg_normal = st.real("cg_normal");
            if (!(s.i_flap + s.i_lag > 0))
                st.fail(s.i_flap > 0 ? "i_lag" : "i_flap", "the section's polar mass moment i_flap + i_lag must be > 0 (torsional inertia)",
                        fmt::format("i_flap {:g}, i_lag {:g}", s.i_flap, s.i_lag));
            s.mass6 = massFromProperties(s);
        }
        blade.stations.push_back(s);
    }
    return blade;
}

namespace {
std::pair<std::string, int> peekKind(const std::string& text, const std::string& path) {
    const YAML::Node root = schema::loadYamlText(text, path);
    if (!root.IsMap()) throw InputError(path, 1, "", "the file must be a YAML map of keys");
    const YAML::Node& c = root;
    for (auto it = c.begin(); it != c.end(); ++it) {
        if (it->first.Scalar() != "kind") continue;
        if (it->second.IsNull())
            throw InputError(path, it->first.Mark().line + 1, "kind", "required key has no value (propeller | blade)");
        return {it->second.IsScalar() ? it->second.Scalar() : std::string("?"), it->first.Mark().line + 1};
    }
    throw InputError(path, 1, "kind", "required key is missing (propeller | blade)");
}
}  // namespace

ModelFile loadModelFile(const std::string& path) { return parseModelText(schema::readTextFile(path), path); }

ModelFile parseModelText(const std::string& text, const std::string& path) {
    const auto [kind, kind_line] = peekKind(text, path);
    ModelFile mf;
    mf.kind = kind;
    if (kind == "blade") {
        Record r = Record::parseText(text, path, bladeFileSchema());
        mf.name = r.text("name");
        mf.description = r.text("description");
        mf.blade = parseBlade(r.object("blade"));
        return mf;
    }
    if (kind != "propeller") throw InputError(path, kind_line, "kind", "must be one of propeller|blade", kind);
    Record r = Record::parseText(text, path, propellerFileSchema());
    PropellerDefinition p;
    p.source = path;
    p.text = text;
    p.name = r.text("name");
    p.description = r.text("description");
    const Record pr = r.object("propeller");
    p.n_blades = pr.integer("n_blades");
    p.rotation = pr.text("rotation") == "plus_x" ? RotationSense::PlusX : RotationSense::MinusX;
    p.omega = pr.real("omega");
    p.nominal_pitch_075 = pr.real("nominal_pitch_075");
    p.extra_polar_inertia = pr.real("extra_polar_inertia");
    p.keep_polar_inertia = pr.boolean("keep_polar_inertia");
    const Record hub = pr.object("hub");
    p.hub.mass = hub.real("mass");
    p.hub.polar_inertia = hub.real("polar_inertia");
    p.hub.transverse_inertia = hub.real("transverse_inertia");
    p.blade = parseBlade(r.object("blade"));
    const Record aero = r.object("aero");
    p.aero.n_strips = aero.integer("n_strips");
    p.aero.cl_alpha = aero.real("cl_alpha");
    p.aero.cl_max = aero.real("cl_max");
    p.aero.cd_min = aero.real("cd_min");
    const Record op = r.object("operating");
    p.operating.v_dive = op.real("v_dive");
    p.operating.rho = op.real("rho");
    p.operating.p_max = op.real("p_max");
    p.operating.ramp_fraction = op.real("power_ramp_fraction");
    p.operating.ramp_v0 = op.real("power_ramp_v0");
    p.operating.ramp_v1 = op.real("power_ramp_v1");
    p.operating.t_over_q = op.real("t_over_q");
    if (!(p.operating.ramp_v1 > p.operating.ramp_v0))
        op.fail("power_ramp_v1", "must be greater than power_ramp_v0", fmt::format("{:g}", p.operating.ramp_v1));
    mf.name = p.name;
    mf.description = p.description;
    mf.blade = p.blade;
    mf.propeller = std::move(p);
    return mf;
}

PropellerDefinition loadPropeller(const std::string& path) {
    ModelFile mf = loadModelFile(path);
    if (!mf.propeller) throw InputError(path, 1, "kind", "a propeller file is needed here", mf.kind);
    return *mf.propeller;
}

}  // namespace whirl::sim
