// What the Houbolt-Reed propeller (rigid blades, strip theory; thesis §2.3.2, Eq. 2.16-2.19) takes from a propeller
// file. Plain data of this library; whirl_inputs turns it into flutter::HouboltReedParams (whirl/inputs/hr_propeller_file.hpp).
#pragma once

#include <string>
#include <vector>

#include "whirl/conventions.hpp"

namespace whirl::propeller {

struct HouboltReedInputs {
    int n_blades = 0;
    double radius = 0;                // m, tip radius R
    std::vector<double> r;            // m, 41 equally spaced stations from the root to the tip radius
    std::vector<double> chord;        // m, the blade's chord at r (linear between the file's stations)
    double omega = 0;                 // rad/s, propeller.omega
    RotationSense rotation = RotationSense::MinusX;
    double lift_slope = 0;            // 1/rad, aero.cl_alpha
    // kg m^2: the polar inertia of the modelled rotating parts (blades + hub at the nominal pitch, with the m_scale
    // compensation of keep_polar_inertia, + extra_polar_inertia), for the gyroscopic term
    double polar_inertia = 0;
    double rho = 0;                   // kg/m^3, operating.rho (a caller may replace it by a density it is given)
};

// The Houbolt-Reed inputs of the propeller file `path` (loadPropeller: whirl::InputError naming the file, line and
// key for bad input, also for a blade file).
HouboltReedInputs houboltReedInputs(const std::string& path);

}  // namespace whirl::propeller
