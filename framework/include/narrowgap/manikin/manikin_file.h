// Writing a manikin as a manikin file (docs/manikin_format.md): a full file,
// link by link, that loadManikinFile() reads back to the same model. Use it to
// start a custom manikin from the built-in one.
#pragma once

#include <filesystem>
#include <string>

#include "narrowgap/manikin/model.h"

namespace narrowgap {

// The file's text. Angles in degrees, lengths in mm, as the format wants.
std::string manikinFileText(const ManikinModel& model);

// Writes manikinFileText(model) to `file`; throws std::runtime_error when the
// file cannot be written.
void saveManikinFile(const ManikinModel& model, const std::filesystem::path& file);

}  // namespace narrowgap
