// Pictures of a demonstration: the view's cloud with the hand at the grasp and
// the contact points coloured by link, and the receptive field (Eq. 10) of one
// link with the surface points coloured by their weight F_i.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/cloud/point_cloud.h"
#include "core/hand/hand_model.h"
#include "core/hand/kinematics.h"
#include "core/learning/demonstration.h"
#include "core/learning/receptive_field.h"
#include "render/builders/picture.h"

namespace gengrasp::render {

// A demonstration at its grasp (the last waypoint), with one of its views.
struct DemoInputs {
  Demonstration demo;
  HandModel hand;
  int view = 0;
  PointCloud cloud;  // the view's cloud, points in the world (camera pose from the demonstration)
  Eigen::VectorXd q;  // joints of the grasp, in the hand's q order
  HandWorkspace ws;   // link poses at the grasp
};

// Loads DEMO_DIR (or its demonstration.json), its hand and view `view`.
// Throws InputError for a view index out of range or a joint the hand lacks.
DemoInputs load_demo_inputs(const std::string& demo_path, int view);

struct DemoStyle {
  ReceptiveFieldParams field;     // delta and lambda of Eq. 10
  float point_size = 3.0f;        // cloud points outside every field, pixels
  float contact_point_size = 6.0f;
  float hand_opacity = 0.55f;     // translucent, so the contact points show through
  float link_opacity = 0.45f;     // the link of a receptive-field picture
};

// Eq. 10 for every point of `cloud` and link `link` at ws.X_WL[link] (0 outside the field).
std::vector<double> field_weights(const HandModel& hand, const HandWorkspace& ws, int link,
                                  const PointCloud& cloud, const ReceptiveFieldParams& field);

// The view's cloud (grey), the hand at the grasp (links with contacts in
// their colour, the others neutral) and every point within delta of a link
// (its weight F_i > 0) in the colour of the link weighing it most. Nodes:
// "cloud", "contacts", the hand (named after its URDF robot).
Picture make_demo_picture(const DemoInputs& in, const DemoStyle& style = {});

// Link `link_name` alone (translucent, in its colour) and the view's points:
// those in its receptive field coloured by F_i (colormap from F at delta to
// F = 1), the rest grey. The camera is fitted to the link and its field.
// Throws InputError naming the links when `link_name` is not one.
Picture make_receptive_field_picture(const DemoInputs& in, const std::string& link_name,
                                     const DemoStyle& style = {});

// Link index of `name`, or an InputError naming `what` and listing the links.
int find_link(const HandModel& hand, const std::string& name, const std::string& what);

// Up +z and the eye on the sensor's side for a view registered in the world
// (X_WC not the identity); natural_view() for a raw capture.
FitCameraParams view_fit(const PointCloud& cloud);

}  // namespace gengrasp::render
