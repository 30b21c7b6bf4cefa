// Manikin files (docs/manikin_format.md): reading a user's manikin, and
// writing one as a full file, link by link, that loadManikinFile() reads back
// to the same model (to start a custom manikin from the built-in one).
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "narrowgap/manikin/model.h"

namespace narrowgap {

// A user's manikin from a YAML manikin file (format in docs/manikin_format.md).
// Throws InputError naming the file, line and key on bad input.
std::shared_ptr<const ManikinModel> loadManikinFile(const std::filesystem::path& file);

// The file's text. Angles in degrees, lengths in mm, as the format wants.
std::string manikinFileText(const ManikinModel& model);

// Writes manikinFileText(model) to `file`; throws std::runtime_error when the
// file cannot be written.
void saveManikinFile(const ManikinModel& model, const std::filesystem::path& file);

}  // namespace narrowgap
