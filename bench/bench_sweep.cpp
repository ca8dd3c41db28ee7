// Benchmark: positions per second of a nonlinear periodic-cell force-shift sweep through the
// sliding band (issue 3's speed figure), with unknowns, symbolic analyses, Newton iterations
// per position. Model: designs/examples/sliding-teeth-cell.yaml (N48H ring array, AISI 1010
// teeth, 1 mm gap), 0.01 mm and 0.1 mm steps.
#include <cstdio>

#include "common/allocator_policy.hpp"
#include "model/regions_model.hpp"
#include "study/sliding_study.hpp"

int main(int argc, char** argv) {
  zg::keep_freed_memory_in_the_heap();  // as zgear does (common/allocator_policy.hpp)
  using namespace zg;
  const std::string file = argc > 1 ? argv[1] : std::string(ZGEAR_DATA_DIR) + "/../designs/examples/sliding-teeth-cell.yaml";
  const auto m = model::load_regions_model(file);
  study::StudyOptions opt;
  opt.force_check = false;
  std::printf("%-10s %9s %9s %9s %10s %12s %8s %12s\n", "step mm", "positions", "unknowns", "analyses", "Newton/pos",
              "positions/s", "time s", "method");
  for (double step : {0.01, 0.1}) {
    const int steps = 50;
    const auto r = study::sweep(m, opt, "teeth", 0, step * 1e-3 * steps, steps);
    std::printf("%-10.2f %9zu %9d %9d %10.2f %12.2f %8.2f %12s\n", step, r.shifts.size(), r.unknowns, r.analyses,
                double(r.newton_iterations) / r.shifts.size(), r.shifts.size() / r.time_s, r.time_s, r.method.c_str());
  }
  return 0;
}
