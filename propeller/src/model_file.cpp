// Propeller and blade model files -> PropellerDefinition / BladeDefinition, with the semantic checks the schema
// cannot express (stations increasing, matrices symmetric positive definite, either properties or matrices).
#include "whirl/propeller/model_file.hpp"

#include <cmath>

#include <fmt/format.h>

#include "whirl/error.hpp"
#include "whirl/propeller/model_schema.hpp"
#include "whirl/yaml_text.hpp"

namespace whirl::propeller {
using schema::Record;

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

}  // namespace whirl::propeller
