// The time history of the propeller under prescribed hub motion (PropellerSimulation::simulate): the blades in groups,
// one System per group (the blades are dynamically independent under prescribed hub motion), the groups run in
// parallel (whirl/parallel.hpp), each stepped and sampled by its StepPolicy (stepping.hpp), the hub loads summed.
// SimTK translation unit: no Eigen here.
#include <algorithm>
#include <cmath>
#include <exception>

#include "propeller_sim_impl.hpp"
#include "stepping.hpp"
#include "whirl/error.hpp"
#include "whirl/parallel.hpp"

namespace whirl::sim {

std::vector<HubLoadSample> PropellerSimulation::simulate(const HubMotion& motion, double t_end, double dt_out,
                                                         double t_first, SimulationStats* stats) const {
    const Impl& m = *impl_;
    if (!(dt_out > 0) || !(t_end >= 0)) throw Error("simulate: need dt_out > 0 and t_end >= 0");
    const Steady& st = steady();  // the run starts from the steady state
    const ChainBladeData* cd = m.chain.get();
    if (!(t_first >= 0) || t_first > t_end) throw Error("simulate: need 0 <= t_first <= t_end");
    const int ns = static_cast<int>(std::floor((t_end - t_first) / dt_out + 1e-9)) + 1;
    const int nb = m.prop.n_blades;
    // blade groups: one System per group, the groups in parallel (SimSettings::threads)
    const int ng = std::max(1, std::min(nb, threadCount(m.set.threads)));
    std::vector<std::vector<int>> groups(ng);
    for (int k = 0; k < nb; ++k) groups[k % ng].push_back(k);
    std::vector<std::vector<HubLoadSample>> per(ng, std::vector<HubLoadSample>(ns));
    std::vector<SimulationStats> group_stats(ng);
    auto runGroup = [&](std::size_t g) {
        const std::unique_ptr<PropellerSystem> sys = m.makeSystem(groups[g], motion, st);
        PropellerSystem& b = *sys;
        const bool first = groups[g].front() == 0;
        Sampling out;
        out.t_first = t_first;
        out.dt_out = dt_out;
        out.ns = ns;
        out.sample = [&](const SimTK::State& s, int i) {
            HubLoadSample& hs = per[g][i];
            hs.t = t_first + i * dt_out;
            hs.load = b.hubLoads(s);
            if (first) hs.tip = b.prop->tip(s, m.data);
        };
        if (m.data.n_modes == 0 && !cd && !m.set.unsteady_lift)  // rigid quasi-steady blades: no states
            sampleWithoutStates(b, out);
        else if (m.set.step == StepPolicy::Bdf)
            group_stats[g] = stepBdf(b, motion, m.set, m.prop.omega, out);
        else if (m.set.step == StepPolicy::Capped)
            group_stats[g] = stepCapped(b, m.set, out);
        else
            group_stats[g] = stepFree(b, motion, m.set, out);
    };
    try {  // the exception of the first group that failed, as it was thrown
        parallelFor(static_cast<std::size_t>(ng), ng, runGroup);
    } catch (...) {
        rethrowWithContext(std::current_exception(), "simulate");
    }
    if (stats) {
        *stats = SimulationStats();
        for (const SimulationStats& g : group_stats) {
            stats->steps += g.steps;
            stats->attempts += g.attempts;
            stats->realizations += g.realizations;
        }
    }
    std::vector<HubLoadSample> out(ns);
    for (int i = 0; i < ns; ++i) {
        out[i].t = per[0][i].t;
        out[i].tip = per[0][i].tip;
        for (int g = 0; g < ng; ++g)
            for (int j = 0; j < 6; ++j) out[i].load[j] += per[g][i].load[j];
        m.mirrorLoads(out[i].load);
    }
    return out;
}

}  // namespace whirl::sim
