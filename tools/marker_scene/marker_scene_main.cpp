// reachstim-marker-scene DIR: writes the demo recording (marker_scene.h demoSequence()) as a replay
// folder with its truth.csv. resources/camera/demo_replay was made with it.
#include "tools/marker_scene/marker_scene.h"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: reachstim-marker-scene DIR\n");
    return 2;
  }
  auto written = reachstim::marker_scene::writeSequence(reachstim::marker_scene::demoSequence(), argv[1]);
  if (!written) {
    std::fprintf(stderr, "reachstim-marker-scene: %s\n", written.error().c_str());
    return 2;
  }
  return 0;
}
