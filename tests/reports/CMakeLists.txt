find_package(nlohmann_json REQUIRED)
msh_test(reports_tests
  SOURCES csv_test.cpp report_test.cpp campaign_metrics_test.cpp campaign_fixture.cpp
  LIBS msh_reports nlohmann_json::nlohmann_json)

# Renders the report in headless Chromium and runs `msh report`; keeps a screenshot in
# <build>/tests/reports/artifacts/.
msh_test(reports_browser_tests
  SOURCES browser_test.cpp campaign_fixture.cpp
  LIBS msh_reports nlohmann_json::nlohmann_json
  LABELS integration)
if(TARGET msh)
  add_dependencies(reports_browser_tests msh)
endif()
