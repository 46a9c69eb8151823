#pragma once

namespace msh::reports {

/// The report's inline style sheet.
extern const char* const kReportCss;
/// The report's inline script: table sorting and filtering, the per-trial view built from the
/// embedded JSON, and a JS error counter (body[data-js-errors]) for the browser test.
extern const char* const kReportJs;

}  // namespace msh::reports
