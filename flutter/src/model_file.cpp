// Modal model files: schema declarations and parsing (see model_file.hpp).
#include "whirl/flutter/model_file.hpp"

#include "whirl/checksum.hpp"
#include "whirl/error.hpp"
#include "whirl/dlm/aero.hpp"
#include "whirl/dlm/model_input.hpp"
#include "whirl/flutter/aero.hpp"
#include "whirl/flutter/hr_propeller_file.hpp"
#include "whirl/hdf5_io.hpp"
#include "whirl/io.hpp"
#include "whirl/limits.hpp"
#include "whirl/matrix_input.hpp"
#include "whirl/numbers.hpp"
#include "whirl/record.hpp"
#include "whirl/tm/file.hpp"
#include "whirl/tm/ops.hpp"
#include "whirl/tm/units.hpp"
#include "whirl/yaml_text.hpp"

#include "dlm_aero.hpp"
#include "nastran_structure.hpp"

#include <Eigen/Cholesky>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <fstream>
#include <sstream>

namespace whirl::flutter {
using schema::Record;
using schema::Schema;

namespace {

const char* kCoefficients[16] = {"Cy_theta", "Cy_psi", "Cz_theta", "Cz_psi", "Cm_theta", "Cm_psi", "Cn_theta", "Cn_psi",
                                 "Cy_q",     "Cy_r",   "Cz_q",     "Cz_r",   "Cm_q",     "Cm_r",   "Cn_q",     "Cn_r"};
double HrDerivatives::*const kMembers[16] = {
    &HrDerivatives::Cy_theta, &HrDerivatives::Cy_psi, &HrDerivatives::Cz_theta, &HrDerivatives::Cz_psi,
    &HrDerivatives::Cm_theta, &HrDerivatives::Cm_psi, &HrDerivatives::Cn_theta, &HrDerivatives::Cn_psi,
    &HrDerivatives::Cy_q,     &HrDerivatives::Cy_r,   &HrDerivatives::Cz_q,     &HrDerivatives::Cz_r,
    &HrDerivatives::Cm_q,     &HrDerivatives::Cm_r,   &HrDerivatives::Cn_q,     &HrDerivatives::Cn_r};
// the y/n counterparts that `axisymmetric: true` derives (see parseDerivatives)
const char* kAxisymmetricDerived[8] = {"Cy_theta", "Cy_psi", "Cn_theta", "Cn_psi", "Cy_q", "Cy_r", "Cn_q", "Cn_r"};

void addCoefficients(Schema& s) {
    const char* what[16] = {"dFy/dtheta", "dFy/dpsi", "dFz/dtheta", "dFz/dpsi", "dMy/dtheta", "dMy/dpsi", "dMz/dtheta",
                            "dMz/dpsi",   "dFy/dq",   "dFy/dr",     "dFz/dq",   "dFz/dr",     "dMy/dq",   "dMy/dr",
                            "dMz/dq",     "dMz/dr"};
    for (int i = 0; i < 16; ++i)
        s.real(kCoefficients[i], "-",
               fmt::format("HR derivative {} ({}; q, r = pitch and yaw rates theta', psi'), normalisation of thesis Eq. "
                           "2.18/2.19",
                           kCoefficients[i], what[i]))
            .def(0.0);
}

const Schema& derivativeRowSchema() {
    static const Schema s = [] {
        Schema s("hr derivative row", "One derivative set of a table against the advance ratio J = V / (n D).");
        s.real("J", "-", "Advance ratio J = V / (n D) = pi V / (Omega R) of this set").req().nonNegative();
        addCoefficients(s);
        return s;
    }();
    return s;
}

const Schema& derivativeSetSchema() {
    static const Schema s = [] {
        Schema s("hr derivatives",
                 "Houbolt-Reed derivatives given directly (NASA TN D-659 charts, another code). Normalisation of thesis "
                 "Eq. 2.18/2.19 with f = 2 pi q R^3: K_force = f C/(2R), K_moment = f C, D_force = f C/(2V), "
                 "D_moment = f C R/V; the translational-velocity columns follow from strip theory (D_.z = K_.theta/V, "
                 "D_.y = -K_.psi/V). One set (the coefficients here) or a `table` against the advance ratio.");
        s.real("radius", "m", "Reference radius R of the normalisation (the tip radius)").req().positive();
        s.real("omega", "rad/s", "Rotor speed Omega (advance ratio, gyroscopic term)").req().positive();
        s.choice("normalisation", {"houbolt_reed"}, "Normalisation of the coefficients: thesis Eq. 2.18/2.19").def("houbolt_reed");
        s.choice("axes", {"P", "classical"},
                 "Axes the derivatives are defined in: P = frame P for the attachment's rotation sense; classical = the "
                 "classical HR orientation (frame P with the rotation vector along +x_P, thesis App. A.1), converted with "
                 "T_Omega when the attachment's rotation is minus_x")
            .def("P");
        s.boolean("axisymmetric",
                  "Give only Cz_theta, Cz_psi, Cm_theta, Cm_psi, Cz_q, Cz_r, Cm_q, Cm_r; the y/n counterparts follow from "
                  "the rotor's axisymmetry (Cy_psi = -Cz_theta, Cy_theta = Cz_psi, Cn_theta = -Cm_psi, Cn_psi = Cm_theta, "
                  "Cy_q = Cz_r, Cy_r = -Cz_q, Cn_r = Cm_q, Cn_q = -Cm_r)")
            .def(false);
        s.boolean("include_gyroscopic", "Add the gyroscopic matrix of `polar_inertia` at `omega`").def(false);
        s.real("polar_inertia", "kg m^2", "Polar inertia of the rotating parts for include_gyroscopic").def(0.0).nonNegative();
        addCoefficients(s);
        s.objects("table", derivativeRowSchema(), "Derivative sets against the advance ratio (replaces the coefficients above); "
                                                  "interpolated linearly in J, held constant outside");
        return s;
    }();
    return s;
}

const Schema& structureSchema() {
    static const Schema s = [] {
        Schema s("structure",
                 "Generalised (modal) structural matrices, n x n in the file's unit system: inline (`mass`) or in a file "
                 "beside the model (`mass_file`: CSV with one row per line, numbers separated by commas or blanks, `#` "
                 "comments; or `FILE.h5:/dataset` for an HDF5 dataset); or NASTRAN output (`format: nastran`): the "
                 "generalised matrices MHH, KHH and optional BHH, K4HH from an OUTPUT4 file, the SOL 103 eigenvectors of "
                 "the propeller grids from a punch file, their coordinate systems from the bulk data. K4HH (NASTRAN's "
                 "K + i K4HH) must be diagonal and becomes g_j = K4_jj / K_jj of the flutter equation's K(1 + i g).");
        s.choice("format", {"inline", "nastran"}, "Where the matrices come from: inline / CSV / HDF5 keys below, or NASTRAN files "
                                                  "(op4, punch, bdf)")
            .def("inline");
        s.integer("n_modes", "Number of modal coordinates n (required for format inline; format nastran: the number of selected "
                             "modes, checked when given)")
            .atLeast(1)
            .atMost(5000);
        s.text("mode_names", "Comma-separated mode names (used by `whirl map --grid k_NAME=...`)").def("");
        s.matrix("mass", "kg m^2 (SI) | t mm^2", 0, 0, "Generalised mass M (n x n, symmetric positive definite)");
        s.text("mass_file", "File with M instead of `mass`");
        s.matrix("stiffness", "N m (SI) | N mm", 0, 0, "Generalised stiffness K (n x n, symmetric)");
        s.text("stiffness_file", "File with K instead of `stiffness`");
        s.matrix("damping", "N m s (SI) | N mm s", 0, 0, "Viscous damping D (n x n), optional");
        s.text("damping_file", "File with D instead of `damping`");
        s.reals("structural_damping", "-", "Structural (hysteretic) damping g per mode: adds i g_j K_jj (n values)").nonNegative();
        s.text("op4", "format nastran: OUTPUT4 file (ASCII or binary) with the generalised matrices MHH (mass, symmetric positive "
                      "definite), KHH (stiffness), optional BHH (viscous damping) and K4HH (structural damping, diagonal), "
                      "square over all modes of the punch file, in the model's units; relative to this file");
        s.text("punch", "format nastran: SOL 103 punch file with the real eigenvectors (DISPLACEMENT(PUNCH)) of the propeller grids; "
                        "its modes, in order, are the rows and columns of the OP4 matrices");
        s.text("bdf", "format nastran: bulk data with the GRID cards of the propeller grids and their CORD1x/CORD2x systems (CP "
                      "and CD honoured): the eigenvectors are turned from each grid's CD system into the basic system");
        s.text("modes", "format nastran: selection of NASTRAN mode numbers, e.g. \"7:50\" (drops rigid-body modes 1-6) or "
                        "\"1,3,7:20\"; default all modes of the punch file");
        return s;
    }();
    return s;
}

const Schema& attachmentSchema() {
    static const Schema s = [] {
        Schema s("propeller attachment",
                 "A propeller hub node: its modal displacements and the propeller model acting on it. The hub loads enter "
                 "the flutter equation as Phi^T H Phi (thesis Eq. 2.15, 5.1) in frame P of this propeller.");
        s.text("name", "Name of the attachment (reports)").req();
        s.choice("model", {"hr", "hr_derivatives", "tm", "none"},
                 "Propeller model: hr = Houbolt-Reed strip theory from `propeller_file`; hr_derivatives = Houbolt-Reed "
                 "from `derivatives`; tm = identified transfer matrices from `tm_file`; none = only `added_polar_inertia`")
            .req();
        s.matrix("hub_modes", "m, rad (SI) | mm, rad", 6, 0,
                 "6 x n modal displacements of the hub node, rows [x, y, z, phi, theta, psi] in the node's axes, one column "
                 "per mode")
            .unitParts(schema::UnitParts::RowsOfThree);
        s.text("hub_modes_file", "File with the 6 x n hub modes instead of `hub_modes`");
        s.matrix("node_axes", "-", 3, 3,
                 "Orientation of the node's axes relative to frame P: columns = the node's x, y, z axes expressed in P "
                 "(v_P = R v_node); the hub modes are turned into P with blockdiag(R, R). Default identity. With a NASTRAN "
                 "structure the node's axes are the basic system (the eigenvectors are turned from the grid's CD system "
                 "into basic first): x aft, z up gives [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]");
        s.integer("grid", "NASTRAN structure: GRID ID of the hub node; its 6 eigenvector components are the hub modes (instead "
                          "of hub_modes)")
            .atLeast(1);
        s.choice("rotation", {"minus_x", "plus_x"},
                 "Rotation sense of this propeller in P (conventions.hpp); checked against the propeller/TM file; default: "
                 "the propeller file's / TM file's, minus_x otherwise");
        s.boolean("mirror",
                  "Counter-rotating propeller from the same propeller or TM file: the mirror image of the file's propeller "
                  "through the x-y plane of P (TM: H' = S H S with S = diag(1, 1, -1, -1, -1, 1), the rotation-sense flip of "
                  "`whirl tm flip-rotation`; HR: the derivatives of the opposite sense), recorded in the checks; needs "
                  "`rotation` opposite to the file's")
            .def(false);
        s.text("propeller_file", "model hr: the propeller model file (`kind: propeller`), relative to this file");
        s.choice("lift_lag", {"none", "per_strip", "at_075R"},
                 "model hr: Theodorsen lift deficiency C(k) on the strip lift at the blade's 1/rev reduced frequency k = "
                 "Omega b / sqrt(V^2 + (Omega r)^2): at_075R one C(k) at 0.75 R for all strips (the classical Houbolt-Reed "
                 "derivatives of the thesis, Eq. 2.16-2.19), per_strip each strip at its own k, none quasi-steady (README "
                 "\"Houbolt-Reed\")")
            .def(toString(HouboltReedParams{}.lift_lag));
        s.boolean("rotor_inertia",
                  "model hr: add the gyroscopic matrix of the propeller file's own rotating inertia (blades + hub) at its Omega")
            .def(true);
        s.object("derivatives", derivativeSetSchema(), "model hr_derivatives: the derivative set");
        s.choice("transform", {"none", "T_Omega", "T_XY", "T_FD"},
                 "hr / hr_derivatives: element-wise orientation transform of the [y, z, theta, psi] blocks (thesis Eq. "
                 "4.12-4.15) applied to the matrices before use")
            .def("none");
        s.text("tm_file", "model tm: the TM file (HDF5, README \"TM files\"), relative to this file");
        s.text("tm_frame", "model tm: frame the TM must be given in (its `frame` attribute)").def("P");
        s.choice("tm_units", {"SI", "t-mm-s"}, "model tm: unit system the TM must be given in (its `units` attribute); t-mm-s "
                                              "TMs are converted to SI (Eq. 4.5)")
            .def("SI");
        s.choice("tm_low_speed", {"zero", "quadratic"},
                 "model tm: below the first TM speed, interpolate to a zero TM at V = 0 (thesis §4.1.2) or scale the first "
                 "TM by (V / V_min)^2 (thesis §3.1.3)")
            .def("zero");
        s.boolean("v_extrapolation", "model tm: allow speeds above the TM's last speed (linear extrapolation)").def(false);
        s.boolean("structure_carries_propeller_mass",
                  "model tm: the structure's mass matrix contains the propeller mass (as the thesis' models): the TM must have "
                  "its propeller mass removed (TM attribute mass_removed = 1, `whirl tm remove-mass`); false: the TM must "
                  "still contain it")
            .def(true);
        s.boolean("allow_rho_mismatch",
                  "model tm: accept a TM identified at another air density than flutter.rho (relative difference > 1e-9); "
                  "recorded in the checks")
            .def(false);
        s.boolean("accept_unconverged_trim",
                  "model tm: use a TM whose trim did not converge at some speed (trim/converged = 0 in the TM file): those "
                  "speeds' TMs belong to a pitch that is no trim; without this key such a TM file is refused. Recorded in "
                  "the checks and warned")
            .def(false);
        s.boolean("frequency_extrapolation", "model tm: hold the end values outside the TM's frequency range").def(false);
        s.choice("mask", {"none", "mask1", "mask2", "mask3"},
                 "model tm: thesis §4.1.4 masks of the axial DOFs x, phi: mask1 zeroes their rows and columns; mask2 keeps "
                 "only H_xx there; mask3 zeroes only their couplings with y, z, theta, psi")
            .def("none");
        s.choice("steady_loads", {"none", "gimbal_pitch_yaw", "gimbal_yaw_pitch", "rotation_vector"},
                 "Steady-load term of a hub-fixed TM (README \"TM files\", docs/steady-loads.md): the generalised force of "
                 "the trim's steady shaft torque (the TM file's trim/torque) on the structure's rotation axes, which the "
                 "hub-fixed loads of a TM leave out. The value names how the hub's rotations are parametrised: "
                 "gimbal_pitch_yaw = pitch theta about the fixed y axis, then yaw psi about the pitched z axis (the 2-DOF "
                 "pylon of thesis Fig. 3.1 as Whirl's time-domain pylon simulates it; adds M0_x to H(theta, psi)); "
                 "gimbal_yaw_pitch = yaw first (adds -M0_x to H(psi, theta)); rotation_vector = rotation vectors of a "
                 "finite-element node (semi-tangential moment: +M0_x/2 at (theta, psi), -M0_x/2 at (psi, theta)); none = "
                 "the thesis' method (hub-fixed loads only). M0_x = the propeller's moment on the hub about x_P (N m). "
                 "Steady thrust needs no term for a hub on a rigid shaft to its pivot. model tm only; the TM must be in "
                 "frame P and record the trim torque at every speed")
            .def("none");
        s.real("added_polar_inertia", "kg m^2", "I_p,add: rotating inertia not in the propeller model, added as a gyroscopic "
                                               "matrix (thesis §3.1.1)")
            .def(0.0).nonNegative();
        s.real("omega", "rad/s",
               "Rotor speed Omega of this propeller (SI in every file): model hr evaluates the Houbolt-Reed matrices, the "
               "rotor's and added_polar_inertia's gyroscopic terms at it instead of the propeller file's Omega; model none "
               "needs it for added_polar_inertia; models tm and hr_derivatives were identified / given at their own Omega "
               "(the TM file's omega_rad_s, derivatives.omega), which it must equal (relative 1e-9): they cannot be "
               "re-evaluated at another rotor speed")
            .positive();
        return s;
    }();
    return s;
}

const Schema& qTableRowSchema() {
    static const Schema s = [] {
        Schema s("aero table row", "Generalised aerodynamic forces Q(k) at one reduced frequency: F = q_inf Q q.");
        s.real("k", "-", "Reduced frequency k = omega b / V (b = ref_length)").req().nonNegative();
        s.matrix("re", "N m/Pa (SI) | N mm/MPa", 0, 0, "Real part of Q (n x n)");
        s.matrix("im", "N m/Pa (SI) | N mm/MPa", 0, 0, "Imaginary part of Q (n x n)");
        s.text("re_file", "File with the real part instead of `re`");
        s.text("im_file", "File with the imaginary part instead of `im`");
        return s;
    }();
    return s;
}

const Schema& stripSchema() {
    static const Schema s = [] {
        Schema s("aero strip",
                 "A strip of a lifting surface as a Theodorsen typical section (NACA Rep. 496): plunge h positive down, "
                 "pitch alpha nose up about the elastic axis.");
        s.real("span", "m (SI) | mm", "Width of the strip").req().positive();
        s.real("chord", "m (SI) | mm", "Chord (semichord b = chord / 2)").req().positive();
        s.real("elastic_axis", "-", "Elastic-axis position a: a b aft of mid-chord (a = -1 leading edge, +1 trailing edge)")
            .def(0.0).atLeast(-1).atMost(1);
        s.reals("plunge", "m (SI) | mm", "Modal plunge h at the strip's elastic axis, one value per mode").req();
        s.reals("pitch", "rad", "Modal pitch alpha at the strip, one value per mode").req();
        s.reals("centre", "m (SI) | mm", "Centre [x, y, z] of the strip on its elastic axis (aerodynamic frame); needed by "
                                         "aero.slipstreams, which scale the forces of the strips inside by w_kk")
            .size(3);
        return s;
    }();
    return s;
}

const Schema& airframeAeroSchema() {
    static const Schema s = [] {
        Schema s("airframe aero",
                 "Optional airframe aerodynamics: tabulated Q(k), the built-in Theodorsen strip model, or the doublet-lattice "
                 "method (Albano & Rodden 1969; Rodden, Taylor & McIntosh 1998) on lifting surfaces splined to structural "
                 "grids, its Q(k) tabulated on k_list and cached (README \"Doublet-lattice aerodynamics\").");
        s.choice("kind", {"none", "tabulated", "theodorsen_strips", "dlm"}, "Which model").def("none");
        s.real("ref_length", "m (SI) | mm", "Reference length b of the reduced frequency k = omega b / V (default: tabulated and "
                                  "dlm: required; strips: the first strip's semichord)")
            .positive();
        s.objects("table", qTableRowSchema(), "kind tabulated: Q at increasing k (at least 2; cubic spline in k)");
        s.objects("strips", stripSchema(), "kind theodorsen_strips: the strips");
        dlm::addModelKeys(s);
        return s;
    }();
    return s;
}

const Schema& flutterSettingsSchema() {
    static const Schema s = [] {
        Schema s("flutter settings", "Default settings of `whirl flutter` / `whirl map` (the command line overrides them).");
        s.real("rho", "kg/m^3", "Air density (airframe aerodynamics and Houbolt-Reed propellers); default 1.255 kg/m^3: the thesis' sea-level value (§3.1.3), not ISA's 1.225; HR propellers: a propeller file's operating.rho must equal it unless flutter.rho is given").def(kThesisSeaLevelRho_kg_m3).positive();
        s.real("v_min", "m/s", "First airspeed").def(0.0).nonNegative();
        s.real("v_max", "m/s", "Last airspeed").def(200.0).positive();
        s.integer("n_speeds", "Number of equally spaced airspeeds").def(121.0).atLeast(2).atMost(static_cast<double>(limits::kMaxSpeeds));
        s.choice("method", {"g", "pk"}, "Solver: g-method (Chen 2000) or p-k (Hassig 1971)").def("g");
        s.boolean("accept_unconverged",
                  "Exit 0 although a root, a flutter point or the lowest onset that could change the critical speed did not "
                  "converge or rests on extrapolated TM data (README \"Convergence\"); the outputs mark it either way")
            .def(false);
        return s;
    }();
    return s;
}

}  // namespace

const Schema& modalFileSchema() {
    static const Schema s = [] {
        Schema s("modal file",
                 "A modal structural model for flutter (`kind: modal`), e.g. models/2dof.yaml: M q'' + (D + G) q' + K(1 + i g) q "
                 "= [q_inf Q(k) + sum_p Phi_p^T H_p Phi_p] q (thesis Eq. 2.15, 5.1).");
        s.choice("kind", {"modal"}, "File kind").req();
        s.text("name", "Short name of the model").req();
        s.text("description", "Free text: origin, reference").def("");
        s.choice("units", {"SI", "t-mm-s"},
                 "Unit system of the keys whose unit reads `U (SI) | U'` (U in SI files, U' in t-mm-s files: the structure's "
                 "matrices, hub modes, airframe aerodynamics; t-mm-s: M, K, D scale by 1e-3 to SI, lengths by 1e-3, Q by "
                 "1e-9); every other key is SI in both (rho, speeds, rotor speed, polar inertias, derivative sets)")
            .def("SI");
        s.object("structure", structureSchema(), "Generalised structural matrices").req();
        s.objects("propellers", attachmentSchema(), "Propeller attachments");
        s.object("aero", airframeAeroSchema(), "Airframe aerodynamics");
        s.object("flutter", flutterSettingsSchema(), "Solver settings");
        return s;
    }();
    return s;
}

std::vector<const schema::Schema*> flutterFileSchemas() { return {&modalFileSchema()}; }

// ------------------------------------------------------------------------------------------------

namespace {

namespace fs = std::filesystem;

MatXd fromRows(const std::vector<std::vector<double>>& v) {
    if (v.empty()) return MatXd();
    MatXd m(v.size(), v.front().size());
    for (std::size_t i = 0; i < v.size(); ++i)
        for (std::size_t j = 0; j < v[i].size(); ++j) m(i, j) = v[i][j];
    return m;
}

// `key` inline or `key_file` (CSV, HDF5: the one matrix reader of model files, whirl/matrix_input.hpp); empty when
// neither is given and !required.
MatXd matrixOrFile(const Record& r, const std::string& key, bool required, int rows, int cols) {
    const schema::Matrix in = schema::matrixInput(r, key, required, rows, cols);
    MatXd m(in.rows, in.cols);
    for (std::size_t i = 0; i < in.rows; ++i)
        for (std::size_t j = 0; j < in.cols; ++j) m(i, j) = in(i, j);
    return m;
}

void checkSymmetric(const Record& r, const std::string& key, const MatXd& A) {
    const double scale = A.cwiseAbs().maxCoeff();
    for (Eigen::Index i = 0; i < A.rows(); ++i)
        for (Eigen::Index j = 0; j < i; ++j)
            if (std::abs(A(i, j) - A(j, i)) > 1e-9 * scale)
                r.fail(r.has(key) ? key : key + "_file", fmt::format("must be symmetric (entry [{}][{}] != [{}][{}])", i, j, j, i),
                       fmt::format("{:g} vs {:g}", A(i, j), A(j, i)));
}

std::string where(const Record& r, const std::string& key) { return r.has(key) ? key : key + "_file"; }

HrDerivatives readCoefficients(const Record& r, bool axisymmetric) {
    HrDerivatives d{};
    for (int i = 0; i < 16; ++i) d.*kMembers[i] = r.real(kCoefficients[i]);
    if (axisymmetric) {
        for (const char* k : kAxisymmetricDerived)
            if (r.has(k)) r.fail(k, "with axisymmetric: true this derivative follows from the z/m ones; do not give it");
        d.Cy_psi = -d.Cz_theta;
        d.Cy_theta = d.Cz_psi;
        d.Cn_theta = -d.Cm_psi;
        d.Cn_psi = d.Cm_theta;
        d.Cy_q = d.Cz_r;
        d.Cy_r = -d.Cz_q;
        d.Cn_r = d.Cm_q;
        d.Cn_q = -d.Cm_r;
    }
    return d;
}

Mat4d transformOf(const std::string& t) {
    if (t == "T_Omega") return transformOmega();
    if (t == "T_XY") return transformXY();
    if (t == "T_FD") return transformFD();
    return Mat4d::Ones();
}

RotationSense senseOf(const std::string& s) { return s == "plus_x" ? RotationSense::PlusX : RotationSense::MinusX; }

HubKinematics hubKinematicsOf(const std::string& s) { return parseHubKinematics(s); }  // schema-checked names

// TM file -> TabulatedPropeller with the attachment's checks (issue 10 §2), each recorded in info.checks.
// The post-processing is whirl::tm's (whirl/tm/ops.hpp), the same code as `whirl tm`.
std::shared_ptr<const PropellerModel> loadTm(const Record& a, PropellerInfo& info, RotationSense& sense, double& omega, double rho,
                                             std::shared_ptr<const PropellerModel>& steady) {
    const std::string file = a.filePath("tm_file");
    tm::TransferMatrixSet t;
    try {
        t = tm::readTmFile(file);
    } catch (const Error& e) {
        a.fail("tm_file", e.what());
    }
    const std::string wantFrame = a.text("tm_frame"), wantUnits = a.text("tm_units");
    if (t.frame != wantFrame)
        a.fail("tm_file", fmt::format("the TM file's frame '{}' does not match the attachment's tm_frame '{}'", t.frame, wantFrame), file);
    info.checks.push_back(fmt::format("frame: '{}' = tm_frame", t.frame));
    if (t.units != wantUnits)
        a.fail("tm_file", fmt::format("the TM file's units '{}' do not match the attachment's tm_units '{}'", t.units, wantUnits), file);
    info.checks.push_back(fmt::format("units: '{}' = tm_units{}", t.units, t.units == "SI" ? "" : ", converted to SI (thesis Eq. 4.5-4.6)"));
    const bool mirror = a.boolean("mirror");
    if (mirror) {
        if (!a.has("rotation")) a.fail("mirror", "needs the mirrored propeller's `rotation` (opposite to the TM file's)");
        if (a.text("rotation") == t.rotation)
            a.fail("rotation", fmt::format("mirror: true needs the rotation opposite to the TM file's '{}'", t.rotation), a.text("rotation"));
        info.checks.push_back(fmt::format("rotation: '{}' of the TM file mirrored to the attachment's '{}' (mirror: true; H' = S H S, "
                                          "S = diag(1, 1, -1, -1, -1, 1))",
                                          t.rotation, a.text("rotation")));
    } else {
        if (a.has("rotation") && a.text("rotation") != t.rotation)
            a.fail("rotation",
                   fmt::format("the TM file's rotation sense is '{}' (for the counter-rotating propeller set mirror: true, or flip the "
                               "TM with whirl tm flip-rotation)",
                               t.rotation),
                   a.text("rotation"));
        info.checks.push_back(
            fmt::format("rotation: '{}'{}", t.rotation, a.has("rotation") ? " = the attachment's rotation" : " (taken from the TM)"));
    }
    const bool carries = a.boolean("structure_carries_propeller_mass");
    if (carries && !t.mass_removed)
        a.fail("tm_file",
               fmt::format("the TM file still contains the propeller mass (mass_removed = 0) while the structure carries the propeller "
                           "(structure_carries_propeller_mass: true); remove it first (whirl tm remove-mass) or set "
                           "structure_carries_propeller_mass: false"),
               file);
    if (!carries && t.mass_removed)
        a.fail("tm_file",
               fmt::format("the TM file's propeller mass was removed (mass_removed = 1) while the structure does not carry the "
                           "propeller (structure_carries_propeller_mass: false); use the TM with its mass or set "
                           "structure_carries_propeller_mass: true"),
               file);
    info.checks.push_back(fmt::format("mass_removed: {} (structure_carries_propeller_mass: {})", t.mass_removed ? "true" : "false",
                                      carries ? "true" : "false"));
    const double drho = std::abs(t.rho - rho) / rho;
    if (drho > 1e-9) {
        if (!a.boolean("allow_rho_mismatch"))
            a.fail("tm_file",
                   fmt::format("the TM was identified at rho = {:.9g} kg/m^3, the flutter run uses flutter.rho = {:.9g} kg/m^3 (relative "
                               "difference {:.3g} > 1e-9); identify the TM at the run's density or set allow_rho_mismatch: true",
                               t.rho, rho, drho),
                   file);
        info.checks.push_back(fmt::format("rho_kg_m3: {:.9g} differs from flutter.rho {:.9g} (allow_rho_mismatch: true)", t.rho, rho));
        info.input_warnings.push_back(fmt::format("TM file {}: identified at rho = {:.9g} kg/m^3, the flutter run uses {:.9g} kg/m^3 "
                                                  "(allowed by allow_rho_mismatch)",
                                                  file, t.rho, rho));
    } else {
        info.checks.push_back(fmt::format("rho_kg_m3: {:.9g} = flutter.rho (relative tolerance 1e-9)", t.rho));
    }
    info.checks.push_back(t.checksum_scope == "all"
                              ? std::string("checksum: V, freq, H, rho, omega, mass_removed, frame, units, rotation, mask verified")
                              : std::string("checksum: H only (a format-1 TM file written before the full checksum; its attributes "
                                            "are unprotected)"));
    if (t.checksum_scope != "all")
        spdlog::warn("TM file {} ({}): a format-1 file without the full checksum: only H is protected, its attributes (rho, "
                     "mass_removed, frame, ...) are not; write it again with this Whirl (e.g. whirl tm) to protect them",
                     file, a.path("tm_file"));
    if (mirror) tm::flipRotationSense(t);
    sense = senseOf(t.rotation);
    omega = t.omega;
    for (const std::string& op : t.operations)  // the identification's warnings about its inputs (propeller/plausibility.hpp)
        if (op.rfind(tm::kInputWarning, 0) == 0) info.input_warnings.push_back(fmt::format("TM file {}: {}", file, op));
    // a TM of a trim that did not converge is refused unless the attachment accepts it explicitly
    std::string unconverged;
    for (std::size_t iv = 0; iv < t.trim_converged.size() && iv < t.V.size(); ++iv)
        if (!(t.trim_converged[iv] == 1.0)) unconverged += fmt::format("{}{:.6g}", unconverged.empty() ? "" : ", ", t.V[iv]);
    if (!unconverged.empty()) {
        if (!a.boolean("accept_unconverged_trim"))
            a.fail("tm_file",
                   fmt::format("the trim did not converge at V = {} m/s (trim/converged = 0): those TMs belong to a blade pitch "
                               "that is no trim; identify them again, or set accept_unconverged_trim: true to use them",
                               unconverged),
                   file);
        info.checks.push_back(fmt::format("trim/converged: 0 at V = {} m/s (accept_unconverged_trim: true)", unconverged));
        info.input_warnings.push_back(fmt::format("TM file {}: the trim at V = {} m/s did not converge (trim/converged = 0; "
                                                  "allowed by accept_unconverged_trim); results that use these speeds are not "
                                                  "converged",
                                                  file, unconverged));
    } else if (!t.trim_converged.empty()) {
        info.checks.push_back("trim/converged: 1 at every speed");
    }
    // the common TM operations: units to SI (thesis Eq. 4.5-4.6), the attachment's mask (§4.1.4)
    tm::convertUnits(t, "SI");
    const int mask = tm::maskNumber(a.text("mask"));
    if (mask > 0) {
        tm::applyMask(t, mask);
        info.checks.push_back(fmt::format("mask: mask{} applied (thesis §4.1.4)", mask));
    }
    std::vector<std::vector<Mat6c>> H(t.nV(), std::vector<Mat6c>(t.nf()));
    for (std::size_t iv = 0; iv < t.nV(); ++iv)
        for (std::size_t jf = 0; jf < t.nf(); ++jf)
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) H[iv][jf](i, j) = t.at(iv, jf, i, j);
    TabulatedTmOptions o;
    o.low_speed = a.text("tm_low_speed") == "quadratic" ? TabulatedTmOptions::LowSpeed::QuadraticScaling
                                                        : TabulatedTmOptions::LowSpeed::ZeroAtV0;
    o.allow_v_extrapolation = a.boolean("v_extrapolation");
    o.allow_frequency_extrapolation = a.boolean("frequency_extrapolation");
    o.label = fmt::format("TM {} ({})", file, a.path("tm_file"));
    const HubKinematics kin = hubKinematicsOf(a.text("steady_loads"));
    if (kin != HubKinematics::None) {
        // the steady loads of the trim (conventions.hpp "The frame of the identified hub loads"): M0_x, the
        // propeller's moment on the hub about x_P, from the absorbed shaft torque
        if (t.frame != "P")
            a.fail("steady_loads", fmt::format("needs a TM in frame P (the TM file's frame is '{}')", t.frame), file);
        if (t.trim_torque.size() != t.nV())
            a.fail("steady_loads",
                   fmt::format("the TM file {} records no trim torque per speed (trim/torque: {} values for {} speeds; a TM "
                               "interpolated in V or written without a trim has none): identify the TM again or set "
                               "steady_loads: none",
                               file, t.trim_torque.size(), t.nV()),
                   a.text("steady_loads"));
        std::vector<double> M0x(t.nV());
        for (std::size_t iv = 0; iv < t.nV(); ++iv) {
            if (!std::isfinite(t.trim_torque[iv]))
                a.fail("steady_loads",
                       fmt::format("the TM file {} has no trim torque at V = {:g} m/s (trim/torque is NaN): set steady_loads: none "
                                   "or identify the TM with a trim",
                                   file, t.V[iv]),
                       a.text("steady_loads"));
            M0x[iv] = -rotationSign(sense) * t.trim_torque[iv];
        }
        TabulatedTmOptions so = o;
        so.label = fmt::format("steady loads of TM {} ({})", file, a.path("steady_loads"));
        steady = std::make_shared<SteadyLoadPropeller>(kin, t.V, M0x, so);
        info.checks.push_back(fmt::format("steady_loads: {} (trim torque {:.6g} .. {:.6g} N m from the TM file, {})", toString(kin),
                                          *std::min_element(t.trim_torque.begin(), t.trim_torque.end()),
                                          *std::max_element(t.trim_torque.begin(), t.trim_torque.end()),
                                          t.trim_checksum_verified ? "verified by its trim_checksum"
                                                                   : "not protected: a file written before trim_checksum"));
    }
    info.source = file;
    info.tm_v_min = t.V.front();
    info.tm_v_max = t.V.back();
    info.v_extrapolation = o.allow_v_extrapolation;
    try {
        return std::make_shared<TabulatedPropeller>(t.V, t.freq, std::move(H), o);
    } catch (const Error& e) {
        a.fail("tm_file", e.what());
    }
}

}  // namespace

namespace {
// The attachment keys that take effect with some propeller models only: given with another model they would be
// accepted without effect, so they are errors. (omega is checked per model: see the attachment loop.)
struct KeyOfModels {
    const char* key;
    std::vector<std::string> models;
};
const std::vector<KeyOfModels>& keysOfModels() {
    static const std::vector<KeyOfModels> k = {
        {"propeller_file", {"hr"}},
        {"lift_lag", {"hr"}},
        {"rotor_inertia", {"hr"}},
        {"derivatives", {"hr_derivatives"}},
        {"transform", {"hr_derivatives"}},  // model hr is derived in frame P directly
        {"mirror", {"hr", "tm"}},
        {"tm_file", {"tm"}},
        {"tm_frame", {"tm"}},
        {"tm_units", {"tm"}},
        {"tm_low_speed", {"tm"}},
        {"v_extrapolation", {"tm"}},
        {"structure_carries_propeller_mass", {"tm"}},  // checked against the TM file's mass_removed
        {"allow_rho_mismatch", {"tm"}},
        {"accept_unconverged_trim", {"tm"}},
        {"frequency_extrapolation", {"tm"}},
        {"mask", {"tm"}},
        {"steady_loads", {"tm"}},  // the steady loads come from the TM file's trim
    };
    return k;
}
void checkKeysOfModel(const Record& a, const std::string& model) {
    for (const auto& k : keysOfModels()) {
        if (!a.has(k.key) || std::find(k.models.begin(), k.models.end(), model) != k.models.end()) continue;
        a.fail(k.key, fmt::format("used only with model {}; not used by model {} (remove it)", fmt::join(k.models, " or "), model));
    }
}
}  // namespace

ModalModelFile loadModalModelFile(const std::string& path) {
    return parseModalModelText(schema::readTextFile(path), path);
}

namespace {
// The boolean `theodorsen_lag` of earlier files was replaced by the choice `lift_lag`; say so instead of
// only listing the allowed keys.
void refuseOldLagKey(const std::string& text, const std::string& path) {
    const YAML::Node n = schema::loadYamlText(text, path);
    const YAML::Node props = n.IsMap() ? n["propellers"] : YAML::Node();
    if (!props || !props.IsSequence()) return;
    for (std::size_t i = 0; i < props.size(); ++i) {
        const YAML::Node a = props[i];
        if (!a.IsMap()) continue;
        for (auto it = a.begin(); it != a.end(); ++it)
            if (it->first.IsScalar() && it->first.Scalar() == "theodorsen_lag")
                throw InputError(path, it->first.Mark().line + 1, fmt::format("propellers[{}].theodorsen_lag", i),
                                 "replaced by `lift_lag: at_075R | per_strip | none` (true was per_strip, false none; README "
                                 "\"Houbolt-Reed\")");
    }
}
}  // namespace

ModalModelFile parseModalModelText(const std::string& text, const std::string& path) {
    refuseOldLagKey(text, path);
    const Record r = Record::parseText(text, path, modalFileSchema());
    ModalModelFile out;
    out.file = path;
    out.text = text;
    out.hash = hashText(text);
    out.name = r.text("name");
    out.description = r.text("description");
    out.units = r.text("units");
    // one table of unit factors for the structure, the hub modes, the aerodynamics and the TMs (whirl/tm/units.hpp)
    const tm::UnitFactors uf = tm::unitFactorsToSi(out.units);
    const double eFactor = uf.energy, lFactor = uf.length, qFactor = uf.volume;

    // ---- flutter settings ----
    const Record fl = r.object("flutter");
    out.rho = fl.real("rho");
    const bool flutterRhoGiven = fl.has("rho");
    out.method = fl.text("method") == "pk" ? Method::PK : Method::GMethod;
    out.accept_unconverged = fl.boolean("accept_unconverged");
    out.line_speeds = fl.line();
    {
        const double v0 = fl.real("v_min"), v1 = fl.real("v_max");
        const int nv = fl.integer("n_speeds");
        if (!(v1 > v0)) fl.fail("v_max", fmt::format("must be > v_min = {:g} m/s", v0), fmt::format("{:g}", v1));
        for (int i = 0; i < nv; ++i) out.speeds.push_back(v0 + (v1 - v0) * i / (nv - 1));
    }

    // ---- structure ----
    const Record st = r.object("structure");
    const std::vector<Record> props = r.has("propellers") ? r.objects("propellers") : std::vector<Record>{};
    out.structure_format = st.text("format");
    const bool nas = out.structure_format == "nastran";
    ModalModel& m = out.model;
    const Record ae = r.object("aero");
    std::optional<dlm::ModelAeroInput> dlmIn;  // read before the structure: a NASTRAN structure reads its spline grids
    if (ae.text("kind") == "dlm") dlmIn = dlm::readModelAero(ae, lFactor, path);
    std::optional<dlm::StructuralGrids> nastranGrids;
    std::vector<Mat6Xd> nastranHubModes;  // per attachment (format nastran), basic system, SI
    int n = 0;
    if (nas) {
        std::vector<NastranGridRequest> grids;
        for (const auto& a : props) {
            if (!a.has("grid")) a.fail("grid", "required with a NASTRAN structure (the hub node's GRID ID)");
            for (const char* k : {"hub_modes", "hub_modes_file"})
                if (a.has(k)) a.fail(k, "not used with a NASTRAN structure (the hub modes come from the punch file of `grid`)");
            grids.push_back({a.integer("grid"), &a});
        }
        SplineGridRequest sg;
        if (dlmIn) {
            sg.ids = dlmIn->gridIds();
            sg.fail = [&](int id, const std::string& rule) { detail::failAtSplineGrid(ae, *dlmIn, id, rule); };
        }
        NastranStructure ns = readNastranStructure(st, grids, out.units, uf, sg);
        if (dlmIn)
            nastranGrids = dlm::StructuralGrids{sg.ids, ns.spline_xyz, ns.spline_modes,
                                                fmt::format("bulk data {}, punch file {}", ns.bdf, ns.punch)};
        n = static_cast<int>(ns.modes.size());
        m.M = std::move(ns.M);
        m.K = std::move(ns.K);
        m.D = std::move(ns.D);
        m.g = std::move(ns.g);
        nastranHubModes = std::move(ns.hub_modes);
        out.structure_modes = ns.modes;
        out.structure_sources = {ns.op4, ns.punch, ns.bdf};
        out.warnings.insert(out.warnings.end(), ns.warnings.begin(), ns.warnings.end());
    } else {
        for (const char* k : {"op4", "punch", "bdf", "modes"})
            if (st.has(k)) st.fail(k, "used only with format: nastran");
        if (!st.has("n_modes")) st.fail("n_modes", "required for format inline");
        n = st.integer("n_modes");
        m.M = matrixOrFile(st, "mass", true, n, n);
        checkSymmetric(st, "mass", m.M);
        {
            Eigen::LLT<MatXd> llt(0.5 * (m.M + m.M.transpose()));
            if (llt.info() != Eigen::Success) st.fail(where(st, "mass"), "must be positive definite (Cholesky failed)");
        }
        m.K = matrixOrFile(st, "stiffness", true, n, n);
        checkSymmetric(st, "stiffness", m.K);
        m.D = matrixOrFile(st, "damping", false, n, n);
        m.M *= eFactor;
        m.K *= eFactor;
        if (m.D.size()) m.D *= eFactor;
    }
    if (st.has("structural_damping")) {
        const auto g = st.reals("structural_damping");
        if (static_cast<int>(g.size()) != n)
            st.fail("structural_damping", fmt::format("needs one value per mode ({})", n), std::to_string(g.size()));
        m.g = Eigen::Map<const VecXd>(g.data(), n);
    }
    {
        const std::string names = st.text("mode_names");
        if (!names.empty()) {
            std::string cur;
            for (char c : names + ",") {
                if (c == ',') {
                    const auto a = cur.find_first_not_of(' '), b = cur.find_last_not_of(' ');
                    m.mode_names.push_back(a == std::string::npos ? std::string() : cur.substr(a, b - a + 1));
                    cur.clear();
                } else {
                    cur += c;
                }
            }
            if (static_cast<int>(m.mode_names.size()) != n)
                st.fail("mode_names", fmt::format("needs {} comma-separated names", n), std::to_string(m.mode_names.size()));
        } else if (nas) {
            for (int k : out.structure_modes) m.mode_names.push_back(fmt::format("mode{}", k));  // NASTRAN mode numbers
        }
    }

    // ---- propellers ----
    for (std::size_t ip = 0; ip < props.size(); ++ip) {
        const Record& a = props[ip];
        PropellerInfo info;
        info.name = a.text("name");
        info.model = a.text("model");
        info.line = a.line();
        info.key = a.path("");
        info.added_polar_inertia = a.real("added_polar_inertia");
        if (!nas && a.has("grid")) a.fail("grid", "used only with a NASTRAN structure (structure.format: nastran)");
        checkKeysOfModel(a, info.model);
        // hub modes in the node's axes (SI: m, rad), then in P
        MatXd phi = nas ? MatXd(nastranHubModes[ip]) : matrixOrFile(a, "hub_modes", true, 6, n);
        if (!nas) phi.topRows(3) *= lFactor;
        Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
        if (a.has("node_axes")) {
            const MatXd Rm = fromRows(a.matrix("node_axes"));
            R = Rm;
            if (!(R.transpose() * R - Eigen::Matrix3d::Identity()).isZero(1e-6) || R.determinant() < 0.0)
                a.fail("node_axes", "must be a rotation matrix (orthonormal, determinant +1)");
        }
        phi.topRows(3) = R * phi.topRows(3);
        phi.bottomRows(3) = R * phi.bottomRows(3);
        for (const char* k : {"propeller_file", "derivatives", "tm_file"}) {
            const bool wanted = (info.model == "hr" && std::string(k) == "propeller_file") ||
                                (info.model == "hr_derivatives" && std::string(k) == "derivatives") ||
                                (info.model == "tm" && std::string(k) == "tm_file");
            if (wanted && !a.has(k)) a.fail(k, fmt::format("required for model {}", info.model));
        }
        RotationSense sense = a.has("rotation") ? senseOf(a.text("rotation")) : RotationSense::MinusX;
        double omega = a.has("omega") ? a.real("omega") : 0.0;
        // a TM or a derivative set holds for the rotor speed it was made at: the attachment's omega must be that one
        auto sameOmega = [&](double own, const std::string& what) {
            if (!a.has("omega")) return;
            const double stated = a.real("omega");
            if (std::abs(stated - own) > 1e-9 * own)
                a.fail("omega",
                       fmt::format("{} holds for Omega = {} rad/s and cannot be re-evaluated at another rotor speed (make it at "
                                   "{} rad/s, or drop omega)",
                                   what, own, stated),
                       fmt::format("{}", stated));
            info.checks.push_back(fmt::format("omega: {} rad/s = the attachment's omega", own));
        };
        std::shared_ptr<const PropellerModel> model, steady;
        const Mat4d T = transformOf(a.text("transform"));
        if (info.model == "hr") {
            const std::string propeller_path = a.filePath("propeller_file");
            if (!fs::exists(propeller_path)) a.fail("propeller_file", "the propeller file does not exist", propeller_path);
            HouboltReedParams p = hrParamsFromPropellerFile(propeller_path);
            if (a.boolean("mirror")) {
                if (!a.has("rotation")) a.fail("mirror", "needs the mirrored propeller's `rotation` (opposite to the propeller file's)");
                if (p.sense == sense)
                    a.fail("rotation", fmt::format("mirror: true needs the rotation opposite to the propeller file's '{}'", toString(p.sense)),
                           a.text("rotation"));
                info.checks.push_back(fmt::format("rotation: '{}' of the propeller file mirrored to the attachment's '{}' (mirror: true)",
                                                  toString(p.sense), toString(sense)));
                p.sense = sense;
            } else if (a.has("rotation") && p.sense != sense) {
                a.fail("rotation",
                       fmt::format("the propeller file rotates {} (for the counter-rotating propeller set mirror: true)", toString(p.sense)),
                       a.text("rotation"));
            }
            // the flutter density when the model file states one; its default never shadows the propeller file's
            if (!flutterRhoGiven && std::abs(p.rho - out.rho) > 1e-9 * out.rho)
                a.fail("propeller_file",
                       fmt::format("the propeller file's operating.rho = {} kg/m^3 differs from flutter.rho = {} kg/m^3, which this "
                                   "file does not state (its default): state flutter.rho",
                                   p.rho, out.rho),
                       propeller_path);
            info.checks.push_back(std::abs(p.rho - out.rho) > 1e-9 * out.rho
                                      ? fmt::format("rho: flutter.rho = {} kg/m^3 (the propeller file's operating.rho {} kg/m^3 not used)",
                                                    out.rho, p.rho)
                                      : fmt::format("rho: {} kg/m^3 = the propeller file's operating.rho", out.rho));
            p.rho = out.rho;
            p.lift_lag = liftLagFromString(a.text("lift_lag"));
            if (!a.boolean("rotor_inertia")) p.polar_inertia = 0.0;
            sense = p.sense;
            if (a.has("omega")) {  // Houbolt-Reed strip theory at the stated rotor speed (the blade geometry is the file's)
                info.checks.push_back(fmt::format("omega: {} rad/s of the attachment (the propeller file's Omega {} rad/s not used)",
                                                  omega, p.omega_rot));
                p.omega_rot = omega;
            }
            omega = p.omega_rot;
            info.source = propeller_path;
            try {
                model = std::make_shared<HouboltReedPropeller>(p);
            } catch (const InputError&) {
                throw;
            } catch (const Error& e) {
                a.fail("propeller_file", e.what());
            }
        } else if (info.model == "hr_derivatives") {
            const Record d = a.object("derivatives");
            HrDerivativeSet set;
            set.radius = d.real("radius");
            set.omega_rot = d.real("omega");
            set.rho = out.rho;
            set.sense = sense;
            set.polar_inertia = d.boolean("include_gyroscopic") ? d.real("polar_inertia") : 0.0;
            if (d.has("polar_inertia") && !d.boolean("include_gyroscopic"))
                d.fail("polar_inertia", "is used only with include_gyroscopic: true");
            set.transform = T;
            if (d.text("axes") == "classical" && sense == RotationSense::MinusX) set.transform = set.transform.cwiseProduct(transformOmega());
            const bool axi = d.boolean("axisymmetric");
            if (d.has("table")) {
                for (int i = 0; i < 16; ++i)
                    if (d.has(kCoefficients[i])) d.fail(kCoefficients[i], "give the coefficients either here or in `table`, not both");
                set.tabulated_in_J = true;
                for (const auto& row : d.objects("table")) {
                    set.J.push_back(row.real("J"));
                    if (set.J.size() > 1 && !(set.J.back() > set.J[set.J.size() - 2]))
                        row.fail("J", "must increase from row to row", fmt::format("{:g}", set.J.back()));
                    set.sets.push_back(readCoefficients(row, axi));
                }
            } else {
                set.sets.push_back(readCoefficients(d, axi));
            }
            set.label = fmt::format("HR derivatives ({})", a.path("derivatives"));
            sameOmega(set.omega_rot, fmt::format("the derivative set {}", a.path("derivatives")));
            omega = set.omega_rot;
            model = std::make_shared<DerivativeHrPropeller>(set);
        } else if (info.model == "tm") {
            model = loadTm(a, info, sense, omega, out.rho, steady);  // omega: the TM file's
            sameOmega(omega, fmt::format("the TM file {} (omega_rad_s)", info.source));
        }
        if (info.added_polar_inertia > 0.0 && !(omega > 0.0))
            a.fail("omega", "added_polar_inertia needs the rotor speed (give omega)");
        info.aero_model = model;
        std::vector<std::shared_ptr<const PropellerModel>> parts;
        if (model) parts.push_back(model);
        if (steady) parts.push_back(steady);
        if (info.added_polar_inertia > 0.0) parts.push_back(std::make_shared<GyroscopicPropeller>(info.added_polar_inertia, omega, sense));
        if (parts.empty()) a.fail("added_polar_inertia", "model none needs added_polar_inertia > 0 (otherwise drop the attachment)");
        std::shared_ptr<const PropellerModel> total =
            parts.size() == 1 ? parts.front() : std::make_shared<SumPropeller>(parts);
        info.description = total->describe();
        m.propellers.push_back({info.name, phi, total, sense});
        out.propellers.push_back(info);
    }

    // ---- airframe aerodynamics ----
    out.aero_kind = ae.text("kind");
    if (out.aero_kind == "tabulated") {
        if (!ae.has("table")) ae.fail("table", "required for kind tabulated");
        if (!ae.has("ref_length")) ae.fail("ref_length", "required for kind tabulated");
        std::vector<double> ks;
        std::vector<MatXc> Qs;
        for (const auto& row : ae.objects("table")) {
            const MatXd re = matrixOrFile(row, "re", true, n, n), im = matrixOrFile(row, "im", true, n, n);
            ks.push_back(row.real("k"));
            if (ks.size() > 1 && !(ks.back() > ks[ks.size() - 2])) row.fail("k", "must increase from row to row", fmt::format("{:g}", ks.back()));
            MatXc Q(n, n);
            Q.real() = re * qFactor;
            Q.imag() = im * qFactor;
            Qs.push_back(Q);
        }
        if (ks.size() < 2) ae.fail("table", "needs at least 2 reduced frequencies", std::to_string(ks.size()));
        m.aero = tabulatedAero(ks, Qs, ae.real("ref_length") * lFactor, out.rho, fmt::format("{}: aero.table", path));
    } else if (out.aero_kind == "theodorsen_strips") {
        if (!ae.has("strips")) ae.fail("strips", "required for kind theodorsen_strips");
        std::vector<TheodorsenStrip> strips;
        for (const auto& sr : ae.objects("strips")) {
            TheodorsenStrip s;
            s.span = sr.real("span") * lFactor;
            s.b = 0.5 * sr.real("chord") * lFactor;
            s.a = sr.real("elastic_axis");
            const auto h = sr.reals("plunge"), al = sr.reals("pitch");
            if (static_cast<int>(h.size()) != n) sr.fail("plunge", fmt::format("needs one value per mode ({})", n), std::to_string(h.size()));
            if (static_cast<int>(al.size()) != n) sr.fail("pitch", fmt::format("needs one value per mode ({})", n), std::to_string(al.size()));
            s.plunge = Eigen::Map<const VecXd>(h.data(), n) * lFactor;
            s.pitch = Eigen::Map<const VecXd>(al.data(), n);
            strips.push_back(s);
        }
        if (ae.has("slipstreams")) {
            // thesis Eq. 2.21 / 5.3 as on the doublet-lattice boxes: the strips whose centre lies in a slipstream
            // carry w_kk times their forces (dy default: the total span of those strips)
            const auto rows = ae.objects("strips");
            std::vector<Eigen::Vector3d> centres;
            std::vector<int> index;
            std::vector<double> width;
            for (std::size_t i = 0; i < rows.size(); ++i) {
                if (!rows[i].has("centre")) rows[i].fail("centre", "needed by aero.slipstreams (the strips inside get w_kk)");
                const auto c = rows[i].reals("centre");
                centres.emplace_back(c[0] * lFactor, c[1] * lFactor, c[2] * lFactor);
                index.push_back(static_cast<int>(i));
                width.push_back(strips[i].span);
            }
            Eigen::VectorXd f;
            try {
                f = dlm::slipstreamPointFactors(centres, index, width, dlm::readSlipstreams(ae, lFactor), path);
            } catch (const InputError& e) {
                ae.fail("slipstreams", e.rule(), e.key());
            }
            for (std::size_t i = 0; i < strips.size(); ++i) strips[i].factor = f(static_cast<Eigen::Index>(i));
        }
        const double b = ae.has("ref_length") ? ae.real("ref_length") * lFactor : strips.front().b;
        m.aero = theodorsenStripAero(strips, b, out.rho);
    } else if (out.aero_kind == "dlm") {
        for (const char* k : {"table", "strips"})
            if (ae.has(k)) ae.fail(k, "not used with aero kind dlm");
        m.aero = detail::dlmAirframeAero(ae, std::move(*dlmIn), nastranGrids ? &*nastranGrids : nullptr, n, lFactor,
                                         [](const Record& rr, const std::string& k, bool req, int rows, int cols) {
                                             return matrixOrFile(rr, k, req, rows, cols);
                                         },
                                         out);
    } else {
        for (const char* k : {"table", "strips", "ref_length"})
            if (ae.has(k)) ae.fail(k, "not used without aero kind tabulated / theodorsen_strips / dlm");
    }
    if (out.aero_kind != "dlm") {
        for (const char* k : {"surfaces", "splines", "k_list", "grids", "grids_file", "grid_modes", "grid_modes_file", "mach",
                              "symmetry", "cache"})
            if (ae.has(k)) ae.fail(k, "used only with aero kind dlm");
        if (out.aero_kind != "theodorsen_strips" && ae.has("slipstreams"))
            ae.fail("slipstreams", "used only with aero kind dlm or theodorsen_strips");
    }
    try {
        m.validate();
    } catch (const Error& e) {
        throw InputError(path, 1, "", e.what());
    }
    return out;
}

void checkSpeeds(const ModalModelFile& m, const std::vector<double>& speeds, const std::string& origin) {
    if (speeds.empty()) throw InputError(origin, 0, "speeds", "the speed list is empty");
    for (std::size_t i = 0; i < speeds.size(); ++i) {
        if (!std::isfinite(speeds[i]) || speeds[i] < 0.0)
            throw InputError(origin, 0, "speeds", "speeds must be finite and >= 0 m/s", fmt::format("{:g}", speeds[i]));
        if (i > 0 && !(speeds[i] > speeds[i - 1]))
            throw InputError(origin, 0, "speeds", "speeds must increase strictly", fmt::format("{:g} after {:g}", speeds[i], speeds[i - 1]));
    }
    if (m.model.aero && !(speeds.front() > 0.0))
        throw InputError(origin, 0, "speeds", "airframe aerodynamics need V > 0 (reduced frequency omega b / V)", "0");
    if (m.dlm && m.model.aero) {
        // at the lowest speed the roots lie near the structural frequencies: k = omega b / V_min must be in the list
        VecXd w;
        MatXd shapes;
        structuralModes(m.model, w, shapes);
        const double wmax = w.size() ? w.cwiseAbs().maxCoeff() : 0.0;
        const double kneed = wmax * m.model.aero->ref_length / speeds.front(), klast = m.dlm->input.k_list.back();
        if (kneed > klast)
            throw InputError(m.file, m.dlm->input.k_list_line, "aero.k_list",
                             fmt::format("the reduced frequencies must reach k = omega_max b / V_min = {:.4g} (highest structural "
                                         "frequency {:.4g} rad/s at the lowest speed {:g} m/s of {}); extend k_list or start the "
                                         "speeds higher",
                                         kneed, wmax, speeds.front(), origin),
                             fmt::format("last k {:g}", klast));
    }
    for (const auto& p : m.propellers) {
        if (p.model != "tm" || p.v_extrapolation) continue;
        if (speeds.back() > p.tm_v_max * (1.0 + 1e-12))
            throw InputError(m.file, p.line, p.key + ".tm_file",
                             fmt::format("the speeds ({}) reach {:g} m/s, above the TM file's last speed {:g} m/s ({}); set "
                                         "v_extrapolation: true or extend the TM",
                                         origin, speeds.back(), p.tm_v_max, p.source),
                             fmt::format("{:g} m/s", speeds.back()));
    }
}

}  // namespace whirl::flutter
