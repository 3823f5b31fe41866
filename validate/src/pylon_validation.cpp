// Time-domain vs frequency-domain whirl modes of the 2-DOF pylon (Eigen translation unit: the Simbody
// side is behind the plain interface of whirl/sim/pylon_sim.hpp).
#include "whirl/validate/pylon_validation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <mutex>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "whirl/error.hpp"
#include "whirl/flutter/model.hpp"
#include "whirl/flutter/propeller.hpp"
#include "whirl/flutter/solver.hpp"
#include "whirl/parallel.hpp"
#include "whirl/sim/trim.hpp"

namespace whirl::validate {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

flutter::Mat6Xd hubModes(double a) {  // SPEC §4: theta: (0,0,-a,0,1,0), psi: (0,a,0,0,0,1)
    flutter::Mat6Xd P = flutter::Mat6Xd::Zero(6, 2);
    P(flutter::kZ, 0) = -a;
    P(flutter::kTheta, 0) = 1.0;
    P(flutter::kY, 1) = a;
    P(flutter::kPsi, 1) = 1.0;
    return P;
}

double seconds(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

void interpolateOnset(const std::vector<double>& v, const std::vector<std::vector<double>>& zeta,
                      const std::vector<std::vector<double>>& f, double& vf, double& ff, int& mode) {
    vf = ff = kNaN;
    mode = -1;
    for (std::size_t k = 0; k < zeta.size(); ++k)
        for (std::size_t i = 0; i + 1 < v.size() && i + 1 < zeta[k].size(); ++i) {
            const double z0 = zeta[k][i], z1 = zeta[k][i + 1];
            if (!(z0 > 0 && z1 <= 0)) continue;
            const double t = z0 / (z0 - z1), V = v[i] + t * (v[i + 1] - v[i]);
            if (std::isnan(vf) || V < vf) {
                vf = V;
                ff = f[k][i] + t * (f[k][i + 1] - f[k][i]);
                mode = static_cast<int>(k);
            }
            break;  // the first onset of this mode
        }
}

FlutterSpeedCheck checkFlutterSpeeds(const PylonValidationResult& r, double tolerance) {
    FlutterSpeedCheck c;
    c.rel_difference = kNaN;
    const bool ft = std::isfinite(r.vf_time), ff = std::isfinite(r.vf_frequency);
    if (r.points.empty()) {
        c.text = "no speeds";
        return c;
    }
    const double v0 = r.points.front().v, v1 = r.points.back().v;
    if (ft && ff) {
        c.compared = true;
        c.rel_difference = std::abs(r.vf_time - r.vf_frequency) / r.vf_frequency;
        c.passed = c.rel_difference <= tolerance;
        c.text = fmt::format("time domain {:.2f} m/s, TM {:.2f} m/s ({:.2f} %{})", r.vf_time, r.vf_frequency, 100 * c.rel_difference,
                             c.passed ? "" : fmt::format(" > {:g} %", 100 * tolerance));
        return c;
    }
    if (ft != ff) {
        c.text = fmt::format("{} finds flutter at {:.2f} m/s, {} none in {:g}..{:g} m/s", ft ? "the time domain" : "the TM solution",
                             ft ? r.vf_time : r.vf_frequency, ft ? "the TM solution" : "the time domain", v0, v1);
        return c;
    }
    // no onset in either: nothing to compare; the two domains must then agree on the stability of every mode at
    // every speed (the damping ratios and frequencies are compared by the rest of the acceptance)
    double first_unstable = kNaN;
    for (const auto& p : r.points)
        for (const auto& m : p.modes) {
            if (std::isnan(m.zeta_td) || std::isnan(m.zeta_fd)) {
                c.text = fmt::format("no flutter onset in {:g}..{:g} m/s, and a whirl mode was not found at {:g} m/s: the stability "
                                     "cannot be compared",
                                     v0, v1, p.v);
                return c;
            }
            if ((m.zeta_td <= 0) != (m.zeta_fd <= 0)) {
                c.text = fmt::format("no flutter onset in {:g}..{:g} m/s, but the domains differ in stability at {:g} m/s (damping ratio: "
                                     "time domain {:.4g}, TM {:.4g})",
                                     v0, v1, p.v, m.zeta_td, m.zeta_fd);
                return c;
            }
            if (m.zeta_td <= 0 && std::isnan(first_unstable)) first_unstable = p.v;
        }
    c.passed = true;
    c.text = std::isnan(first_unstable)
                 ? fmt::format("not compared: no flutter onset in {:g}..{:g} m/s, both domains stable at every speed", v0, v1)
                 : fmt::format("not compared: no flutter onset in {:g}..{:g} m/s, both domains unstable from {:g} m/s (start the speeds "
                               "below the flutter speed to compare it)",
                               v0, v1, first_unstable);
    return c;
}

FrequencyDomainResult pylonFrequencyDomain(const propeller::PropellerDefinition& prop, const sim::PylonDefinition& pylon,
                                           const std::vector<identify::PointTM>& tms,
                                           const std::vector<sim::PylonMassProperties>& mass, bool method_pk,
                                           const std::string& steady_loads) {
    using namespace whirl::flutter;
    if (tms.empty() || tms.size() != mass.size()) throw Error("pylonFrequencyDomain: need one mass per TM and at least one TM");
    const std::vector<double>& freq = tms.front().freq;
    const HubKinematics kin = parseHubKinematics(steady_loads);
    std::vector<double> V, M0x;
    std::vector<std::vector<Mat6c>> H(tms.size(), std::vector<Mat6c>(freq.size()));
    for (std::size_t iv = 0; iv < tms.size(); ++iv) {
        const identify::PointTM& t = tms[iv];
        if (t.freq != freq) throw Error("pylonFrequencyDomain: the TMs need one frequency grid");
        if (!t.identified[kY] || !t.identified[kZ] || !t.identified[kTheta] || !t.identified[kPsi])
            throw Error("pylonFrequencyDomain: the TMs need the y, z, theta and psi columns");
        V.push_back(t.v);
        M0x.push_back(t.steady.load[kPhi]);  // the propeller's steady moment on the hub about x_P
        const double m = mass[iv].propeller_mass, It = mass[iv].propeller_transverse;
        for (std::size_t jf = 0; jf < freq.size(); ++jf) {
            Mat6c h;
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) h(i, j) = t.at(jf, i, j);
            // thesis Eq. 4.2-4.3 on the lateral DOFs (x and phi were not identified and do not enter Phi_hub)
            const double w2 = std::pow(2 * kPi * freq[jf], 2);
            h(kY, kY) -= m * w2;
            h(kZ, kZ) -= m * w2;
            h(kTheta, kTheta) -= It * w2;
            h(kPsi, kPsi) -= It * w2;
            H[iv][jf] = h;
        }
    }
    TabulatedTmOptions o;
    o.label = "identified TM (propeller mass removed)";
    std::vector<std::shared_ptr<const PropellerModel>> parts{std::make_shared<TabulatedPropeller>(V, freq, H, o)};
    if (pylon.added_polar_inertia > 0)
        parts.push_back(std::make_shared<GyroscopicPropeller>(pylon.added_polar_inertia, prop.omega, prop.rotation));
    if (kin != HubKinematics::None) {
        TabulatedTmOptions so = o;
        so.label = "steady loads of the identified TM";
        parts.push_back(std::make_shared<SteadyLoadPropeller>(kin, V, M0x, so));
    }
    ModalModel model;
    model.M = MatXd::Zero(2, 2);
    model.M(0, 0) = pylon.i_theta;
    model.M(1, 1) = pylon.i_psi;
    model.K = MatXd::Zero(2, 2);
    model.K(0, 0) = pylon.k_theta;
    model.K(1, 1) = pylon.k_psi;
    if (pylon.damping_theta > 0 || pylon.damping_psi > 0) {
        model.D = MatXd::Zero(2, 2);
        model.D(0, 0) = pylon.damping_theta;
        model.D(1, 1) = pylon.damping_psi;
    }
    model.mode_names = {"theta", "psi"};
    model.propellers.push_back({"propeller", hubModes(pylon.pivot_distance), std::make_shared<SumPropeller>(parts), prop.rotation});
    SolverOptions opt;
    opt.method = method_pk ? Method::PK : Method::GMethod;
    opt.threads = 1;
    const FlutterResult r = solveFlutter(model, V, opt);
    FrequencyDomainResult out;
    out.modes.resize(V.size());
    const Mat6Xd P = hubModes(pylon.pivot_distance);
    for (std::size_t iv = 0; iv < V.size(); ++iv) {
        for (const ModeBranch& b : r.modes) {
            const RootPoint& p = b.points[iv];
            const Eigen::Matrix<cdouble, 6, 1> X = P.cast<cdouble>() * p.shape;
            const double orbit = p.omega * std::imag(X(kY) * std::conj(X(kZ)));
            ModeComparison c;
            c.direction = orbit * rotationSign(prop.rotation) > 0 ? +1 : -1;
            c.f_fd = p.omega / (2 * kPi);
            c.zeta_fd = -p.sigma / std::hypot(p.sigma, p.omega);
            out.modes[iv].push_back(c);
        }
        std::sort(out.modes[iv].begin(), out.modes[iv].end(), [](const ModeComparison& a, const ModeComparison& b) {
            return a.direction != b.direction ? a.direction < b.direction : a.f_fd < b.f_fd;
        });
    }
    out.vf_solver = out.f_flutter_solver = kNaN;
    for (const FlutterPoint& fp : r.flutter_points)
        if (fp.onset) {
            out.vf_solver = fp.V;
            out.f_flutter_solver = fp.f_hz;
            break;
        }
    return out;
}

PylonValidationResult validatePylon(const propeller::PropellerDefinition& prop, const sim::PylonDefinition& pylon,
                                    const std::vector<double>& speeds, const PylonValidationSettings& s,
                                    const std::function<void(std::size_t, std::size_t)>& progress) {
    if (speeds.empty()) throw Error("validatePylon: no speeds");
    for (std::size_t i = 0; i < speeds.size(); ++i)
        if (!(speeds[i] >= 0) || (i > 0 && !(speeds[i] > speeds[i - 1])))
            throw Error("validatePylon: the speeds must be >= 0 and strictly increasing");
    if (s.sim.blades == sim::BladeModel::Modal)
        throw Error("validatePylon: modal blades need a prescribed hub (no free-pylon model): use rigid or chain blades");
    const std::size_t n = speeds.size();
    PylonValidationResult out;
    out.points.resize(n);
    std::vector<identify::PointTM> tms(n);
    std::vector<std::vector<sim::WhirlMode>> td(n);
    std::mutex progress_mutex;
    std::size_t done = 0;
    // the speeds in parallel, each speed's identification runs nested in the same loop (whirl/parallel.hpp)
    parallelFor(n, s.threads, [&](std::size_t iv) {
        const double V = speeds[iv];
        PylonValidationPoint& pt = out.points[iv];
        pt.v = V;
        const auto t0 = std::chrono::steady_clock::now();
        double pitch = s.pitch_075;
        if (!s.trim.empty()) {
            sim::SimSettings b = s.sim;
            b.pitch_075 = 0;  // the trim's own first guess (order-independent)
            pitch = sim::trimmedPitch(sim::trimPropeller(prop, b, sim::parseTrimLaw(s.trim), prop.operating, V));
        }
        pt.pitch_075 = pitch;
        identify::IdentifySettings is;
        is.sim = s.sim;
        is.pulse = s.pulse;
        is.threads = s.threads;
        tms[iv] = identify::identifyPoint(prop, is, V, pitch);
        pt.tm_wall_s = seconds(t0);
        const auto t1 = std::chrono::steady_clock::now();
        sim::SimSettings ts = s.sim;
        ts.v = V;
        ts.pitch_075 = pitch;
        ts.accuracy = s.time_accuracy;
        const sim::PylonSimulation ps(prop, ts, pylon);
        pt.mass = ps.massProperties();
        const sim::PylonHistory h = ps.simulate(s.initial, s.t_end, s.dt_out);
        const sim::WhirlFit wf = sim::fitWhirlModes(h, prop.rotation, pylon.pivot_distance, sim::pylonFitSettings(s.dt_out));
        td[iv] = wf.whirl;
        pt.fit_residual = wf.fit.residual;
        pt.td_steps = h.steps;
        pt.td_wall_s = seconds(t1);
        std::lock_guard<std::mutex> lock(progress_mutex);
        ++done;
        spdlog::info("validate V = {:.2f} m/s: pitch {:.3f} deg, TM {:.1f} s, free run {:.1f} s ({} steps)", V, pitch * kRadToDeg,
                     pt.tm_wall_s, pt.td_wall_s, pt.td_steps);
        if (progress) progress(done, n);
    });
    std::vector<sim::PylonMassProperties> mass(n);
    for (std::size_t iv = 0; iv < n; ++iv) mass[iv] = out.points[iv].mass;
    const FrequencyDomainResult fd = pylonFrequencyDomain(prop, pylon, tms, mass, s.method_pk, s.steady_loads);
    // the thesis' method beside it: the same TMs without the steady-load term
    const bool compare = s.steady_loads != "none";
    const FrequencyDomainResult fd0 = compare ? pylonFrequencyDomain(prop, pylon, tms, mass, s.method_pk, "none") : FrequencyDomainResult{};
    out.vf_solver = fd.vf_solver;
    out.f_flutter_solver = fd.f_flutter_solver;
    // pair the modes by whirl direction (the time-domain fit gives the two dominant oscillatory modes)
    std::vector<std::vector<double>> zt(2), ft(2), zf(2), ff(2);
    for (std::size_t iv = 0; iv < n; ++iv) {
        PylonValidationPoint& pt = out.points[iv];
        pt.modes = fd.modes[iv];
        for (std::size_t k = 0; k < pt.modes.size(); ++k) {
            const bool have = compare && k < fd0.modes[iv].size() && fd0.modes[iv][k].direction == pt.modes[k].direction;
            pt.modes[k].f_fd_hub_fixed = have ? fd0.modes[iv][k].f_fd : kNaN;
            pt.modes[k].zeta_fd_hub_fixed = have ? fd0.modes[iv][k].zeta_fd : kNaN;
        }
        std::vector<bool> used(td[iv].size(), false);
        for (ModeComparison& c : pt.modes) {
            int best = -1;
            for (std::size_t k = 0; k < td[iv].size(); ++k)  // same direction, nearest frequency
                if (!used[k] && td[iv][k].direction == c.direction &&
                    (best < 0 || std::abs(td[iv][k].f_hz - c.f_fd) < std::abs(td[iv][best].f_hz - c.f_fd)))
                    best = static_cast<int>(k);
            if (best < 0) {
                spdlog::warn("validate V = {:.2f} m/s: no {} whirl mode in the time-domain fit", pt.v, c.direction < 0 ? "backward" : "forward");
                c.f_td = c.zeta_td = kNaN;
                continue;
            }
            used[best] = true;
            c.f_td = td[iv][best].f_hz;
            c.zeta_td = td[iv][best].zeta;
        }
        for (std::size_t k = 0; k < 2 && k < pt.modes.size(); ++k) {
            zt[k].push_back(pt.modes[k].zeta_td);
            ft[k].push_back(pt.modes[k].f_td);
            zf[k].push_back(pt.modes[k].zeta_fd);
            ff[k].push_back(pt.modes[k].f_fd);
        }
    }
    int mt = -1, mf = -1;
    interpolateOnset(speeds, zt, ft, out.vf_time, out.f_flutter_time, mt);
    interpolateOnset(speeds, zf, ff, out.vf_frequency, out.f_flutter_frequency, mf);
    out.direction_time = mt < 0 ? 0 : out.points.front().modes[mt].direction;
    out.direction_frequency = mf < 0 ? 0 : out.points.front().modes[mf].direction;
    return out;
}

}  // namespace whirl::validate
