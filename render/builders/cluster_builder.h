// Contact models and cluster prototypes (the paper's Figs. 10-11): one panel
// per cluster, laid out in a grid. Each panel shows, in the frame of the
// cluster's link, the link's geometry (translucent), the surface kernels
// (SurfacePatch::p_L) of every member contact model in red and those of the
// exemplar in black, with a label naming the cluster, its link and members.
#pragma once

#include <string>
#include <vector>

#include "core/hand/hand_model.h"
#include "core/learning/grasp_model.h"
#include "render/builders/picture.h"

namespace gengrasp::render {

struct ClusterStyle {
  float member_point_size = 6.0f;   // larger: a red rim shows around coinciding black kernels
  float exemplar_point_size = 4.0f;
  Color member_color = colors::kRed;
  Color exemplar_color = colors::kBlack;
  float link_opacity = 0.3f;
  double spacing = 1.3;   // panel pitch as a multiple of the largest panel's diameter
  // Rows are label_room times the pitch high (the three label lines above the kernels) and
  // cells cell_aspect times as wide as high, so that labels do not overlap at 960 x 720.
  double label_room = 1.5;
  double cell_aspect = 2.4;
  int label_pixel_height = 10;
  int max_columns = 0;     // 0: the grid about as wide as a 4:3 image (round(sqrt(0.75 panels)))
};

// Panels for `clusters` (prototype indices; empty: every prototype). `hand`
// may be null (no link geometry drawn) or the model's hand. Nodes:
// "cluster_L" per panel (in the world's x-z plane, seen from -y), each with
// "label" and "content" (the link frame, turned to face the eye) holding
// "link", "members" and "exemplar".
// Throws InputError for a prototype index out of range.
Picture make_clusters_picture(const GraspModel& model, const HandModel* hand,
                              const std::vector<int>& clusters = {}, const ClusterStyle& style = {});

}  // namespace gengrasp::render
