// The picture of a simulated trial (`gengrasp render trial`), from a recorded
// TRIAL.json checked in as tests/data/trial/book_trial.json (the five-finger
// hand lifting a book-sized box, recorded with `gengrasp sim trial --record`),
// rendered headless and compared with screenshots/picture_trial.png.
//
// Refresh the golden after an intended change of the picture:
//   GENGRASP_UPDATE_GOLDENS=1 build/tests/gengrasp_render_tests --gtest_filter='TrialPicture.*'
// (look at screenshots/picture_trial.png before committing). On a mismatch the
// actual and diff images are written to render_snapshots/ of the working directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "../expect_error.h"
#include "core/common/error.h"
#include "render/builders/trial_builder.h"
#include "render/image/image_compare.h"
#include "render/image/png_io.h"
#include "render/osmesa/osmesa_renderer.h"
#include "../golden_image.h"

using namespace gengrasp;
using namespace gengrasp::render;
namespace fs = std::filesystem;

namespace {

const std::string kTrial = std::string(GENGRASP_SOURCE_DIR) + "/tests/data/trial/book_trial.json";
const fs::path kGolden = gengrasp::testing::golden_path("picture_trial");

// The picture as `render trial` draws it at 1280 x 480.
Image render_trial(const TrialInputs& in, const TrialStyle& style = {}) {
  unsetenv("DISPLAY");
  Picture pic = make_trial_picture(in, style);
  const Camera camera = frame_picture(pic, 1280, 480);
  OsmesaRenderer renderer;
  return renderer.render(scene_with_legend(pic, camera), camera);
}

ImageCompareResult compare(const Image& image, const std::string& tag) {
  return gengrasp::testing::compare_with_golden(image, "picture_trial", tag);
}

}  // namespace

TEST(TrialPicture, MatchesTheGolden) {
  const TrialInputs in = load_trial_inputs(kTrial);
  ASSERT_EQ(in.record.snapshots.size(), 5u);
  const Image image = render_trial(in);
  gengrasp::testing::expect_matches_golden(image, "picture_trial");
}

TEST(TrialPicture, APanelPerMomentWithTheHandsLinks) {
  const TrialInputs in = load_trial_inputs(kTrial);
  const Picture pic = make_trial_picture(in);
  for (const char* m : {"pregrasp", "grasp", "closed", "lifted", "pushed"}) {
    const Node* panel = pic.scene.root.find(std::string("moment_") + m);
    ASSERT_NE(panel, nullptr) << m;
    const Node* hand = panel->find("content/hand");
    ASSERT_NE(hand, nullptr);
    EXPECT_EQ(static_cast<int>(hand->children.size()), in.hand.num_links());
    EXPECT_NE(panel->find("content/object"), nullptr);
    EXPECT_NE(panel->find("table"), nullptr);
  }
  EXPECT_EQ(pic.scene.layers(), (std::vector<std::string>{"hand", "labels", "object", "table"}));
  EXPECT_NE(pic.legend.at(1).text.find("lift SUCCESS"), std::string::npos) << pic.legend.at(1).text;

  TrialStyle two;
  two.moments = {"lifted", "pregrasp"};
  const Picture p2 = make_trial_picture(in, two);
  EXPECT_EQ(p2.scene.root.children.size(), 2u);
  EXPECT_EQ(p2.scene.root.children[0].name, "moment_lifted");
  two.moments = {"dropped"};
  EXPECT_THROW_MESSAGE(make_trial_picture(in, two), InputError, "'dropped' was not recorded");
}

// The comparison catches a pose that changed (the object 2 cm aside at every
// moment, as a different trial would leave it) and a colour that changed.
TEST(TrialPicture, FailsWhenAPoseOrAColourChanges) {
  if (gengrasp::testing::updating_goldens() || !fs::exists(kGolden)) GTEST_SKIP() << "no golden to compare with";
  TrialInputs in = load_trial_inputs(kTrial);
  for (TrialSnapshot& s : in.record.snapshots) s.X_WO.translation().x() += 0.02;
  const ImageCompareResult moved = compare(render_trial(in), ".moved");
  EXPECT_FALSE(moved.passed) << moved.matching_fraction;
  TrialStyle style;
  style.object_color = Color{0.9f, 0.2f, 0.2f};
  const ImageCompareResult recoloured = compare(render_trial(load_trial_inputs(kTrial), style), ".recoloured");
  EXPECT_FALSE(recoloured.passed) << recoloured.matching_fraction;
}

TEST(TrialPicture, ARecordForAnotherHandIsAnInputError) {
  TrialInputs in = load_trial_inputs(kTrial);
  in.record.snapshots[0].links[0].first = "no_such_link";
  EXPECT_THROW_MESSAGE(make_trial_picture(in), InputError, "'no_such_link'");
  EXPECT_THROW_MESSAGE(load_trial_inputs(kTrial, "/nonexistent/hand.urdf"), InputError, "/nonexistent/hand.urdf, which is not there");
}
