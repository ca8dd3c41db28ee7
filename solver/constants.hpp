#pragma once
namespace zg::solver {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMu0 = 4e-7 * kPi;  // vacuum permeability (H/m), SI definition to 1e-10
constexpr double kNu0 = 1.0 / kMu0;
}  // namespace zg::solver
