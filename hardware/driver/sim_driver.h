// The MuJoCo simulation as a hand driver: the simulated trial
// (hardware/sim/trial/grasp_trial.h) of the gate-checked grasp, moved with the
// approval's timing, in a scene given at execution. Its result is the trial's
// outcome JSON (sim::outcome_json) plus the scene and seed.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "hardware/driver/hand_driver.h"
#include "hardware/driver/view_binding.h"
#include "hardware/sim/objects/object_model.h"
#include "hardware/sim/objects/scene.h"
#include "hardware/sim/trial/grasp_trial.h"
#include "hardware/sim/trial/settle.h"

namespace gengrasp::hardware {

struct SimDriverParams {
  std::optional<std::uint64_t> seed;  // trial seed; default: the scene's
  bool pushes = true;                 // the six pushes of the robust criterion
  bool trace = false;                 // the recorded motion in the result
  ViewBindingParams view_binding;     // how much of the approved view the scene must explain
  sim::TrialParams trial;             // physics and criteria; its timing is replaced by the approval's
};

class SimDriver : public HandDriver {
 public:
  // Loads the scene and its object and checks the placement (InputError
  // naming the scene); the object settles when the grasp runs.
  explicit SimDriver(const std::string& scene_path, SimDriverParams params = {});
  // A scene already loaded (and its object settled, as the demo has it).
  SimDriver(sim::Scene scene, sim::ObjectModel object, std::optional<sim::SettledObject> settled,
            SimDriverParams params = {});

  std::string name() const override { return "sim"; }

 protected:
  nlohmann::json run(const GateTicket& ticket) override;
  // An approval bound to a controller is refused ("controller_mismatch"); the approved view
  // (hash-checked by the gate) must show this scene: refuses "scene_mismatch".
  void check_world(const GateTicket& ticket) override;
  nlohmann::json summarise(const nlohmann::json& result) const override;
  nlohmann::json describe() const override;

 private:
  std::uint64_t seed() const { return params_.seed ? *params_.seed : scene_.seed; }
  sim::Scene scene_;
  sim::ObjectModel object_;
  std::optional<sim::SettledObject> settled_;
  SimDriverParams params_;
};

}  // namespace gengrasp::hardware
