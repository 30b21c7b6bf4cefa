// Reading YAML input safely: the study, scene and manikin files and --set
// values all pass through here before yaml-cpp builds a tree from them.
//
// yaml-cpp 0.7 builds aliases as shared nodes, so a "billion laughs" file is
// small in its graph and explodes only when walked; an alias inside the node
// it names makes a cycle that any walk follows until the stack overflows; and
// yaml-cpp neither bounds nesting below 2000 levels nor checks UTF-8. The
// scan here runs on yaml-cpp's event stream (nothing is built) and refuses
// each of these with an InputError at the offending line and key.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "narrowgap/study/limits.h"

namespace narrowgap {

// The text of a YAML file: a regular file (not a folder, device or pipe) of
// at most limits.file_size_bytes, checked before it is read. `source` names
// it in messages; `limit_key` is the key that raises the limit, for the message.
std::string readYamlText(const std::filesystem::path& file, const std::string& source, const InputLimits& limits);

// Scans YAML text and throws InputError (naming `source`, the line when
// `with_lines`, and the dotted key below `key`) when it nests deeper than
// limits.yaml_depth, has more than limits.yaml_nodes nodes once its aliases
// are expanded (a scalar counting one node more per 64 bytes), has an alias inside the node it names, or a scalar (key
// or value) that is not valid UTF-8. YAML syntax errors are left to the caller's parse, which reports them as before.
void checkYamlText(const std::string& text, const std::string& source, bool with_lines, const std::string& key,
                   const InputLimits& limits);

// The byte offset of the first invalid UTF-8 sequence in `text` (overlong
// forms, surrogates and code points past U+10FFFF are invalid), or npos.
std::size_t invalidUtf8At(std::string_view text);

// "expected UTF-8 text, got the byte 0xC3 at byte 4 that does not begin or continue a character".
std::string invalidUtf8Message(std::string_view text, std::size_t at);

}  // namespace narrowgap
