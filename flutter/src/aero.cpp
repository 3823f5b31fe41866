// Theodorsen's function and the typical-section aerodynamic matrix.
#include "whirl/flutter/aero.hpp"

#include "cubic_spline.hpp"

#include "whirl/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace whirl::flutter {

cdouble theodorsenC(double k) {
    if (k < 0.0) return std::conj(theodorsenC(-k));
    if (k < 1e-12) return 1.0;
    // Hankel functions of the second kind H_n^(2) = J_n - i Y_n (Theodorsen, NACA Rep. 496).
    const cdouble H1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
    const cdouble H0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
    return H1 / (H1 + cdouble(0.0, 1.0) * H0);
}

MatXc typicalSectionQ(double k, double b, double a, double span) {
    // Q such that [-L, M_alpha] = q_inf Q [h, alpha], q_inf = rho U^2 / 2, from the harmonic forms
    // h' = i k (U/b) h, h'' = -k^2 (U/b)^2 h (see aero.hpp for L and M_alpha).
    const cdouble C = theodorsenC(k);
    const cdouble ik(0.0, k);
    const double pi = kPi;
    MatXc Q(2, 2);
    Q(0, 0) = 2.0 * pi * (k * k - 2.0 * C * ik);
    Q(0, 1) = -2.0 * pi * b * (ik + a * k * k + 2.0 * C * (1.0 + (0.5 - a) * ik));
    Q(1, 0) = 2.0 * pi * b * (-a * k * k + 2.0 * (a + 0.5) * C * ik);
    Q(1, 1) = 2.0 * pi * b * b *
              (-(0.5 - a) * ik + (0.125 + a * a) * k * k + 2.0 * (a + 0.5) * C * (1.0 + (0.5 - a) * ik));
    return span * Q;
}

AirframeAero typicalSectionAero(double b, double a, double rho, double span, MatXd modes) {
    if (!(b > 0.0)) throw Error(fmt::format("typical section: semichord b must be > 0 (got {})", b));
    if (!(rho > 0.0)) throw Error(fmt::format("typical section: rho must be > 0 (got {})", rho));
    if (modes.size() != 0 && modes.rows() != 2)
        throw Error(fmt::format("typical section: mode matrix must have 2 rows (h, alpha), got {}", modes.rows()));
    AirframeAero aero;
    aero.ref_length = b;
    aero.rho = rho;
    if (modes.size() == 0) {
        aero.Q = [=](double k) { return typicalSectionQ(k, b, a, span); };
    } else {
        aero.Q = [=](double k) -> MatXc {
            const MatXc P = modes.cast<cdouble>();
            return P.transpose() * typicalSectionQ(k, b, a, span) * P;
        };
    }
    return aero;
}

}  // namespace whirl::flutter

namespace whirl::flutter {

AirframeAero tabulatedAero(std::vector<double> k, std::vector<MatXc> Q, double ref_length, double rho, std::string label) {
    if (k.size() < 2) throw Error(fmt::format("{}: need at least 2 reduced frequencies (got {})", label, k.size()));
    if (Q.size() != k.size()) throw Error(fmt::format("{}: {} matrices for {} reduced frequencies", label, Q.size(), k.size()));
    for (std::size_t i = 0; i < k.size(); ++i) {
        if (!(k[i] >= 0.0) || !std::isfinite(k[i])) throw Error(fmt::format("{}: k[{}] must be >= 0 (got {})", label, i, k[i]));
        if (i > 0 && !(k[i] > k[i - 1])) throw Error(fmt::format("{}: k must increase strictly (k[{}] = {} after {})", label, i, k[i], k[i - 1]));
        if (Q[i].rows() != Q[0].rows() || Q[i].cols() != Q[0].cols() || Q[i].rows() != Q[i].cols())
            throw Error(fmt::format("{}: Q[{}] is {} x {}, expected square and equal to Q[0]", label, i, Q[i].rows(), Q[i].cols()));
    }
    // natural cubic spline per element, its exact derivative as dQdk
    struct Table {
        CubicSpline<MatXc> spline;
        std::string label;
        void check(double x) const {
            const std::vector<double>& k = spline.knots();
            const double tol = 1e-9 * std::max(1.0, k.back());
            if (x < k.front() - tol || x > k.back() + tol)
                throw Error(fmt::format("{}: reduced frequency k = {:.6g} is outside the table [{:.6g}, {:.6g}]", label, x,
                                        k.front(), k.back()));
        }
    };
    auto t = std::make_shared<Table>(Table{CubicSpline<MatXc>(std::move(k), std::move(Q), SplineEnds::Natural), std::move(label)});
    AirframeAero a;
    a.ref_length = ref_length;
    a.rho = rho;
    a.k_min = t->spline.knots().front();
    a.Q = [t](double x) -> MatXc {
        t->check(x);
        return t->spline.value(x);
    };
    a.dQdk = [t](double x) -> MatXc {
        t->check(x);
        return t->spline.derivative(x);
    };
    return a;
}

AirframeAero theodorsenStripAero(std::vector<TheodorsenStrip> strips, double ref_length, double rho) {
    if (strips.empty()) throw Error("Theodorsen strips: no strips given");
    if (!(ref_length > 0.0)) throw Error(fmt::format("Theodorsen strips: reference length must be > 0 (got {})", ref_length));
    const Eigen::Index n = strips.front().plunge.size();
    std::vector<MatXc> P;
    for (std::size_t i = 0; i < strips.size(); ++i) {
        const auto& s = strips[i];
        if (!(s.span > 0.0) || !(s.b > 0.0))
            throw Error(fmt::format("Theodorsen strip {}: span and semichord must be > 0 (got {}, {})", i, s.span, s.b));
        if (s.plunge.size() != n || s.pitch.size() != n)
            throw Error(fmt::format("Theodorsen strip {}: plunge and pitch need {} values each (got {}, {})", i, n,
                                    s.plunge.size(), s.pitch.size()));
        MatXc Ps(2, n);
        Ps.row(0) = s.plunge.transpose().cast<cdouble>();
        Ps.row(1) = s.pitch.transpose().cast<cdouble>();
        P.push_back(Ps);
    }
    AirframeAero a;
    a.ref_length = ref_length;
    a.rho = rho;
    a.Q = [strips, P, ref_length, n](double k) -> MatXc {
        MatXc Q = MatXc::Zero(n, n);
        for (std::size_t i = 0; i < strips.size(); ++i) {
            const auto& s = strips[i];
            Q += s.factor * (P[i].transpose() * typicalSectionQ(k * s.b / ref_length, s.b, s.a, s.span) * P[i]);
        }
        return Q;
    };
    return a;
}

}  // namespace whirl::flutter
