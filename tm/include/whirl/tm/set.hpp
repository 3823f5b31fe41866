// The transfer-matrix (TM) set: the hub transfer matrices H(V, f) of one configuration (propeller + blade variant +
// trim) with their per-speed trim and quality results and the attributes that say what they are, and its checks.
// TransferMatrixSet::members is the one declaration of its members: the TM file's writer, reader, checksums and
// the child-process transfer of a read (tm/src/file.cpp) and the attribute checks (validateAttributes) are generated
// from it, so that a member cannot be written but not read, checked but not protected, or lost on the way back from
// the reading process. The file format itself: file.hpp.
#pragma once

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace whirl::tm {

// the prefix of an entry of `operations` that records a warning about the inputs (written by the identification,
// repeated by the flutter loader among its input warnings)
inline constexpr const char* kInputWarning = "input warning: ";

// Where a member of a TM set is kept in its file.
enum class Store {
    Data,        // a required dataset at the root: V, freq; H as H_re and H_im [nV][nf][6][6]
    PerSpeed,    // an optional dataset of one value per speed in a group ("trim/thrust"); empty: not written
    Attribute,   // an attribute of the root group: a number, a text, a flag (1 / 0), an integer, texts (one per line)
    ReadResult,  // not in the file: what reading it verified
};
// The rule an attribute obeys (validateAttributes, on writing and reading).
enum class Rule {
    Any,
    Positive,     // finite and > 0
    NonNegative,  // finite and >= 0
    OneOf,        // one of Member::choices
    NotEmpty,
};

// One member of a TM set in its file (TransferMatrixSet::members).
struct Member {
    const char* name = "";      // the dataset's path or the attribute's name
    Store store = Store::Attribute;
    Rule rule = Rule::Any;
    const char* unit = "";      // in the messages of Rule::Positive / NonNegative, e.g. " kg/m^3"
    const char* choices = "";   // Rule::OneOf: the allowed texts, separated by '|'
    int checksum = 0;           // > 0: covered by the `checksum` attribute, at this place of its order (dataChecksum)
    int checksum_since = 1;     // the format version from which `checksum` covers it
    bool trim_checksum = false; // covered by the `trim_checksum` attribute

    constexpr Member positive(const char* u = "") const { return with(Rule::Positive, u, ""); }
    constexpr Member nonNegative(const char* u = "") const { return with(Rule::NonNegative, u, ""); }
    constexpr Member oneOf(const char* c) const { return with(Rule::OneOf, "", c); }
    constexpr Member notEmpty() const { return with(Rule::NotEmpty, "", ""); }
    constexpr Member inChecksum(int place, int since = 1) const {
        Member m = *this;
        m.checksum = place;
        m.checksum_since = since;
        return m;
    }
    constexpr Member inTrimChecksum() const {
        Member m = *this;
        m.trim_checksum = true;
        return m;
    }

private:
    constexpr Member with(Rule r, const char* u, const char* c) const {
        Member m = *this;
        m.rule = r;
        m.unit = u;
        m.choices = c;
        return m;
    }
};
constexpr Member data(const char* name) { return Member{name, Store::Data}; }
constexpr Member perSpeed(const char* name) { return Member{name, Store::PerSpeed}; }
constexpr Member attribute(const char* name) { return Member{name, Store::Attribute}; }
constexpr Member readResult(const char* name) { return Member{name, Store::ReadResult}; }

struct TransferMatrixSet {
    // ---- data ----
    std::vector<double> V;                   // m/s
    std::vector<double> freq;                // Hz
    std::vector<std::complex<double>> H;     // [nV][nf][6][6], row-major (i = load, j = DOF)

    // per-V trim results (empty or nV values; NaN where not available)
    std::vector<double> trim_pitch_075;  // rad, blade angle at 0.75 R
    std::vector<double> trim_thrust;     // N (along +x_P, i.e. pulling forward)
    std::vector<double> trim_torque;     // N m (shaft torque absorbed by the propeller)
    std::vector<double> trim_power;      // W
    std::vector<double> trim_converged;  // 1 / 0
    // the isolated blade at the trim (modal blades; sim::bladeAloneStability): largest real part of its
    // eigenvalues (1/s; > 0: the blade is unstable on its own, independent of whirl) and that root's frequency
    std::vector<double> trim_blade_max_real;  // 1/s
    std::vector<double> trim_blade_freq;      // Hz
    // per-V quality metrics (empty or nV values; NaN = not computed)
    std::vector<double> quality_linearity;            // relative H change at a second amplitude
    std::vector<double> quality_end_residual;         // response left at the end / its peak
    std::vector<double> quality_mirror_error;         // mirrored vs identified DOFs, relative
    std::vector<double> quality_low_frequency_error;  // low-frequency limit vs quasi-static, relative
    std::vector<double> quality_periodic_remainder;   // linear method: response at w + k Omega, k != 0, relative
    std::vector<double> quality_linear_deviation;     // pulse method cross-checked: |H_pulse - H_linear|, relative

    // ---- attributes ----
    std::string frame = "P";                       // conventions.hpp kFrameP ("P" or a description of P)
    std::string units = "SI";                      // "SI" (kg, m, s, N, rad) or "t-mm-s" after a unit op
    std::string dof_order = "x,y,z,phi,theta,psi";
    std::string load_order = "Fx,Fy,Fz,Mx,My,Mz";
    std::string load_sign = "loads by the propeller on the hub node, moments about the hub centre";
    std::string rotation = "minus_x";              // rotation sense (conventions.hpp): minus_x | plus_x
    double omega = 0.0;                            // rad/s
    double rho = 0.0;                              // kg/m^3
    std::string blade_variant = "rigid";           // rigid | modal | chain
    double k_scale = 1.0, m_scale = 1.0;
    int n_modes = 0;                               // blade modes in the model (0 = rigid)
    std::string trim_law;                          // windmill | power | tq | fixed pitch ...
    std::string pulse_shape = "raised_cosine";
    double pulse_amplitude = 0.0;                  // m or rad
    double pulse_width = 0.0;                      // s
    double pulse_samples_per_width = 0.0;
    double pulse_record_widths = 0.0;
    double f_max = 0.0;                            // Hz
    bool mass_removed = false;                     // propeller mass eliminated (Eq. 4.2-4.3)
    bool gyroscopic_included = true;               // gyroscopic terms of the modelled inertia are in H
    std::string mask = "none";                     // none | mask1 | mask2 | mask3
    std::vector<std::string> operations;           // post-processing applied, in order (provenance)
    std::string inputs;                            // canonical text of the inputs that made H (identify/tm_set.hpp)
    std::string model_file, model_text, model_hash;
    std::string whirl_version;                     // set by writeTmFile when empty
    // what the file's checksum verified on reading: "all" (the `checksum` attribute: see dataChecksum) or "H"
    // (an older file with only H_checksum; its attributes are not protected); "" for a set not read from a file
    std::string checksum_scope;
    // whether the trim datasets (pitch, thrust, torque, power, converged; the steady-load term of the flutter
    // equation uses the torque) were verified by the file's `trim_checksum` (files written before it: false)
    bool trim_checksum_verified = false;

    // Every member once, in the order of the file (datasets, then attributes after format and format_version),
    // with its place in the file, its rule and the checksums that cover it: v(const Member&, member&). The order of
    // `checksum` (its places) is that of the files written so far. tests/tm/test_tm_members.cpp counts the members of
    // the struct independently of this table: a member added to the struct but not here fails that test.
    template <class Self, class F>
    static void members(Self& s, F&& v) {
        v(data("V").inChecksum(1), s.V);
        v(data("freq").inChecksum(2), s.freq);
        v(data("H").inChecksum(3), s.H);
        v(perSpeed("trim/pitch_075").inTrimChecksum(), s.trim_pitch_075);
        v(perSpeed("trim/thrust").inTrimChecksum(), s.trim_thrust);
        v(perSpeed("trim/torque").inTrimChecksum(), s.trim_torque);
        v(perSpeed("trim/power").inTrimChecksum(), s.trim_power);
        v(perSpeed("trim/converged").inTrimChecksum(), s.trim_converged);
        v(perSpeed("trim/blade_max_real"), s.trim_blade_max_real);
        v(perSpeed("trim/blade_freq"), s.trim_blade_freq);
        v(perSpeed("quality/linearity"), s.quality_linearity);
        v(perSpeed("quality/end_residual"), s.quality_end_residual);
        v(perSpeed("quality/mirror_error"), s.quality_mirror_error);
        v(perSpeed("quality/low_frequency_error"), s.quality_low_frequency_error);
        v(perSpeed("quality/periodic_remainder"), s.quality_periodic_remainder);
        v(perSpeed("quality/linear_deviation"), s.quality_linear_deviation);
        v(attribute("frame").notEmpty().inChecksum(8), s.frame);
        v(attribute("units").oneOf("SI|t-mm-s").inChecksum(9), s.units);
        v(attribute("dof_order").oneOf("x,y,z,phi,theta,psi").inChecksum(12, 2), s.dof_order);
        v(attribute("load_order").oneOf("Fx,Fy,Fz,Mx,My,Mz").inChecksum(13, 2), s.load_order);
        v(attribute("load_sign").inChecksum(14, 2), s.load_sign);
        v(attribute("rotation").oneOf("minus_x|plus_x").inChecksum(10), s.rotation);
        v(attribute("omega_rad_s").positive(" rad/s").inChecksum(5), s.omega);
        v(attribute("rho_kg_m3").nonNegative(" kg/m^3").inChecksum(4), s.rho);  // 0: a vacuum identification
        v(attribute("blade_variant").oneOf("rigid|modal|chain"), s.blade_variant);
        v(attribute("k_scale").positive(), s.k_scale);
        v(attribute("m_scale").positive(), s.m_scale);
        v(attribute("n_modes").nonNegative(), s.n_modes);
        v(attribute("trim_law"), s.trim_law);
        v(attribute("pulse_shape"), s.pulse_shape);
        v(attribute("pulse_amplitude").nonNegative(), s.pulse_amplitude);
        v(attribute("pulse_width_s").nonNegative(" s"), s.pulse_width);
        v(attribute("pulse_samples_per_width").nonNegative(), s.pulse_samples_per_width);
        v(attribute("pulse_record_widths").nonNegative(), s.pulse_record_widths);
        v(attribute("f_max_hz").nonNegative(" Hz"), s.f_max);
        v(attribute("mass_removed").inChecksum(6), s.mass_removed);
        v(attribute("gyroscopic_included").inChecksum(7), s.gyroscopic_included);
        v(attribute("mask").oneOf("none|mask1|mask2|mask3").inChecksum(11), s.mask);
        v(attribute("operations"), s.operations);
        v(attribute("inputs"), s.inputs);
        v(attribute("model_file"), s.model_file);
        v(attribute("model_text"), s.model_text);
        v(attribute("model_hash"), s.model_hash);
        v(attribute("whirl_version"), s.whirl_version);
        v(readResult("checksum_scope"), s.checksum_scope);
        v(readResult("trim_checksum_verified"), s.trim_checksum_verified);
    }

    std::size_t nV() const { return V.size(); }
    std::size_t nf() const { return freq.size(); }
    std::size_t index(std::size_t iv, std::size_t jf, int i, int j) const { return ((iv * freq.size() + jf) * 6 + i) * 6 + j; }
    std::complex<double>& at(std::size_t iv, std::size_t jf, int i, int j) { return H[index(iv, jf, i, j)]; }
    const std::complex<double>& at(std::size_t iv, std::size_t jf, int i, int j) const { return H[index(iv, jf, i, j)]; }
    void resize(std::size_t nv, std::size_t nfreq);  // V, freq and H (zeros)
    // Throws whirl::Error (prefixed with `who`) when sizes, ordering or values of the data are inconsistent: V and
    // freq non-empty, finite, >= 0 and strictly increasing, H of nV x nf x 6 x 6 finite entries, every per-speed
    // list empty or of nV values.
    void validate(const std::string& who) const;
    // Throws whirl::Error (prefixed with `who`) when an attribute breaks its rule (members): rho finite and >= 0 (0:
    // a vacuum TM), omega finite and > 0, k_scale and m_scale finite and > 0, n_modes >= 0, f_max and the pulse
    // parameters finite and >= 0, units SI | t-mm-s, rotation minus_x | plus_x, mask none | mask1 | mask2 | mask3,
    // blade_variant rigid | modal | chain, the DOF and load orders of conventions.hpp, frame not empty. writeTmFile
    // and readTmFile call it, the identification before its first simulation.
    void validateAttributes(const std::string& who) const;
};

}  // namespace whirl::tm
