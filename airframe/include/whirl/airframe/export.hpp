// Export of an airframe's modal result as the inputs of a flutter analysis:
//   modal.yaml   `kind: modal` file (SI) for `whirl flutter` over the ELASTIC modes (the rigid-body modes,
//                ModalResult::rigidModeCount(), are left out: without airframe aerodynamics nothing holds them, and
//                their round-off eigenvalues would read as divergence): generalised mass and stiffness (inline), one
//                propeller attachment per propeller node (hub modes in the basic axes + node_axes, so the
//                reader turns them into frame P; `model: hr` with the node's propeller_file), flutter settings
//                of the thesis' aircraft study (sea level rho 1.255, 0-200 m/s in 1 m/s steps, g-method).
//   model.op4    NASTRAN OUTPUT4 (ASCII, double precision): MHH, KHH over all modes, the airframe file's units.
//   modes.pch    SOL 103 punch eigenvectors of every grid (the propeller nodes and the aerodynamic spline
//                nodes alike), components in each grid's displacement (CD) system, the file's unit system.
//   grids.bdf    bulk data: one CORD2R per propeller (its frame P, origin at the hub node) and every GRID
//                (CP 0; CD = the propeller's system at the hub nodes, basic elsewhere).
//   modal-nastran.yaml  `kind: modal` file (the airframe file's units) reading the three NASTRAN files
//                (`structure: format: nastran`, `modes: "7:N"` selects the elastic modes as modal.yaml; attachments by
//                `grid` and node_axes), same propellers and settings.
//   airframe_geometry.json  the stick model for mode-shape sketches (scripts/plot_modeshape.py), SI, basic frame:
//                nodes (id, x_m), elements (beams, springs, rigid links as node pairs with their group), the
//                propeller nodes, and the translations of every kept mode at every node (m per unit modal
//                coordinate, mass-normalised); each mode carries its airframe number `mode` and `model_mode`,
//                its place among the exported modal models' modes (= the `mode` of whirl flutter's output;
//                null for the rigid-body modes, which are not exported).
// Modal coordinates are those of the modal result (mass-normalised in SI); in t-mm-s the generalised matrices
// scale by 1 / (force x length) = 1e3 and translations by 1 / length = 1e3 (whirl/tm/units.hpp's table).
#pragma once

#include <string>
#include <vector>

#include "whirl/airframe/airframe_file.hpp"
#include "whirl/airframe/classify.hpp"
#include "whirl/airframe/modal.hpp"

namespace whirl::airframe {

struct ExportedFiles {
    std::string modal_yaml, op4, punch, bdf, nastran_yaml, geometry;  // paths written
};

// The exported generalised stiffness: lambda_j m_j (eigenvalue times generalised mass), so that K_jj / M_jj is
// the solver's eigenvalue to the last bit (phi^T K phi differs from it by round-off, ~1e-11 relative).
Eigen::VectorXd generalizedStiffness(const ModalResult& modes);

// Names of the files inside the output folder.
inline constexpr const char* kExportModalFile = "modal.yaml";
inline constexpr const char* kExportOp4File = "model.op4";
inline constexpr const char* kExportPunchFile = "modes.pch";
inline constexpr const char* kExportBdfFile = "grids.bdf";
inline constexpr const char* kExportNastranModalFile = "modal-nastran.yaml";
inline constexpr const char* kExportGeometryFile = "airframe_geometry.json";

// The text of airframe_geometry.json (layout above).
std::string formatGeometryJson(const AirframeFile& af, const ModalResult& modes, const std::vector<ModeInfo>& info);

// The `kind: modal` YAML text. `propeller_dir`: the folder the file will live in (the propeller files are
// written relative to it). whirl::Error when a propeller node has no propeller_file.
std::string formatModalModelYaml(const AirframeFile& af, const ModalResult& modes, const std::vector<ModeInfo>& info,
                                 const std::string& final_dir);

// The `kind: modal` YAML text that reads the exported NASTRAN files (format nastran).
std::string formatNastranModalModelYaml(const AirframeFile& af, const ModalResult& modes, const std::string& final_dir);

// Writes the six files into `dir` (atomically, each); `final_dir` as above (default: dir).
ExportedFiles exportModalModel(const AirframeFile& af, const ModalResult& modes, const std::vector<ModeInfo>& info,
                               const std::string& dir, const std::string& final_dir = {});

// Id of the CORD2R of propeller i (0-based) in grids.bdf.
inline int exportCoordId(std::size_t propeller_index) { return static_cast<int>(propeller_index) + 1; }

}  // namespace whirl::airframe
