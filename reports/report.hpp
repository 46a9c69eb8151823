#pragma once
#include <filesystem>
#include <string>

#include "reports/campaign_data.hpp"

namespace msh::reports {

/// Renders the self-contained HTML report of a campaign (inline CSS, JS and SVG, terrain PNG
/// as a data: URI; no network). Same data → same bytes.
std::string render_report(const CampaignData& data);

/// Reads the campaign directory (docs/campaign-outputs.md) and writes the report to
/// `out_html` atomically (temp + rename). Throws ReportError naming the file (and line) on bad
/// or missing inputs, std::runtime_error if the output cannot be written.
void write_report(const std::filesystem::path& campaign_dir, const std::filesystem::path& out_html);

/// write_report(campaign_dir, campaign_dir / "report.html").
void write_report(const std::filesystem::path& campaign_dir);

}  // namespace msh::reports
