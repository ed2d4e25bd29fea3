// Test sets for the study (`gengrasp experiment`): novel objects in poses that hide
// surfaces, all seen once from one fixed camera (after Kopicki 2019, Sec. 7, Table 5).
//
// JSON (format "gengrasp-testset", version 1); relative paths are taken from the
// test set's folder:
//   {"format": "gengrasp-testset", "version": 1, "name": "paper49", "description": "...",
//    "camera": {"look_from": [...], "look_at": [...], "up": [0, 0, 1]},   // every case's view
//    "seed": 100,                         // case k's scene seed is seed + k
//    "table": {...},                      // optional, as in a scene
//    "cases": [{"name": "coke_bottle_lying",  // unique, [A-Za-z0-9_.-]
//               "object": {...} | "../objects/x.json",  // a scene's "object" value
//               "pose": {"p": [...], "q": [...]},         // before settling
//               "thick": false,           // the back is thick and unseen (H2)
//               "note": "lying, back unseen"}]}
#pragma once

#include <string>
#include <vector>

#include "hardware/sim/objects/scene.h"

namespace gengrasp::sim {

struct TestCase {
  std::string name;
  Scene scene;          // the object, its pose, the one camera and the case's seed
  bool thick = false;
  std::string note;
};

struct TestSet {
  std::string path, name, description;
  std::vector<TestCase> cases;
};

// Reads and checks a test set. Throws InputError naming the file and the case
// for bad JSON, another format or version, a duplicate or unsafe case name, or
// anything a scene file may not hold. At most 10000 cases.
TestSet load_testset(const std::string& path);

}  // namespace gengrasp::sim
