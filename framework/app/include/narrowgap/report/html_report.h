// report.html and comparison.html: one self-contained page each (three.js,
// the page's scripts and its data inlined), which opens from disk with no
// network. The pages' sources are framework/app/src/report/assets/.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

namespace narrowgap {

// `result` is the result.json document, `viewer` what viewerJson() made,
// or `viewer_text` that as JSON text (appendViewerJson).
std::string reportHtml(const nlohmann::json& result, const nlohmann::json& viewer);
std::string reportHtmlFromViewerText(const nlohmann::json& result, std::string_view viewer_text);

// `comparison` is the comparison.json document.
std::string comparisonHtml(const nlohmann::json& comparison);

// batch.html: `batch` is batch.json's document; a coverage chart (the share
// of each study's cases that succeed, per stack) and a table per study.
std::string batchHtml(const nlohmann::json& batch);

}  // namespace narrowgap
