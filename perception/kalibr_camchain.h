#pragma once
// Reader of Kalibr camchain YAML (camchain.yaml, camchain-imucam.yaml): cam0, cam1, ... each with
// camera_model, intrinsics, distortion_model, distortion_coeffs, resolution and extrinsics. Pure: it takes the
// text, the caller reads the file (spec/perception.md CALIB-*).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "omnitopo/core/result.h"
#include "omnitopo/perception/rig.h"

namespace omnitopo::perception {

/// Which extrinsics of a camchain pose the cameras.
enum class KalibrExtrinsics {
  Auto,         ///< T_cam_imu when every camera has it, else the T_cn_cnm1 chain
  CameraChain,  ///< always the T_cn_cnm1 chain from cam0 (camera-to-camera calibration)
};

/// How a camchain is read.
struct KalibrReadOptions {
  KalibrExtrinsics extrinsics = KalibrExtrinsics::Auto;  ///< which extrinsics pose the cameras
  /// Caps every camera's full field of view, degrees (Kalibr stores none; OmniNxt's depth settings use 190).
  /// Kannala-Brandt cameras use 180 without it.
  std::optional<double> max_fov_deg;
  std::size_t max_bytes = std::size_t{1} << 20;  ///< larger text is refused
};

/// Parses a camchain. Models: omni + radtan|none (MeiModel), pinhole + radtan|none (PinholeModel),
/// pinhole + equidistant (KannalaBrandtModel), ds + none (DoubleSphereModel). Extrinsics (CALIB-2): when every
/// camera has T_cam_imu (and options.extrinsics is Auto), the body is the IMU (T_B_C = T_cam_imu^-1); otherwise
/// cam0 is the body and each camN needs T_cn_cnm1. Errors name source:line:column and the field; unknown keys are
/// errors. `source` names the text in errors.
Result<Rig> parseKalibrCamchain(std::string_view yaml_text, const std::string& source,
                                const KalibrReadOptions& options = {});

}  // namespace omnitopo::perception
