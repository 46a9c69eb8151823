#include "reports/report_assets.hpp"

#include "msh/report_assets.hpp"

namespace msh::reports {

const char* const kReportCss = generated::kCss;
const char* const kReportJs = generated::kJs;

}  // namespace msh::reports
