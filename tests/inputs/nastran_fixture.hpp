// Test fixture: a modal model's NASTRAN files (OP4 generalised matrices, SOL 103 punch eigenvectors, bulk
// data GRID/CORD2R) written with the whirl_nastran writers, for the modal-model loader tests.
#pragma once

#include "whirl/nastran/bdf.hpp"
#include "whirl/nastran/op4.hpp"
#include "whirl/nastran/punch.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace whirl::flutter::test {

struct NastranFiles {
    Eigen::MatrixXd MHH, KHH, BHH, K4HH;  // all modes; BHH / K4HH empty = not written
    std::vector<double> eigenvalues;      // one per mode (mode numbers 1..n)
    // hub-grid eigenvector components in BASIC (rows T1 T2 T3 R1 R2 R3, one column per mode) per grid ID;
    // written in the grid's CD system (u_cd = R_basic_cd^T u_basic)
    std::map<int, Eigen::Matrix<double, 6, Eigen::Dynamic>> basic;
    std::map<int, int> cd;                           // grid -> CD system ID (0 = basic)
    std::map<int, Eigen::Matrix3d> systems;          // CD system ID -> R_basic_local (exact entries in the tests)
    nastran::Op4WriteOptions op4Options;
    double length_unit_m = 1.0;  // the files' length unit (1e-3: mm): GRID id at x = id mm, a plausible size

    // Writes DIR/model.op4, DIR/modes.pch, DIR/grids.bdf.
    void write(const std::filesystem::path& dir) const {
        std::vector<nastran::Op4Matrix> mats;
        auto add = [&](const char* name, const Eigen::MatrixXd& A, int form) {
            if (A.size() == 0) return;
            nastran::Op4Matrix m;
            m.name = name;
            m.form = form;
            m.type = 2;
            m.real = A;
            mats.push_back(m);
        };
        add("MHH", MHH, 6);
        add("KHH", KHH, 6);
        add("BHH", BHH, 6);
        add("K4HH", K4HH, 6);
        nastran::writeOp4((dir / "model.op4").string(), mats, op4Options);

        nastran::BulkData bulk;
        for (const auto& [id, R] : systems) {
            nastran::CoordSystem c;
            c.id = id;
            c.R_basic_local = R;
            c.origin_basic = Eigen::Vector3d(100.0, -20.0, 5.0);
            bulk.coords[id] = c;
        }
        nastran::PunchEigenvectors pe;
        pe.title = "whirl test model";
        const int n = static_cast<int>(eigenvalues.size());
        for (const auto& [id, u] : basic) {
            nastran::Grid g;
            g.id = id;
            g.cd = cd.count(id) ? cd.at(id) : 0;
            g.x_cp = Eigen::Vector3d(1e-3 * id, 0.0, 0.0) / length_unit_m;  // id 1001: 1.001 m
            bulk.grids[id] = g;
            pe.points.push_back({id, 'G'});
        }
        for (int k = 0; k < n; ++k) {
            nastran::PunchMode m;
            m.subcase = 1;
            m.mode = k + 1;
            m.eigenvalue = eigenvalues[k];
            m.components.resize(static_cast<Eigen::Index>(basic.size()), 6);
            int row = 0;
            for (const auto& [id, u] : basic) {
                const int c = cd.count(id) ? cd.at(id) : 0;
                const Eigen::Matrix3d R = c ? systems.at(c) : Eigen::Matrix3d::Identity();
                const Eigen::Vector3d t = R.transpose() * u.col(k).head<3>(), r = R.transpose() * u.col(k).tail<3>();
                m.components.row(row) << t.transpose(), r.transpose();
                ++row;
            }
            pe.modes.push_back(m);
        }
        nastran::writePunchEigenvectors((dir / "modes.pch").string(), pe);
        nastran::writeBdf((dir / "grids.bdf").string(), bulk);
    }
};

// A right-handed system with exact entries: local x = basic y, local y = basic z, local z = basic x.
inline Eigen::Matrix3d permutedAxes() {
    Eigen::Matrix3d R;
    R << 0, 0, 1,  //
        1, 0, 0,   //
        0, 1, 0;
    return R;
}

}  // namespace whirl::flutter::test
