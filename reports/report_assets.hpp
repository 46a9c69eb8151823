#pragma once

namespace msh::reports {

/// The report's inline style sheet (reports/assets/report.css, embedded at build time).
extern const char* const kReportCss;
/// The report's inline script (reports/assets/report.js, embedded at build time): table sorting and
/// filtering, the per-trial view built from the embedded JSON, and a JS error counter
/// (body[data-js-errors]) for the browser test.
extern const char* const kReportJs;

}  // namespace msh::reports
