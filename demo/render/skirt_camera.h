// The skirt camera: the DSRV landed by CCTV looking down its mating skirt at the hatch seat. A
// picture-in-picture in the lower-right corner of the frame, with the skirt's axis as a
// crosshair, the skirt rim and the seat as rings, and where the seat's normal points.
#pragma once

#include <Eigen/Geometry>

#include "render/camera.h"
#include "render/docking_scene.h"
#include "render/instruments.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace avalon {

/// What the skirt camera's marks are made of, in the world W.
struct SkirtCameraMarks {
  Eigen::Vector3d seat_W = Eigen::Vector3d::Zero();          ///< seat face centre [m]
  Eigen::Vector3d seat_normal_W = Eigen::Vector3d::UnitZ();  ///< unit, out of the seat
  double seat_inner_radius = kSeatInnerRadius;               ///< hatch opening [m]
  double rim_inner_radius = kSkirtInnerRadius;               ///< skirt rim opening [m]
  double offset = 0;      ///< rim centre to seat centre in the seat plane [m] (mating monitor)
  double tilt = 0;        ///< skirt axis to seat normal [rad] (mating monitor)
  double rim_height = 0;  ///< rim above the seat face [m] (mating monitor)
};

/// The inset for a frame of frame_width × frame_height pixels: its rectangle (4:3, 36 % of the
/// frame's height, in the lower-right corner) and the marks projected through the skirt camera
/// of SkirtCamera(targets). Sets shown = true.
SkirtCameraInset ComputeSkirtInset(const ViewTargets& targets, const SkirtCameraMarks& marks,
                                   int frame_width, int frame_height);

/// Draws the skirt camera's picture into the inset's rectangle of the current framebuffer, with
/// the DSRV's hull and lamp housings hidden (the camera is inside the skirt). Does nothing unless
/// inset.shown.
void DrawSkirtCamera(Renderer* renderer, RenderScene* scene, const DockingSceneIds& ids,
                     const ViewTargets& targets, const DrawOptions& options,
                     const SkirtCameraInset& inset, int frame_height);

/// True while the skirt camera belongs on screen by default: from when the skirt's rim is within
/// 12 m of the seat (the landing) until the DSRV has lifted clear again.
bool SkirtCameraWanted(const Eigen::Vector3d& rim_W, const Eigen::Vector3d& seat_W);

}  // namespace avalon
