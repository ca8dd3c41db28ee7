// The outputs of `zgear solve`: result.json, field.vtu, field.png.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "study/magnetostatic_study.hpp"

namespace zg::report {

nlohmann::json solve_result_json(const study::MagnetostaticStudy& s);
// Writes DIR/result.json, DIR/field.vtu and DIR/field.png (each atomically); the picture's
// title is `title`, or the model's file.
void write_solve_outputs(const study::MagnetostaticStudy& s, const std::string& dir, const std::string& title = "");

}  // namespace zg::report
