// Theodorsen strips on lines of airframe nodes: the `aero:` map of an airframe file's aero_file in the form
//   aero: {kind: theodorsen_strips, ref_length: B, strip_lines: [{name, nodes: [...], chord, elastic_axis, ...}]}
// (models/aircraft/aero-strips.yaml). The export (whirl/airframe/export.hpp) turns it into an ordinary
// `kind: theodorsen_strips` map of the modal file: per strip its span, chord, elastic-axis position and, per
// exported mode, the plunge h (positive down) and pitch alpha (nose up) at the strip's elastic axis, so the flutter
// reader needs nothing of the airframe.
//
// Geometry (basic axes of the airframe, x aft = the free-stream direction, z up): the node line is the polyline
// through the nodes in the order given; its spanwise coordinate eta runs from 0 at the first node and counts only
// the distance across the flow (the y-z part of each segment), so a swept line has its streamwise strips. The
// strips are the intervals between the edges (n_strips equal widths, or the given edges); a strip's centre lies at
// the middle of its interval; its reference point on the node line and the nodes' modal translations u and
// rotations theta there are interpolated linearly between the two nodes of its segment (exact for rigid-body
// motion, exact at a node). Local axes of the segment: spanwise e_s = the segment's y-z direction turned to
// positive y, normal n = x x e_s (up for a wing along +y). The strip's elastic axis lies `offset` r from the node
// line: its displacement is w = u + theta x r; plunge h = -w . n, pitch alpha = theta . e_s (nose up: for e_s = +y
// a positive rotation about y lifts the leading edge, which lies forward, at -x).
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "whirl/airframe/airframe_file.hpp"
#include "whirl/airframe/modal.hpp"
#include "whirl/schema.hpp"

namespace whirl::airframe {

// One line of strips (SI inside).
struct StripLine {
    std::string name;
    std::vector<int> nodes;              // node ids along the line (>= 2)
    double chord_m = 0.0;                // chord of every strip of the line
    double elastic_axis = 0.0;           // Theodorsen's a: elastic axis a b aft of mid-chord
    Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();  // from the node line to the strips' elastic axis
    std::vector<double> edges_m;         // spanwise stations eta (increasing, from 0 to the line's length)
    int line = 0;                        // source line of the entry
};

struct StripAero {
    double ref_length_m = 0.0;  // reference length b of k = omega b / V; 0: the first line's semichord
    std::vector<StripLine> lines;
};

// One strip of the export (SI): plunge/pitch per mode of the given mode range.
struct AirframeStrip {
    std::string line;
    double span_m = 0.0, chord_m = 0.0, elastic_axis = 0.0;
    Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  // the strip's centre on its elastic axis (basic frame)
    Eigen::VectorXd plunge_m, pitch_rad;
};

// The schema of the strips form of an aero_file's `aero:` map (listed by `whirl schema`).
const schema::Schema& stripAeroSchema();
const schema::Schema& stripLineSchema();

// Whether an aero_file's `aero:` map is the strips-on-nodes form (kind theodorsen_strips with strip_lines).
bool isStripLineAero(const YAML::Node& aero);

// Reads the `aero:` map of the strips form from the aero_file's text (`path` for messages) against the airframe
// `af` (node ids must be its nodes; lengths in af.units). Throws whirl::InputError naming the file, line and key.
StripAero readStripAero(const std::string& text, const std::string& path, const AirframeFile& af);

// The strips of one line for modes [first_mode, first_mode + n_modes) of `modes` (nodes of `model`).
// Throws whirl::Error for a node missing from the modal result.
std::vector<AirframeStrip> computeStrips(const StripLine& line, const Model& model, const ModalResult& modes, int first_mode,
                                         int n_modes);

// The lines of the top-level block `key` of a block-style YAML map's text (the key's line up to the next top-level
// key; comments between belong to the block); with keep_line_numbers the other lines are kept as empty lines.
// Empty when the key is absent. InputError for a flow-style top level.
std::string topLevelBlock(const std::string& text, const std::string& path, const std::string& key, bool keep_line_numbers);

// The `aero:` map (kind theodorsen_strips) of the strips of all lines, in the unit system `units` of the modal file
// (lengths and plunge per modal coordinate in its length unit); `source` is named in the comments.
std::string formatStripAeroYaml(const StripAero& aero, const std::vector<AirframeStrip>& strips, const std::string& units,
                                const std::string& source);

}  // namespace whirl::airframe
