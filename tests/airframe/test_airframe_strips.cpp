// Theodorsen strips on airframe node lines (whirl/airframe/strips.hpp): the plunge (positive down) and pitch (nose
// up) the export writes per strip and mode.
//  - rigid-body motion (heave, pitch about y, roll about x) of a swept node line with the strips' elastic axis offset
//    from it: the interpolated strip data equal the rigid motion of the strip's elastic-axis point (uniform plunge;
//    pitch uniform with plunge = its x distance aft of the pitch axis; plunge linear in y) to 1e-12;
//  - a strip centred on a node of the generic twin (models/aircraft/generic-twin.yaml) reproduces that node's modal
//    translation and rotation exactly, also with an offset (plunge -(u + theta x r)_z);
//  - the export of generic-twin.yaml with aero-strips.yaml writes the strips of the library in the file's units
//    (t-mm-s: plunge in mm per modal coordinate), one plunge/pitch value per exported mode, and the flutter settings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "whirl/airframe/airframe_file.hpp"
#include "whirl/airframe/classify.hpp"
#include "whirl/airframe/export.hpp"
#include "whirl/airframe/modal.hpp"
#include "whirl/airframe/strips.hpp"
#include "whirl/yaml_text.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

using namespace whirl::airframe;
namespace fs = std::filesystem;

namespace {
const std::string kSource = WHIRL_SOURCE_DIR;

// nodes along a swept (x = x0 + 0.2 y), flat (z = 1.1) line from y = -5 to 5 with uneven spacing; three modes:
// heave w = 1, pitch theta_y = 1 about the axis through p0, roll theta_x = 1 about the axis through p0
struct RigidLine {
    Model model;
    ModalResult modes;
    StripLine line;
    Eigen::Vector3d p0{5.0, 0.3, 0.7};
};

RigidLine rigidLine() {
    RigidLine r;
    const std::vector<double> ys = {-5.0, -3.5, -1.0, 0.0, 0.7, 2.5, 5.0};
    for (std::size_t i = 0; i < ys.size(); ++i) {
        Node n;
        n.id = 10 + static_cast<int>(i);
        n.x_m = {5.5 + 0.2 * ys[i], ys[i], 1.1};
        r.model.nodes.push_back(n);
        r.modes.node_ids.push_back(n.id);
        r.line.nodes.push_back(n.id);
    }
    r.modes.shapes = Eigen::MatrixXd::Zero(6 * static_cast<Eigen::Index>(ys.size()), 3);
    for (std::size_t i = 0; i < ys.size(); ++i) {
        const Eigen::Index b = 6 * static_cast<Eigen::Index>(i);
        const Eigen::Vector3d p(r.model.nodes[i].x_m[0], r.model.nodes[i].x_m[1], r.model.nodes[i].x_m[2]);
        r.modes.shapes(b + 2, 0) = 1.0;
        const Eigen::Vector3d ty(0, 1, 0), tx(1, 0, 0);
        r.modes.shapes.block<3, 1>(b, 1) = ty.cross(p - r.p0);
        r.modes.shapes.block<3, 1>(b + 3, 1) = ty;
        r.modes.shapes.block<3, 1>(b, 2) = tx.cross(p - r.p0);
        r.modes.shapes.block<3, 1>(b + 3, 2) = tx;
    }
    r.line.name = "swept";
    r.line.chord_m = 1.9;
    r.line.elastic_axis = -0.3;
    r.line.offset_m = Eigen::Vector3d(0.3, 0.05, -0.1);
    for (int j = 0; j <= 7; ++j) r.line.edges_m.push_back(10.0 * j / 7.0);  // 7 strips, centres between the nodes
    return r;
}
}  // namespace

TEST(AirframeStrips, RigidBodyModesGiveUniformHeaveUniformPitchAndLinearPlungeExactly) {
    const RigidLine r = rigidLine();
    const auto strips = computeStrips(r.line, r.model, r.modes, 0, 3);
    ASSERT_EQ(strips.size(), 7u);
    double span = 0.0;
    for (std::size_t j = 0; j < strips.size(); ++j) {
        const AirframeStrip& s = strips[j];
        span += s.span_m;
        // the centre on the elastic axis: y at the middle of its edges (the line runs across the flow along y),
        // x on the swept line, plus the offset
        const double yc = -5.0 + 10.0 * (j + 0.5) / 7.0;
        EXPECT_NEAR(s.centre_m.y(), yc + 0.05, 1e-12);
        EXPECT_NEAR(s.centre_m.x(), 5.5 + 0.2 * yc + 0.3, 1e-12);
        EXPECT_NEAR(s.centre_m.z(), 1.1 - 0.1, 1e-12);
        EXPECT_NEAR(s.span_m, 10.0 / 7.0, 1e-12);
        // heave (z up = plunge -1, positive down), no pitch
        EXPECT_NEAR(s.plunge_m(0), -1.0, 1e-12);
        EXPECT_NEAR(s.pitch_rad(0), 0.0, 1e-12);
        // nose-up pitch about y through p0: uniform pitch 1, the elastic axis moves down by its x distance aft of p0
        EXPECT_NEAR(s.pitch_rad(1), 1.0, 1e-12);
        EXPECT_NEAR(s.plunge_m(1), s.centre_m.x() - r.p0.x(), 1e-12);
        // roll about x (right wing up for theta_x > 0): plunge (down) linear in y, no pitch
        EXPECT_NEAR(s.pitch_rad(2), 0.0, 1e-12);
        EXPECT_NEAR(s.plunge_m(2), -(s.centre_m.y() - r.p0.y()), 1e-12);
    }
    EXPECT_NEAR(span, 10.0, 1e-12);
}

TEST(AirframeStrips, ANodeListedRightToLeftGivesTheSameStrips) {
    // the spanwise axis is turned to +y: the order of the nodes does not change the sign of pitch or plunge
    RigidLine r = rigidLine();
    const auto a = computeStrips(r.line, r.model, r.modes, 0, 3);
    std::reverse(r.line.nodes.begin(), r.line.nodes.end());
    const auto b = computeStrips(r.line, r.model, r.modes, 0, 3);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t j = 0; j < a.size(); ++j) {
        const auto& s = b[a.size() - 1 - j];
        EXPECT_NEAR(s.centre_m.y(), a[j].centre_m.y(), 1e-12);
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(s.plunge_m(k), a[j].plunge_m(k), 1e-12);
            EXPECT_NEAR(s.pitch_rad(k), a[j].pitch_rad(k), 1e-12);
        }
    }
}

TEST(AirframeStrips, AStripCentredOnANodeReproducesTheNodesModalMotion) {
    const AirframeFile af = loadAirframeFile(kSource + "/models/aircraft/generic-twin.yaml");
    ModalOptions opt;
    opt.n_modes = 20;
    opt.shift_hz = af.shift_hz;
    const ModalResult modes = solveModes(af.model, opt);
    // the right wing's elastic-axis nodes from the centre node (aero-strips.yaml): 32, 41, ..., 57 every 0.5 m
    StripLine line;
    line.name = "right wing";
    line.nodes = {32, 41, 42, 43, 44, 45};
    line.chord_m = 1.9;
    line.edges_m = {0.75, 1.25, 1.75};  // the second strip is centred on node 43 (y = eta = 1.5 m)
    const int node = 43;
    for (const Eigen::Vector3d& off : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.4, 0.0, -0.2)}) {
        line.offset_m = off;
        const auto strips = computeStrips(line, af.model, modes, 0, opt.n_modes);
        ASSERT_EQ(strips.size(), 2u);
        const AirframeStrip& s = strips[1];
        for (int k = 0; k < opt.n_modes; ++k) {
            const auto d = modes.nodeShape(node, k);
            const Eigen::Vector3d u(d[0], d[1], d[2]), th(d[3], d[4], d[5]);
            EXPECT_EQ(s.pitch_rad(k), th.y()) << "mode " << k + 1;
            EXPECT_EQ(s.plunge_m(k), -(u + th.cross(off)).z()) << "mode " << k + 1;
        }
        const auto& x = af.model.nodes[static_cast<std::size_t>(modes.nodeIndex(node))].x_m;
        EXPECT_EQ(s.centre_m, Eigen::Vector3d(x[0], x[1], x[2]) + off);
    }
}

TEST(AirframeStrips, ExportOfGenericTwinWritesTheStripsInTheFilesUnits) {
    const fs::path dir = fs::temp_directory_path() / fs::path("whirl-strips-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    // the generic twin with aero-strips.yaml as its aero_file
    std::ifstream in(kSource + "/models/aircraft/generic-twin.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text += "aero_file: aero-strips.yaml\n";
    const AirframeFile af = parseAirframeText(text, kSource + "/models/aircraft/strips-test.yaml");
    ASSERT_EQ(af.units, "t-mm-s");
    ModalOptions opt;
    opt.n_modes = 12;
    opt.shift_hz = af.shift_hz;
    const ModalResult modes = solveModes(af.model, opt);
    const int k0 = modes.rigidModeCount(), n = opt.n_modes - k0;
    const auto files = exportModalModel(af, modes, classifyModes(af.model, modes), dir.string());
    const YAML::Node y = YAML::LoadFile(files.nastran_yaml);
    ASSERT_EQ(y["aero"]["kind"].as<std::string>(), "theodorsen_strips");
    EXPECT_EQ(y["aero"]["ref_length"].as<double>(), 950.0);
    EXPECT_EQ(y["flutter"]["v_min"].as<double>(), 28.0);  // the aero_file's flutter settings came along
    const YAML::Node st = y["aero"]["strips"];
    ASSERT_EQ(st.size(), 34u + 20u);  // wing and HTP
    // the wing's strips, in SI from the library, against the file (mm)
    const StripAero sa = readStripAero(whirl::schema::readTextFile(af.aero_path), af.aero_path, af);
    const auto wing = computeStrips(sa.lines.at(0), af.model, modes, k0, n);
    ASSERT_EQ(wing.size(), 34u);
    for (std::size_t j = 0; j < wing.size(); ++j) {
        EXPECT_DOUBLE_EQ(st[j]["span"].as<double>(), 500.0);
        EXPECT_DOUBLE_EQ(st[j]["chord"].as<double>(), 1900.0);
        EXPECT_DOUBLE_EQ(st[j]["elastic_axis"].as<double>(), -0.3);
        ASSERT_EQ(st[j]["plunge"].size(), static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k) {
            EXPECT_DOUBLE_EQ(st[j]["plunge"][k].as<double>(), wing[j].plunge_m(k) * 1e3);
            EXPECT_DOUBLE_EQ(st[j]["pitch"][k].as<double>(), wing[j].pitch_rad(k));
        }
    }
    fs::remove_all(dir);
}
