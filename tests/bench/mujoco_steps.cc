// The MuJoCo baseline of tools/dev/bench (a benchmark program, not a test): loads an MJCF
// model, holds each actuator's control at the value given and takes STEPS steps, as
// one process, so that tools/dev/bench can time it whole against a wmrsim run. Prints the
// steps taken, the steps per second of the loop alone and where the root body ended
// (a check that the model drove as asked, not a figure).
// Usage: mujoco_steps MODEL.xml STEPS [CTRL...]
#include <mujoco/mujoco.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: mujoco_steps MODEL.xml STEPS [CTRL...]\n");
    return 2;
  }
  char error[1000] = "";
  mjModel* model = mj_loadXML(argv[1], nullptr, error, sizeof error);
  if (model == nullptr) {
    std::fprintf(stderr, "mujoco_steps: %s: %s\n", argv[1], error);
    return 2;
  }
  const long steps = std::atol(argv[2]);
  mjData* data = mj_makeData(model);
  for (int i = 0; i < model->nu && 3 + i < argc; ++i) data->ctrl[i] = std::atof(argv[3 + i]);
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < steps; ++i) mj_step(model, data);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("mujoco_steps: %ld steps, %.0f steps/s, root at (%.3f, %.3f, %.3f)\n", steps,
              seconds > 0 ? static_cast<double>(steps) / seconds : 0.0, data->qpos[0],
              data->qpos[1], data->qpos[2]);
  mj_deleteData(data);
  mj_deleteModel(model);
  return 0;
}
