#pragma once
// Reader of the ITBT / OmniMVS rig configuration (config.yaml of omnimvs-pytorch's data/itbt_sample): a list
// of OCam cameras, each with its pose in the rig as a rotation vector and a translation (camera to rig).
// Pure: it takes the text, the caller reads the file (spec/perception.md CALIB-*).

#include <cstddef>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/rig.h"

namespace omnitopo::perception {

/// The body frame of an ITBT rig: the rig frame has y down and z forward (the cameras' convention); the body
/// is x forward (rig z), y left (rig -x), z up (rig -y) (CALIB-3).
Eigen::Isometry3d itbtBodyFromRig();

/// Parses an ITBT configuration: top-level keys config, dataset (accepted, not used) and cameras. Each camera:
/// cam_id, model ocam, poly and inv_poly (first element the coefficient count), center [row, col], affine
/// [c, d, e], image_size [height, width], pose [rx, ry, rz, tx, ty, tz] (camera to rig), max_fov (degrees),
/// img_dir and invalid_mask (names only). Cameras are named cam<cam_id>. Errors name source:line:column and
/// the field; unknown keys are errors.
Result<Rig> parseItbtConfig(std::string_view yaml_text, const std::string& source,
                            std::size_t max_bytes = std::size_t{1} << 20);

}  // namespace omnitopo::perception
